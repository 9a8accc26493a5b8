// Adaptive time step bound, paper Eq. 15 (Bouscasse et al. 2013):
//   dt_f <= 0.25 min( sqrt(h / a_max), h / (q_f + v_max) ),  q_f = 10 u_max.
// The coefficient 0.25 is the case's `cfl`.
#include <cmath>
#include <limits>

#include "floe/fluid/solver.hpp"

namespace floe::fluid {

// From the largest |a|^2 and |v|^2 over the fluid particles (the momentum pass reduces them
// while it writes a).
double eq15_time_step(double a2, double v2, double h, double sound_speed, double cfl) {
  const double a_max = std::sqrt(a2), v_max = std::sqrt(v2);
  const double by_a = a_max > 0.0 ? std::sqrt(h / a_max) : std::numeric_limits<double>::infinity();
  return cfl * std::min(by_a, h / (sound_speed + v_max));
}

}  // namespace floe::fluid
