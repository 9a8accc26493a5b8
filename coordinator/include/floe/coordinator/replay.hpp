#pragma once
// Replay of a recorded trace (docs/architecture.md, "Protocol and bus"; docs/replay.md).
//
//   floecoupler replay TRACE --against fluid|ice [--service CMD] [--tolerance X] [--set K=V]...
//     starts a fresh service of that role, hands it the case recorded in the trace's Accept
//     frame, sends it the recorded requests of that role in order and compares every reply
//     with the recorded one, field by field.
//   floecoupler serve TRACE --as fluid|ice --endpoint URL [--tolerance X] [--set K=V]...
//     stands in for the recorded service of role --as: binds a coordinator at URL, accepts a
//     live service of the OTHER role (started by the user, e.g. under a debugger), drives it
//     with the recorded requests (which embed what the recorded --as service answered) and
//     stops, with the first differing step and field, as soon as the live replies leave the
//     recording (the recorded answers of the stand-in would no longer apply).
#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "floe/bus/common.hpp"
#include "floe/coordinator/message_compare.hpp"
#include "floe/coordinator/recorded_session.hpp"
#include "floe/v1/floe.pb.h"

namespace floe::coordinator {

// ---- the commands ------------------------------------------------------------------------

struct ReplayOptions {
  std::string trace;
  bus::Role role = floe::v1::ROLE_UNSPECIFIED;  // replay: --against; serve: the live peer's role
  std::vector<std::string> service_command;     // replay: executable + args (empty: built-in)
  std::string endpoint;                         // serve: --endpoint (replay: a private ipc://)
  double tolerance = 0.0;
  std::vector<std::string> overrides;           // --set KEY=VALUE on the recorded case text
  bool stop_at_first = false;                   // serve: refuse at the first difference
  std::uint32_t wait_for_service_s = 60;        // how long to wait for the Hello
  bool keep_scratch = false;                    // keep the redirected snapshot/checkpoint folder
  std::uint32_t timeout_ms = 0;                 // liveness timeout; 0: the recorded one
};

// Return codes: 0 every reply matched, 5 a reply differed (exit_replay_mismatch), 2 bad
// input (trace, options, --set), 3 the service failed, was refused or timed out.
int replay_trace(const ReplayOptions& options, std::ostream& out, std::ostream& err);
int serve_trace(const ReplayOptions& options, std::ostream& out, std::ostream& err);

// Shared by both: drives the connected service through the session. `launch` starts the
// service (or nothing for serve) once the bus is bound.
struct ReplayDriverSetup {
  std::string command_name;  // "replay" or "serve", for messages
  std::vector<std::string> launch_argv;  // empty: the user starts the service
  // The built-in service, given the recorded model (--model M of a recorded "floe_ice/M").
  bool recorded_model = false;
};
int drive_session(const ReplayOptions& options, const ReplayDriverSetup& setup, std::ostream& out,
                  std::ostream& err);

// The command lines (arguments after the command word); parse, then run. Return the exit code.
int replay_command(const std::vector<std::string>& args);
int serve_command(const std::vector<std::string>& args);
extern const char* const kReplayUsage;

}  // namespace floe::coordinator
