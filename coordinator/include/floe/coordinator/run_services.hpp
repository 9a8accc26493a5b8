#pragma once
// The solvers of one run as peers: handlers built in this process (--in-process), or services
// launched as child processes (or waited for, when the case names a running one) and accepted
// over the bus; watched while they work, so that a child that died is reported with its status
// and its last words, and stopped at the end.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "floe/bus/common.hpp"
#include "floe/coordinator/case_file.hpp"
#include "floe/coordinator/launcher.hpp"
#include "floe/coordinator/peer.hpp"
#include "floe/coordinator/run_options.hpp"
#include "floe/coordinator/schedule.hpp"

namespace zmq {
class context_t;
}

namespace floe::bus {
class CoordinatorBus;
class TraceWriter;
}  // namespace floe::bus

namespace floe::coordinator {

// Ctrl-C or SIGTERM before the services connected: nothing was computed.
struct HandshakeInterrupted {
  int signal;
};

class RunServices {
 public:
  RunServices();
  // Starts the case's solvers and completes the handshake. Throws HandshakeInterrupted,
  // bus::Timeout, bus::BusError (a service that could not start or was refused); stop() then
  // still ends what did start.
  void start(const Case& c, const RunOptions& opt);
  // However the run ended, its ipc socket file goes with it (the bus first: it is bound there).
  ~RunServices();
  RunServices(const RunServices&) = delete;
  RunServices& operator=(const RunServices&) = delete;

  Peers peers() const { return {fluid_.get(), ice_.get()}; }
  const std::map<bus::Role, floe::v1::Hello>& hellos() const { return hellos_; }
  // "the ice service (...) died: killed by signal 9 (SIGKILL); its last stderr lines: ..." when
  // the child serving ROLE has ended or ends within 0.3 s, else "".
  std::string death_report(bus::Role role);
  void stop(const std::string& reason);

 private:
  void start_over_the_bus(const Case& c, const RunOptions& opt);
  void watch_children();

  std::unique_ptr<zmq::context_t> context_;
  std::unique_ptr<bus::TraceWriter> trace_;
  std::unique_ptr<bus::CoordinatorBus> bus_;
  std::vector<ChildProcess> children_;
  std::vector<bus::Role> child_roles_;  // the role each child serves
  std::filesystem::path ipc_file_;      // the socket file of an ipc:// endpoint
  bool watch_children_ = false;         // from the handshake to the shutdown
  std::unique_ptr<Peer> fluid_, ice_;
  std::map<bus::Role, floe::v1::Hello> hellos_;
};

}  // namespace floe::coordinator
