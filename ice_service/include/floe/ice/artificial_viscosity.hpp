#pragma once
// The ice's Monaghan viscosity Pi_ij of Eq. 11 (floe/sph/monaghan_viscosity.hpp) on a pair given
// by its relative velocity and position; c is the ice sound speed q_I = sqrt(K / rho).
#include "floe/sph/monaghan_viscosity.hpp"

namespace floe::ice {

inline double artificial_viscosity(double vx_ij, double vy_ij, double x_ij, double y_ij, double r2,
                                   double rho_mean, double h, double sound_speed, double alpha,
                                   double beta) {
  const double vr = vx_ij * x_ij + vy_ij * y_ij;
  if (vr >= 0.0) return 0.0;
  return sph::monaghan_pi(sph::monaghan_mu(vr, r2, h, 0.01 * h * h), rho_mean, alpha * sound_speed, beta);
}

}  // namespace floe::ice
