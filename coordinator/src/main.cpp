// floecoupler: the command line (docs/user-guide.md; docs/architecture.md, "Interfaces users rely on").
// Only wiring here.
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "floe/bus/trace.hpp"
#include "floe/config/section.hpp"
#include "floe/coordinator/check.hpp"
#include "floe/coordinator/keygen.hpp"
#include "floe/coordinator/replay.hpp"
#include "floe/coordinator/run.hpp"
#include "floe/coordinator/sweep.hpp"
#include "floe/service_kit/thread_tuner.hpp"
#include "floe/build_version.hpp"

namespace {

using namespace floe::coordinator;

const char* kUsage =
    "usage:\n"
    "  floecoupler run CASE.yaml [--out DIR] [--set KEY=VALUE]... [--record TRACE] [--in-process]\n"
    "                  [--stop-after STEPS] [--no-progress] [--no-plots] [--overwrite]\n"
    "  floecoupler run --resume DIR [--set KEY=VALUE]... [--record TRACE] [--in-process] [--stop-after STEPS]\n"
    "                  [--no-progress] [--no-plots]\n"
    "  floecoupler check CASE.yaml [--set KEY=VALUE]...\n"
    "  floecoupler sweep CASE.yaml [--from R] [--to R] [--step 0.0025] [--strain 0.1]  # minimum breaking H\n"
    "                  [--out DIR] [--set KEY=VALUE]... [--in-process]\n"
    "  floecoupler trace info|dump TRACE\n"
    "  floecoupler keygen DIR                          # CURVE key pair: DIR/public.key, DIR/secret.key\n";
const char* kUsageReplay = floe::coordinator::kReplayUsage;

int usage_error(const std::string& what) {
  std::cerr << "floecoupler: " << what << "\n" << kUsage;
  return exit_bad_input;
}

// Value of an option that takes one; advances k.
bool take_value(const std::vector<std::string>& args, std::size_t& k, std::string& out) {
  if (k + 1 >= args.size() || args[k + 1].rfind("--", 0) == 0) return false;
  out = args[++k];
  return true;
}

int command_run(const std::vector<std::string>& args) {
  RunOptions o;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    std::string v;
    if (a == "--out") {
      if (!take_value(args, k, v)) return usage_error("run: --out needs a folder");
      o.out_dir = v;
    } else if (a == "--set") {
      if (!take_value(args, k, v)) return usage_error("run: --set needs KEY=VALUE, e.g. --set run.t_end=2.0");
      if (v.find('=') == std::string::npos) return usage_error("run: --set " + v + ": expected KEY=VALUE");
      o.overrides.push_back(v);
    } else if (a == "--record") {
      if (!take_value(args, k, v)) return usage_error("run: --record needs a trace file path");
      o.record_trace = v;
    } else if (a == "--resume") {
      if (!take_value(args, k, v)) return usage_error("run: --resume needs the output folder of an earlier run");
      o.resume_dir = v;
    } else if (a == "--stop-after") {
      if (!take_value(args, k, v)) return usage_error("run: --stop-after needs a number of macro steps");
      try {
        o.stop_after_steps = std::stol(v);
      } catch (...) {
        return usage_error("run: --stop-after " + v + ": expected a positive integer");
      }
      if (o.stop_after_steps <= 0) return usage_error("run: --stop-after " + v + ": expected a positive integer");
    } else if (a == "--in-process") {
      o.in_process = true;
    } else if (a == "--no-progress") {
      o.progress = false;
    } else if (a == "--no-plots") {
      o.plots = false;
    } else if (a == "--overwrite") {
      o.overwrite = true;
    } else if (a.rfind("--", 0) == 0) {
      const std::string near = floe::config::did_you_mean(
          a, {"--out", "--set", "--record", "--resume", "--in-process", "--stop-after", "--no-progress", "--no-plots",
              "--overwrite"});
      return usage_error("run: unknown option " + a + (near.empty() ? "" : " (did you mean " + near + "?)"));
    } else if (o.case_file.empty()) {
      o.case_file = a;
    } else {
      return usage_error("run: more than one case file given (" + o.case_file + ", " + a + ")");
    }
  }
  if (o.case_file.empty() && o.resume_dir.empty()) return usage_error("run: expected CASE.yaml or --resume DIR");
  if (!o.record_trace.empty() && o.in_process)
    return usage_error("run: --record needs the services (the trace is the bus traffic); drop --in-process");
  return run_case(o);
}

int command_check(const std::vector<std::string>& args) {
  std::string file;
  std::vector<std::string> overrides;
  for (std::size_t k = 0; k < args.size(); ++k) {
    std::string v;
    if (args[k] == "--set") {
      if (!take_value(args, k, v)) return usage_error("check: --set needs KEY=VALUE");
      if (v.find('=') == std::string::npos) return usage_error("check: --set " + v + ": expected KEY=VALUE");
      overrides.push_back(v);
    } else if (args[k].rfind("--", 0) == 0) {
      return usage_error("check: unknown option " + args[k]);
    } else if (file.empty()) {
      file = args[k];
    } else {
      return usage_error("check: more than one case file given");
    }
  }
  if (file.empty()) return usage_error("check: expected CASE.yaml");
  return check_case(file, overrides, std::cout);
}

int command_trace(const std::vector<std::string>& args) {
  if (args.size() != 2 || (args[0] != "info" && args[0] != "dump"))
    return usage_error("trace: expected `trace info TRACE` or `trace dump TRACE`");
  return args[0] == "info" ? floe::bus::trace_info(args[1], std::cout) : floe::bus::trace_dump(args[1], std::cout);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage << kUsageReplay;
    return args.empty() ? exit_bad_input : exit_done;
  }
  if (args[0] == "--version") {
    std::cout << "floecoupler " << floe::build_version() << " (protocol v" << floe::bus::kProtocolVersion << ")\n";
    return exit_done;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    // The command's own usage: its lines of the summary (replay has its own text).
    if (cmd == "replay") {
      std::cout << kUsageReplay;
      return exit_done;
    }
    std::string lines;
    std::istringstream all(kUsage);
    bool mine = false;
    for (std::string line; std::getline(all, line);) {
      if (line.rfind("  floecoupler ", 0) == 0) mine = line.rfind("  floecoupler " + cmd + " ", 0) == 0;
      if (mine) lines += line + "\n";
    }
    std::cout << "usage:\n" << (lines.empty() ? std::string(kUsage) : lines);
    return exit_done;
  }
  try {  // the solvers, in this process or the services it starts, read it
    floe::service_kit::adaptive_threads_from_env();
  } catch (const std::invalid_argument& e) {
    std::cerr << "floecoupler: " << e.what() << "\n";
    return exit_bad_input;
  }
  if (cmd == "run") return command_run(args);
  if (cmd == "check") return command_check(args);
  if (cmd == "sweep") return sweep_command(args);
  if (cmd == "trace") return command_trace(args);
  if (cmd == "replay") return replay_command(args);
  if (cmd == "serve") return serve_command(args);
  if (cmd == "keygen") return keygen_command(args);
  const std::string near = floe::config::did_you_mean(cmd, {"run", "check", "sweep", "trace", "replay", "serve", "keygen"});
  return usage_error("unknown command '" + cmd + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}
