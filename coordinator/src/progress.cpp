#include "floe/coordinator/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace floe::coordinator {

double remaining_seconds(double elapsed, double t_start, double t_now, double t_end) {
  const double done = t_now - t_start;
  return done > 0.0 && elapsed > 0.0 && t_end > t_now ? elapsed * (t_end - t_now) / done : 0.0;
}

Progress::Progress(bool enabled) : enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void Progress::update(const ProgressSample& s) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (first_) {
    first_ = false;
    start_ = now;
    start_step_ = s.macro_step;
    start_t_ = s.t_s;
  }
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_last < (tty_ ? 0.2 : 5.0) && s.t_s < s.t_end_s) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = s.t_end_s > 0 ? std::min(1.0, s.t_s / s.t_end_s) : 1.0;
  const double steps_per_s = elapsed > 0 ? static_cast<double>(s.macro_step - start_step_) / elapsed : 0.0;
  const double eta = remaining_seconds(elapsed, start_t_, s.t_s, s.t_end_s);
  char line[256];
  std::snprintf(line, sizeof line, "t %.4g/%.4g s  step %llu  n %u  fluid %llu  ice %llu  pieces %u  %.1f steps/s  ETA %.0f s",
                s.t_s, s.t_end_s, static_cast<unsigned long long>(s.macro_step), s.n,
                static_cast<unsigned long long>(s.fluid_particles), static_cast<unsigned long long>(s.ice_particles),
                s.pieces, steps_per_s, eta);
  if (tty_) {
    const int width = 24;
    const int filled = static_cast<int>(frac * width);
    std::fprintf(stderr, "\r[%.*s%*s] %3.0f%% %s\033[K", filled, "########################", width - filled, "",
                 100.0 * frac, line);
    drawn_ = true;
  } else {
    std::fprintf(stderr, "floecoupler: %3.0f%% %s\n", 100.0 * frac, line);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_ && tty_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace floe::coordinator
