#pragma once
// The coordinator's side of the handshake, shared by run and replay: the services of ROLES are
// accepted in slices of 200 ms until DEADLINE, so that a service that could not start, died at
// once or an interrupt is noticed when it happens, not at the deadline.
#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "floe/bus/coordinator_bus.hpp"

namespace floe::coordinator {

// Calls between_slices() after every slice that ended without all the roles connected (it throws
// to give up). Throws bus::Timeout at the deadline, bus::BusError for a failed handshake.
std::map<bus::Role, floe::v1::Hello> accept_in_slices(bus::CoordinatorBus& bus, const std::vector<bus::Role>& roles,
                                                      const std::string& case_hash, const std::string& case_text,
                                                      const std::string& run_id,
                                                      std::chrono::steady_clock::time_point deadline,
                                                      const std::function<void()>& between_slices);

}  // namespace floe::coordinator
