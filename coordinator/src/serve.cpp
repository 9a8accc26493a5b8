// `floecoupler serve TRACE --as fluid|ice --endpoint URL`: a stand-in peer (docs/replay.md).
//
// The recorded service of role --as is played from the trace; the live service of the other
// role connects to URL as it would to a coordinator (started by the user, e.g. under a
// debugger). Every request the coordinator sent it in the recorded run embeds what the
// recorded --as service answered (an ice_step_request carries the recorded fluid's frozen
// force and fluid points; a fluid_step_request the recorded ice state), so driving the live
// service with those requests is a run against the recorded peer. That stays true only while
// the live replies equal the recorded ones (they decide the next step's n, dt and, through the
// other solver, the next inputs): at the first reply that leaves the recording (beyond
// --tolerance) the stand-in refuses to go on, names the step and the field, and shuts the live
// service down with that reason.
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "floe/config/section.hpp"
#include "floe/coordinator/case_file.hpp"
#include "floe/coordinator/replay.hpp"
#include "floe/coordinator/run.hpp"

namespace floe::coordinator {

int serve_trace(const ReplayOptions& opt, std::ostream& out, std::ostream& err) {
  ReplayOptions o = opt;
  o.stop_at_first = true;
  ReplayDriverSetup setup;
  setup.command_name = "serve";
  const auto stand_in = o.role == floe::v1::FLUID ? "ice" : "fluid";
  out << "floecoupler serve: standing in for the recorded " << stand_in << " service of " << o.trace << "\n";
  return drive_session(o, setup, out, err);
}

}  // namespace floe::coordinator

// ---- command lines of replay and serve ---------------------------------------------------

namespace floe::coordinator {

const char* const kReplayUsage =
    "  floecoupler replay TRACE --against fluid|ice [--service \"CMD ARGS\" | -- CMD ARGS...]\n"
    "                     [--tolerance X] [--set KEY=VALUE]... [--timeout-ms N] [--keep-scratch]\n"
    "  floecoupler serve TRACE --as fluid|ice --endpoint URL [--allow-remote] [--tolerance X] [--set KEY=VALUE]...\n"
    "                    [--wait S] [--timeout-ms N]\n";

namespace {

int bad(const std::string& cmd, const std::string& what) {
  std::cerr << "floecoupler " << cmd << ": " << what << "\nusage:\n" << kReplayUsage;
  return exit_bad_input;
}

bool value_of(const std::vector<std::string>& args, std::size_t& k, std::string& v) {
  if (k + 1 >= args.size()) return false;
  v = args[++k];
  return true;
}

bool parse_role(const std::string& v, bus::Role& role) {
  if (v == "fluid") role = floe::v1::FLUID;
  else if (v == "ice") role = floe::v1::ICE;
  else return false;
  return true;
}

// Options common to both commands; returns 1 when consumed, 0 when not ours, -1 on error.
int common_option(const std::string& cmd, const std::vector<std::string>& args, std::size_t& k, ReplayOptions& o,
                  int& error) {
  const std::string& a = args[k];
  std::string v;
  if (a == "--tolerance") {
    char* end = nullptr;
    if (!value_of(args, k, v)) return error = bad(cmd, "--tolerance needs a relative tolerance, e.g. 1e-12"), -1;
    o.tolerance = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end || !(o.tolerance >= 0))
      return error = bad(cmd, "--tolerance " + v + ": expected a non-negative number"), -1;
    return 1;
  }
  if (a == "--set") {
    if (!value_of(args, k, v) || v.find('=') == std::string::npos)
      return error = bad(cmd, "--set needs KEY=VALUE, e.g. --set ice.material.youngs_modulus=6e7"), -1;
    o.overrides.push_back(v);
    return 1;
  }
  if (a == "--timeout-ms" || a == "--wait") {
    long n = 0;
    try {
      if (!value_of(args, k, v)) throw std::invalid_argument("");
      n = std::stol(v);
    } catch (...) {
      return error = bad(cmd, a + " needs a positive integer"), -1;
    }
    if (n <= 0) return error = bad(cmd, a + " " + v + ": expected a positive integer"), -1;
    (a == "--wait" ? o.wait_for_service_s : o.timeout_ms) = static_cast<std::uint32_t>(n);
    return 1;
  }
  if (a == "--keep-scratch") {
    o.keep_scratch = true;
    return 1;
  }
  return 0;
}

}  // namespace

int replay_command(const std::vector<std::string>& args) {
  ReplayOptions o;
  o.wait_for_service_s = 60;
  bool have_role = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    std::string v;
    int error = 0;
    const int c = common_option("replay", args, k, o, error);
    if (c < 0) return error;
    if (c > 0) continue;
    if (a == "--against") {
      if (!value_of(args, k, v) || !parse_role(v, o.role)) return bad("replay", "--against needs fluid or ice");
      have_role = true;
    } else if (a == "--service") {
      if (!value_of(args, k, v)) return bad("replay", "--service needs a command, e.g. --service \"ice_service --model rigid\"");
      std::istringstream words(v);
      for (std::string w; words >> w;) o.service_command.push_back(w);
      if (o.service_command.empty()) return bad("replay", "--service: empty command");
    } else if (a == "--") {
      o.service_command.assign(args.begin() + static_cast<long>(k) + 1, args.end());
      if (o.service_command.empty()) return bad("replay", "--: expected the service command after it");
      break;
    } else if (a.rfind("--", 0) == 0) {
      const std::string near = config::did_you_mean(
          a, {"--against", "--service", "--tolerance", "--set", "--timeout-ms", "--wait", "--keep-scratch"});
      return bad("replay", "unknown option " + a + (near.empty() ? "" : " (did you mean " + near + "?)"));
    } else if (o.trace.empty()) {
      o.trace = a;
    } else {
      return bad("replay", "more than one trace given (" + o.trace + ", " + a + ")");
    }
  }
  if (o.trace.empty()) return bad("replay", "expected a TRACE file");
  if (!have_role) return bad("replay", "expected --against fluid or --against ice");
  return replay_trace(o, std::cout, std::cerr);
}

int serve_command(const std::vector<std::string>& args) {
  ReplayOptions o;
  o.wait_for_service_s = 600;
  bool allow_remote = false;
  bool have_role = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    std::string v;
    int error = 0;
    const int c = common_option("serve", args, k, o, error);
    if (c < 0) return error;
    if (c > 0) continue;
    if (a == "--as") {
      bus::Role as{};
      if (!value_of(args, k, v) || !parse_role(v, as)) return bad("serve", "--as needs fluid or ice");
      o.role = as == floe::v1::FLUID ? floe::v1::ICE : floe::v1::FLUID;  // the live peer's role
      have_role = true;
    } else if (a == "--endpoint") {
      if (!value_of(args, k, v)) return bad("serve", "--endpoint needs a URL (ipc:///tmp/x.sock, tcp://127.0.0.1:5555)");
      o.endpoint = v;
    } else if (a == "--allow-remote") {
      allow_remote = true;
    } else if (a.rfind("--", 0) == 0) {
      const std::string near = config::did_you_mean(
          a, {"--as", "--endpoint", "--allow-remote", "--tolerance", "--set", "--timeout-ms", "--wait", "--keep-scratch"});
      return bad("serve", "unknown option " + a + (near.empty() ? "" : " (did you mean " + near + "?)"));
    } else if (o.trace.empty()) {
      o.trace = a;
    } else {
      return bad("serve", "more than one trace given (" + o.trace + ", " + a + ")");
    }
  }
  if (o.trace.empty()) return bad("serve", "expected a TRACE file");
  if (!have_role) return bad("serve", "expected --as fluid or --as ice (the recorded side to stand in for)");
  if (o.endpoint.empty()) return bad("serve", "expected --endpoint URL for the live service to connect to");
  // serve has no CURVE, and it hands the recorded case to whoever connects.
  if (reachable_from_other_hosts(o.endpoint) && !allow_remote)
    return bad("serve", "--endpoint " + o.endpoint + " accepts connections from other hosts; expected a loopback "
                        "address (tcp://127.0.0.1:PORT) or ipc://, or --allow-remote on a trusted network");
  return serve_trace(o, std::cout, std::cerr);
}

}  // namespace floe::coordinator
