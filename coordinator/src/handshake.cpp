#include "floe/coordinator/handshake.hpp"

#include <algorithm>

namespace floe::coordinator {

std::map<bus::Role, floe::v1::Hello> accept_in_slices(bus::CoordinatorBus& bus, const std::vector<bus::Role>& roles,
                                                      const std::string& case_hash, const std::string& case_text,
                                                      const std::string& run_id,
                                                      std::chrono::steady_clock::time_point deadline,
                                                      const std::function<void()>& between_slices) {
  using Clock = std::chrono::steady_clock;
  for (;;) {
    try {
      return bus.accept(roles, case_hash, case_text, run_id, std::min(deadline, Clock::now() + std::chrono::milliseconds(200)));
    } catch (const bus::Timeout&) {
      if (Clock::now() >= deadline) throw;
    }
    between_slices();
  }
}

}  // namespace floe::coordinator
