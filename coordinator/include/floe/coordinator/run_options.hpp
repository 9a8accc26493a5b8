#pragma once
// What `floecoupler run` is asked to do (its command line), and the exit codes users rely on:
// shared by the run and the parts it is made of (its folder, its services).
#include <filesystem>
#include <string>
#include <vector>

namespace floe::coordinator {

// Exit codes users rely on (docs/user-guide.md; docs/architecture.md, "Interfaces users rely on").
enum ExitCode : int {
  exit_done = 0,
  exit_bad_input = 2,
  exit_service_failed = 3,
  exit_numerical_failure = 4,
  exit_replay_mismatch = 5,
};

struct RunOptions {
  std::string case_file;
  std::vector<std::string> overrides;  // --set KEY=VALUE
  std::filesystem::path out_dir;       // --out (default out/<run.name>)
  std::string record_trace;            // --record
  std::filesystem::path resume_dir;    // --resume
  bool in_process = false;             // --in-process
  long stop_after_steps = 0;           // --stop-after: checkpoint and stop after N macro steps
  bool progress = true;
  bool plots = true;                   // --no-plots: skip tools/plot_run.py at the end
  bool quiet_summary = false;
  bool overwrite = false;              // --overwrite: a --out folder holding an earlier run is cleared
};

}  // namespace floe::coordinator
