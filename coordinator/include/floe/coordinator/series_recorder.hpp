#pragma once
// The run's time series, one row per macro step: time, the step and its bounds (Eqs. 14-15),
// the floe's breakup, the coupling force, and every diagnostic the solvers send, as columns
// named in the order of the reply the run starts or resumes with. A run resumed from an older
// version's checkpoint keeps that checkpoint's columns.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "floe/coordinator/case_file.hpp"
#include "floe/coordinator/floe_observer.hpp"
#include "floe/coordinator/outputs.hpp"
#include "floe/coordinator/schedule.hpp"

namespace floe::coordinator {

class SeriesRecorder {
 public:
  SeriesRecorder(const std::filesystem::path& out, const RunSettings& run)
      : run_(run), series_(out / "timeseries.csv", out / "timeseries.h5") {}

  // A fresh run: the columns from the first replies.
  void start(const CouplingState& state, const Peers& peers);
  // A resumed run: the checkpoint's rows, and its columns filled by name from this version's.
  void resume(const CouplingState& state, const Peers& peers, std::vector<std::string> columns,
              std::vector<std::vector<double>> rows);
  void record(const CouplingState& state, const Peers& peers, const FloeObserver& floe);

  const TimeSeries& series() const { return series_; }
  void write_hdf5() const { series_.write_hdf5(); }

 private:
  void collect_diagnostic_names(const CouplingState& state, const Peers& peers);
  std::vector<std::string> columns(const Peers& peers) const;

  const RunSettings& run_;
  TimeSeries series_;
  std::vector<std::string> fluid_diag_, ice_diag_;
  bool crack_column_ = false;
  std::vector<std::ptrdiff_t> checkpoint_column_source_;  // empty: the row is already in column order
};

}  // namespace floe::coordinator
