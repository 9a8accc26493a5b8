#pragma once
// Progress of a run: a one-line bar redrawn in place on a terminal, otherwise a log line
// every few seconds (batch jobs, CI).
#include <chrono>
#include <cstdint>
#include <string>

namespace floe::coordinator {

struct ProgressSample {
  double t_s = 0.0, t_end_s = 0.0;
  std::uint64_t macro_step = 0;
  std::uint32_t n = 0;
  std::uint64_t fluid_particles = 0, ice_particles = 0;
  std::uint32_t pieces = 0;
};

// Wall seconds left at the rate so far: `elapsed` wall seconds took the run from t_start to
// t_now (a resumed run starts at its checkpoint's time, not 0); 0 before any progress.
double remaining_seconds(double elapsed, double t_start, double t_now, double t_end);

class Progress {
 public:
  explicit Progress(bool enabled);
  void update(const ProgressSample& s);
  void finish();  // ends the bar's line

 private:
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
  std::uint64_t start_step_ = 0;
  double start_t_ = 0.0;
  bool first_ = true;
  bool drawn_ = false;
};

}  // namespace floe::coordinator
