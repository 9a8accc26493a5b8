#pragma once
// Monaghan's artificial viscosity (Monaghan & Gingold 1983), the one source for the fluid's
// Eq. 10, the ice's Eq. 11 and the fluid-ice pairs of Eqs. 18b/19. For an approaching pair
// (v_ij . x_ij < 0)
//   Pi_ij = (-alpha c mu_ij + beta mu_ij^2) / rhobar_ij,  mu_ij = h v_ij . x_ij / (r^2 + 0.01 h^2),
// and 0 otherwise: the caller chooses on the sign of v_ij . x_ij (a branch for doubles, a blend
// for SIMD lanes), so T is double or a lane type, the same operations per lane.
// Arguments: h2_001 = 0.01 * h * h, alpha_c = alpha * c (c the phase's sound speed).
namespace floe::sph {

template <class T>
inline T monaghan_mu(T vdotx, T r2, double h, double h2_001) {
  return h * vdotx / (r2 + h2_001);
}

template <class T>
inline T monaghan_pi(T mu, T rhobar, double alpha_c) {
  return -alpha_c * mu / rhobar;
}

template <class T>
inline T monaghan_pi(T mu, T rhobar, double alpha_c, double beta) {
  return (-alpha_c * mu + beta * mu * mu) / rhobar;
}

}  // namespace floe::sph
