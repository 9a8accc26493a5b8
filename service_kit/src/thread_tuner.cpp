#include "floe/service_kit/thread_tuner.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace floe::service_kit {

bool adaptive_threads_from_env() {
  const char* mode = std::getenv("FLOE_THREADS");
  if (mode == nullptr || std::string(mode) == "adaptive") return true;
  if (std::string(mode) == "fixed") return false;
  throw std::invalid_argument("FLOE_THREADS=" + std::string(mode) +
                              " is not a thread setting: expected adaptive (the default) or fixed");
}

ThreadTuner::ThreadTuner(int max_threads) {
  for (int c = std::max(1, max_threads); c > 1; c /= 2) counts_.push_back(c);
  counts_.push_back(1);
}

int ThreadTuner::threads() const { return trial_ >= 0 ? counts_[static_cast<std::size_t>(trial_)] : counts_[current_]; }

void ThreadTuner::record(double seconds) {
  if (counts_.size() < 2) return;
  if (trial_ >= 0) {
    if (trial_step_++ > 0) trial_sum_ += seconds;  // the first step at a new count warms the team up
    if (trial_step_ > kTrialSteps) end_trial();
    return;
  }
  current_sum_ += seconds;
  ++current_steps_;
  if (--until_trial_ > 0) return;
  // The neighbour to try: alternate down and up where both exist.
  const bool can_lower = current_ + 1 < counts_.size(), can_raise = current_ > 0;
  const bool lower = can_lower && (try_lower_ || !can_raise);
  try_lower_ = !lower;
  trial_ = static_cast<int>(lower ? current_ + 1 : current_ - 1);
  trial_step_ = 0;
  trial_sum_ = 0.0;
}

void ThreadTuner::end_trial() {
  const double trial_mean = trial_sum_ / kTrialSteps, current_mean = current_sum_ / current_steps_;
  if (trial_mean < 0.95 * current_mean) {
    current_ = static_cast<std::size_t>(trial_);
    interval_ = kMinInterval;
  } else {
    interval_ = std::min(2 * interval_, kMaxInterval);
  }
  trial_ = -1;
  current_sum_ = 0.0;
  current_steps_ = 0;
  until_trial_ = interval_;
}

}  // namespace floe::service_kit
