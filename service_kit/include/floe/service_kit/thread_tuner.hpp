#pragma once
// Picks the number of OpenMP threads for a solver's steps by timing them. No fixed setting is
// best everywhere: on an idle machine every core helps, but beside another multi-threaded job
// a team's barriers wait for whichever thread was descheduled, and fewer threads can be several
// times faster (issue 33: the demo took 78-114 s beside a test suite against 14-24 s). The solvers
// give the same bits for any thread count, so changing it between steps changes nothing but the
// time. Used by every solver's handler unless FLOE_THREADS=fixed (bench_threads: the fastest
// setting measured in each of three conditions, docs/performance.md).
//
// The tuner runs at its current count and, every `interval` steps, tries a neighbouring count
// (the next one down or up in max, max/2, ..., 1, in turn) for a few steps after one warm-up
// step. A trial more than 5% faster than the current mean becomes the current count; a losing
// trial doubles the interval (up to kMaxInterval), so on a steady machine the trials cost well
// under 1% of the steps, and a change of load is found within kMaxInterval steps.
#include <cstddef>
#include <string>
#include <vector>

namespace floe::service_kit {

// Whether the solvers' handlers tune their thread count: FLOE_THREADS unset or "adaptive" (the
// default) or "fixed" (OpenMP's own count, OMP_NUM_THREADS). Throws std::invalid_argument with a
// one-line message for any other value.
bool adaptive_threads_from_env();

class ThreadTuner {
 public:
  static constexpr int kMinInterval = 32, kMaxInterval = 256, kTrialSteps = 4;

  // max_threads: the most the solver may use (omp_get_max_threads(), which OMP_NUM_THREADS sets).
  explicit ThreadTuner(int max_threads);

  int threads() const;           // the count for the next step
  void record(double seconds);   // the wall time of the step just taken at threads()
  int current() const { return counts_[current_]; }  // the count outside trials

 private:
  void end_trial();

  std::vector<int> counts_;  // max, max/2, ..., 1
  std::size_t current_ = 0;
  double current_sum_ = 0.0;  // steps at the current count since the last trial
  int current_steps_ = 0;
  int trial_ = -1;            // index into counts_ while a trial runs
  int trial_step_ = 0;
  double trial_sum_ = 0.0;
  int interval_ = kMinInterval, until_trial_ = kMinInterval;
  bool try_lower_ = true;
};

}  // namespace floe::service_kit
