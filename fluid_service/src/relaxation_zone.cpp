// Relaxation zone (docs/fluid-model.md, "Relaxation zone"): each fluid particle in [0, L] has
// its velocity relaxed towards the target wave's at its place,
//   v <- v + (1 - exp(-dt sigma w(x))) (v_target - v),  w = relaxation_weight(x, L),
// with v_target taken at the Wheeler-stretched height y_s = y D / (D + eta_target) and the
// return current added to u. The exponential form makes the relaxation the same per unit
// time at any step (the n of Eqs. 14-15 changes dt). Positions and densities are left to the
// solver: the zone's elevation follows the target through continuity, and the wall behind
// it (make_wavemaker, PistonTransfer::flux) supplies the target's volume flux.
#include <algorithm>
#include <cmath>

#include "floe/fluid/solver.hpp"
#include "floe/fluid/target_wave.hpp"

namespace floe::fluid {

double FluidSolver::relaxation_rate() const {
  const auto& w = cfg_.wavemaker;
  return w.zone_rate > 0.0 ? w.zone_rate : 20.0 * std::sqrt(cfg_.gravity / cfg_.depth);
}

void FluidSolver::apply_relaxation_zone(double dt) {  // with a target_ (step() asks)
  const double zone = cfg_.wavemaker.zone_length, d = cfg_.depth;
  const double t = time_ - cfg_.wavemaker.start_time;
  const double rate = relaxation_rate(), current = target_->return_current(t);
  const std::size_t n = fp_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double x = fp_.x[i];
    if (!(x < zone)) continue;
    const double f = 1.0 - std::exp(-dt * rate * relaxation_weight(x, zone));
    const double eta = target_->elevation(x, t);
    const double ys = std::clamp(fp_.y[i] * d / (d + eta), 0.0, d);
    const WaveVelocity v = target_->velocity(x, ys, t);
    fp_.vx[i] += f * (v.u + current - fp_.vx[i]);
    fp_.vy[i] += f * (v.v - fp_.vy[i]);
  }
}

}  // namespace floe::fluid
