#pragma once
// summary.json, written when a run ends however it ends (completed, stopped, interrupted,
// failed): the case, the steps, the wall time and where it went, the floe's breakup, the heave
// (Fig. 12's Y_m), the solvers and builds, and where to go on from. Read back by RunSummary.
#include <filesystem>
#include <map>
#include <string>

#include "floe/bus/common.hpp"
#include "floe/coordinator/case_file.hpp"
#include "floe/coordinator/floe_observer.hpp"
#include "floe/coordinator/outputs.hpp"
#include "floe/coordinator/schedule.hpp"

namespace floe::coordinator {

struct RunTiming {
  double wall_s = 0.0;
  double bus_s = 0.0;   // messaging: round trips less the solvers' own time (0 in-process)
  double loop_s = 0.0;  // the macro-step loop, set-up left out
  double fluid_step_s = 0.0, ice_step_s = 0.0;  // the solvers' own step time within the loop
};

struct RunEnd {
  std::string status;           // completed | stopped | interrupted | failed
  std::string error;            // the one line of a failure or an interrupt; empty otherwise
  std::string ended_by;         // the run.stop_* rule that ended the run before t_end, if one did
  std::string last_checkpoint;  // "none" or "FOLDER (macro step N)"
};

struct RunRecord {
  const Case& c;
  bool in_process;
  const CouplingState& state;
  const Peers& peers;
  const FloeObserver& floe;
  const TimeSeries& series;
  const std::map<bus::Role, floe::v1::Hello>& hellos;
};

void write_run_summary(const std::filesystem::path& out, const RunRecord& run, const RunTiming& timing, const RunEnd& end);

}  // namespace floe::coordinator
