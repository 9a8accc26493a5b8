#include "floe/coordinator/series_recorder.hpp"

#include <algorithm>
#include <cmath>

#include "floe/coordinator/diagnostic.hpp"

namespace floe::coordinator {

// The solvers' own diagnostics become time-series columns, in the order of their first reply.
void SeriesRecorder::collect_diagnostic_names(const CouplingState& state, const Peers& peers) {
  if (peers.fluid)
    for (const auto& s : state.fluid.diagnostics())
      fluid_diag_.push_back(s.name());
  if (peers.ice)
    for (const auto& s : state.ice.diagnostics())
      ice_diag_.push_back(s.name());
  crack_column_ = peers.ice && FloeObserver::reports_cracks(state.ice);
}

void SeriesRecorder::start(const CouplingState& state, const Peers& peers) {
  collect_diagnostic_names(state, peers);
  series_.set_columns(columns(peers));
}

void SeriesRecorder::resume(const CouplingState& state, const Peers& peers, std::vector<std::string> names,
                            std::vector<std::vector<double>> rows) {
  series_.restore(std::move(names), std::move(rows));
  collect_diagnostic_names(state, peers);
  const std::vector<std::string> now = columns(peers);
  const std::vector<std::string>& kept = series_.columns();
  checkpoint_column_source_.clear();
  if (kept == now) return;
  // Resumed from a checkpoint of an older version, whose time series has other columns: keep
  // its columns, filled by name (NaN for one this version no longer has).
  for (const auto& c : kept) {
    const auto it = std::find(now.begin(), now.end(), c);
    checkpoint_column_source_.push_back(it == now.end() ? -1 : it - now.begin());
  }
}

std::vector<std::string> SeriesRecorder::columns(const Peers& peers) const {
  // dt_*_s: the step just taken; *_bound_s: the bounds the solvers reported after it (Eqs.
  // 14-15), from which the next step's n is chosen.
  // frozen_force_bound_s: run.frozen_force_crossings x th / q_I (0: off or not coupled).
  std::vector<std::string> c = {"t_s",           "macro_step",  "n", "dt_fluid_s", "dt_ice_s",
                                "fluid_bound_s", "ice_bound_s", "frozen_force_bound_s"};
  if (run_.depth_m > 0) c.insert(c.begin() + 1, "t_nd");
  if (run_.schedule == ScheduleKind::subiterated) {
    c.push_back("subiteration_passes");
    c.push_back("subiteration_residual");
  }
  if (peers.ice) {
    // pieces: across the floe (BreakupTracker::pieces_across); fragments: every connected part,
    // chips crushed off a corner or a face included.
    for (const char* k : {"pieces", "broken_bonds", "max_plastic_strain", "heave_m", "fracture_events", "fragments"})
      c.push_back(k);
    if (crack_column_) c.push_back("through_cracks");  // CrackTracker::through_count
    if (peers.fluid) {
      c.push_back("force_x_N");
      c.push_back("force_y_N");
    }
    for (const auto& d : ice_diag_) c.push_back("ice_" + d);
  }
  for (const auto& d : fluid_diag_) c.push_back("fluid_" + d);
  return c;
}

void SeriesRecorder::record(const CouplingState& state, const Peers& peers, const FloeObserver& floe) {
  std::vector<double> row = {state.time_s, static_cast<double>(state.macro_step), static_cast<double>(state.n),
                             state.dt_fluid, state.dt_ice, peers.fluid ? state.fluid.dt_bound() : 0.0,
                             peers.ice ? state.ice.dt_bound() : 0.0, frozen_force_bound(state, peers, run_)};
  if (run_.depth_m > 0) row.insert(row.begin() + 1, state.time_s / run_.time_unit_s());
  if (run_.schedule == ScheduleKind::subiterated) {
    row.push_back(static_cast<double>(state.subiteration_passes));
    row.push_back(state.subiteration_residual);
  }
  if (peers.ice) {
    const BreakupTracker& breakup = floe.breakup();
    row.push_back(static_cast<double>(breakup.pieces_across()));
    row.push_back(static_cast<double>(state.ice.broken_bonds()));
    row.push_back(state.ice.max_plastic_strain());
    row.push_back(breakup.heave_m(state.ice));
    row.push_back(static_cast<double>(breakup.events().size()));
    row.push_back(state.ice.pieces());
    if (crack_column_) row.push_back(static_cast<double>(floe.cracks().through_count()));
    if (peers.fluid) {
      double fx = 0, fy = 0;
      for (double v : state.fluid.forces_on_ice().fx()) fx += v;
      for (double v : state.fluid.forces_on_ice().fy()) fy += v;
      row.push_back(fx);
      row.push_back(fy);
    }
    for (const auto& d : ice_diag_) row.push_back(diagnostic(state.ice.diagnostics(), d));
  }
  for (const auto& d : fluid_diag_) row.push_back(diagnostic(state.fluid.diagnostics(), d));
  if (!checkpoint_column_source_.empty()) {
    std::vector<double> by_name(checkpoint_column_source_.size(), NAN);
    for (std::size_t k = 0; k < by_name.size(); ++k)
      if (checkpoint_column_source_[k] >= 0) by_name[k] = row[static_cast<std::size_t>(checkpoint_column_source_[k])];
    row = std::move(by_name);
  }
  series_.append(row);
}

}  // namespace floe::coordinator
