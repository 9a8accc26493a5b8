// Continuity, paper Eq. 9 (delta-SPH, Antuono et al. 2010) over fluid neighbours, plus the wall
// dummies' kinematic term, evaluated at x^{n+1} with the half-step velocities; then
// rho^{n+1} = rho^n + dt drho and p^{n+1} from Eq. 3. Updating the density in the drift with
// v^{n+1/2} makes (rho, v) a leapfrog pair: the acoustic modes neither grow nor decay.
#include <cmath>

#include "floe/fluid/pair_terms.hpp"
#include "floe/fluid/solver.hpp"

namespace floe::fluid {

void FluidSolver::compute_continuity(double dt) {
  const std::size_t n = fp_.size();
  const std::uint32_t nf = nbr_.n_fluid;
  const double dh_c0 = cfg_.delta * kernel_.h() * eos_.sound_speed();
  const double wall_vol = particle_area_;  // V_w: the lattice's area per particle
  const double* x = fp_.x.data();
  const double* y = fp_.y.data();
  const double* vx = fp_.vx.data();
  const double* vy = fp_.vy.data();
  const double* rho = fp_.rho.data();
  const double* m = fp_.mass.data();
  const double* grx = fp_.grx.data();
  const double* gry = fp_.gry.data();
  double* drho_out = fp_.drho.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t* row = nbr_.row(i);
    const std::uint32_t c = nbr_.count[i];
    const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], ri = rho[i];
    const double gix = grx[i], giy = gry[i];
    double drho = 0.0;
    for (std::uint32_t k = 0; k < c; ++k) {
      const std::uint32_t j = row[k];
      if (j < nf) {
        const double dx = xi - x[j], dy = yi - y[j];  // x_ij
        const double r2 = dx * dx + dy * dy;
        const double f = kernel_.gradient_factor(std::sqrt(r2));
        const double rj = rho[j];
        drho += continuity_pair(m[j] / rj, ri, rj, vxi - vx[j], vyi - vy[j], dx, dy, r2, gix,
                                giy, grx[j], gry[j], dh_c0, f * dx, f * dy);
      } else {
        const std::size_t w = j - nf;
        const double dx = xi - wp_.x[w], dy = yi - wp_.y[w];
        const double f = kernel_.gradient_factor(std::sqrt(dx * dx + dy * dy));
        // Eq. 9 with the wall's own velocity (no diffusive term across walls).
        drho += ri * wall_vol * ((vxi - wp_.vx[w]) * f * dx + (vyi - wp_.vy[w]) * f * dy);
      }
    }
    drho_out[i] = drho;
  }
  if (dt > 0.0) advance_density(fp_.drho, dt);
}

void FluidSolver::advance_density(const std::vector<double>& rate, double dt) {
  const std::size_t n = fp_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    fp_.rho[i] += dt * rate[i];
    fp_.p[i] = eos_.pressure(fp_.rho[i]);
  }
}

}  // namespace floe::fluid
