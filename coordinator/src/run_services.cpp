#include "floe/coordinator/run_services.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <thread>

#include <zmq.hpp>

#include "floe/bus/coordinator_bus.hpp"
#include "floe/bus/trace.hpp"
#include "floe/coordinator/handshake.hpp"
#include "floe/coordinator/interrupt.hpp"
#include "floe/coordinator/run_folder.hpp"
#include "floe/fluid_service/handler.hpp"
#include "floe/ice_service/handler.hpp"

namespace floe::coordinator {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void RunServices::start(const Case& c, const RunOptions& opt) {
  if (!opt.in_process) {
    start_over_the_bus(c, opt);
    return;
  }
  if (c.has_fluid) {
    fluid_ = std::make_unique<InProcessPeer>(floe::v1::FLUID, fluid_service::make_handler(c.text, c.file));
    hellos_[floe::v1::FLUID] = fluid_service::hello();
  }
  if (c.has_ice) {
    ice_ = std::make_unique<InProcessPeer>(floe::v1::ICE, ice_service::make_handler(c.text, c.file, ""));
    hellos_[floe::v1::ICE] = ice_service::hello("");
  }
}

RunServices::RunServices() = default;

RunServices::~RunServices() {
  fluid_.reset();
  ice_.reset();
  bus_.reset();
  if (!ipc_file_.empty()) {
    std::error_code ec;
    fs::remove(ipc_file_, ec);
  }
}

void RunServices::start_over_the_bus(const Case& c, const RunOptions& opt) {
  context_ = std::make_unique<zmq::context_t>(1);
  bus::BusOptions bo;
  bo.watch = [this] { watch_children(); };
  bo.heartbeat_ms = c.run.heartbeat_ms;
  bo.timeout_ms = c.run.timeout_ms;
  const SecuritySettings& security = c.run.security;
  if (security.curve) {
    bo.curve_key_dir = security.server_key_dir;
    bo.curve_clients_dir = security.client_key_dir;
  }
  if (!opt.record_trace.empty()) {
    trace_ = std::make_unique<bus::TraceWriter>(opt.record_trace);
    bo.trace = trace_.get();
  }
  std::string endpoint = c.run.endpoint;
  if (endpoint.empty()) {
    remove_stale_sockets();
    endpoint = "ipc:///tmp/floecoupler-" + std::to_string(getpid()) + "-" + c.hash.substr(0, 8) + ".sock";
  }
  if (endpoint.rfind("ipc://", 0) == 0) ipc_file_ = endpoint.substr(6);  // bound here: removed at the end
  bus_ = std::make_unique<bus::CoordinatorBus>(*context_, endpoint, bo);
  std::vector<bus::Role> roles;
  auto launch = [&](bus::Role role, const ServiceSettings& s, const char* exe) {
    roles.push_back(role);
    if (!s.endpoint.empty() && s.command.empty()) return;  // already running, connects by itself
    std::vector<std::string> argv = s.command;
    if (argv.empty()) argv.push_back(find_service_executable(exe));
    argv.push_back("--connect");
    argv.push_back(bus_->endpoint());
    if (security.curve && !security.service_key_dir.empty()) {
      argv.insert(argv.end(), {"--curve-server-key", (fs::path(security.server_key_dir) / "public.key").string(),
                               "--curve-key-dir", security.service_key_dir});
    }
    children_.emplace_back(argv);
    child_roles_.push_back(role);
  };
  if (c.has_fluid) launch(floe::v1::FLUID, c.run.fluid_service, "fluid_service");
  if (c.has_ice) launch(floe::v1::ICE, c.run.ice_service, "ice_service");
  const std::string run_id = c.run.name + "-" + c.hash.substr(0, 8);
  // The handshake in slices, so that a service that could not start or died at once is
  // reported when it ends, not at the deadline. A command that exits 0 may have started the
  // service in the background: only a failed one, of a role not yet connected, ends it.
  for (bus::Role role : roles)
    if (std::find(child_roles_.begin(), child_roles_.end(), role) == child_roles_.end())
      std::cerr << "floecoupler: waiting for the " << bus::role_name(role) << " service: start it with "
                << bus::role_name(role) << "_service --connect " << bus_->endpoint()
                << (security.curve ? " --curve-server-key " + (fs::path(security.server_key_dir) / "public.key").string() +
                                         " --curve-key-dir " +
                                         (security.service_key_dir.empty()
                                              ? std::string("DIR (its key pair, its public.key in ") +
                                                    security.client_key_dir + ")"
                                              : security.service_key_dir)
                                   : std::string())
                << "\n";
  const auto deadline = Clock::now() + std::chrono::milliseconds(std::max<std::uint32_t>(30000, c.run.timeout_ms));
  auto give_up_early = [&] {
    if (const int sig = InterruptWatch::received()) throw HandshakeInterrupted{sig};
    const std::vector<bus::Role> connected = bus_->roles();
    for (std::size_t k = 0; k < children_.size(); ++k)
      if (const int status = children_[k].exit_status();
          status > 0 && std::find(connected.begin(), connected.end(), child_roles_[k]) == connected.end())
        throw bus::BusError("the service " + children_[k].describe() + " ended with exit status " + std::to_string(status) +
                            " before it connected" +
                            (status == 127 ? " (127: it could not be executed; expected the build's bin/ folder "
                                             "beside floecoupler, the program on PATH, or run.services.ROLE.command)"
                                           : ""));
  };
  give_up_early();  // an interrupt or a command that failed before the first slice
  try {
    hellos_ = accept_in_slices(*bus_, roles, c.hash, c.text, run_id, deadline, give_up_early);
  } catch (const bus::Timeout& e) {
    if (!security.curve) throw;
    throw bus::Timeout(std::string(e.what()) +
                       " (with CURVE, a service given another --curve-server-key than this coordinator's public "
                       "key, or one without CURVE, cannot connect and is not logged; one whose key is not in "
                       "client_key_dir is)");
  }
  watch_children_ = true;
  const auto reply_timeout = std::chrono::milliseconds(c.run.reply_timeout_ms);
  if (c.has_fluid) fluid_ = std::make_unique<BusPeer>(*bus_, floe::v1::FLUID, reply_timeout);
  if (c.has_ice) ice_ = std::make_unique<BusPeer>(*bus_, floe::v1::ICE, reply_timeout);
}

// A child that died (kill -9, abort, out of memory) is reported while the coordinator waits for
// it, within 0.1 s, with its status and the last lines of its stderr; heartbeats stay for a
// hang and for services on other hosts. A command that exits 0 may have left its service
// running in the background (a launcher): only a failure counts.
void RunServices::watch_children() {
  if (!watch_children_) return;
  for (std::size_t k = 0; k < children_.size(); ++k)
    if (children_[k].exit_status() > 0) {
      watch_children_ = false;
      throw bus::PeerLost(child_roles_[k], std::chrono::milliseconds(0), death_report(child_roles_[k]));
    }
}

std::string RunServices::death_report(bus::Role role) {
  for (std::size_t k = 0; k < children_.size(); ++k) {
    if (child_roles_[k] != role) continue;
    const auto until = Clock::now() + std::chrono::milliseconds(300);
    while (children_[k].exit_status() < 0 && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const int status = children_[k].exit_status();
    if (status < 0) return "";
    const std::string tail = children_[k].last_stderr(5);
    return "the " + std::string(bus::role_name(role)) + " service (" + children_[k].describe() + ") died: " +
           ChildProcess::status_text(status) +
           (tail.empty() ? "; it wrote nothing to stderr" : "; its last stderr lines: " + tail);
  }
  return "";
}

void RunServices::stop(const std::string& reason) {
  watch_children_ = false;
  if (bus_) bus_->shutdown(reason, std::chrono::milliseconds(2000));
  for (auto& c : children_) c.stop(2000);
}

}  // namespace floe::coordinator
