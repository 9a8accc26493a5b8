#pragma once
// Pair terms of the fluid equations, one function per equation (docs/physics.md, "Fluid").
// Notation: x_ij = x_i - x_j, grad_i W_ij = F(r) x_ij with F = (dW/dr)/r < 0, V_j = m_j / rho_j.
// Templates on T = double or simd::vd (simd::lanes pairs at once, the same operations per lane).
#include "floe/fluid/simd.hpp"
#include "floe/sph/monaghan_viscosity.hpp"

namespace floe::fluid {

// Eq. 9, delta-SPH continuity, fluid-fluid pair:
//   V_j [rho_i v_ij + delta h c0 psi_ij] . grad_i W_ij,
//   psi_ij = 2 (rho_j - rho_i) x_ji / r^2 - (<grad rho>_i + <grad rho>_j).
// dh_c0 = delta * h * c0.
template <class T>
inline T continuity_pair(T vol_j, T rho_i, T rho_j, T vijx, T vijy, T xijx, T xijy, T r2, T gi_x,
                         T gi_y, T gj_x, T gj_y, T dh_c0, T gwx, T gwy) {
  const T c = 2.0 * (rho_j - rho_i) / r2;  // times x_ji = -x_ij
  const T psix = -c * xijx - (gi_x + gj_x);
  const T psiy = -c * xijy - (gi_y + gj_y);
  return vol_j * ((rho_i * vijx + dh_c0 * psix) * gwx + (rho_i * vijy + dh_c0 * psiy) * gwy);
}

// Eq. 10 with Monaghan's viscosity: the scalar s with dv_i/dt += -m_j s grad_i W_ij,
//   s = (p_i + p_j) / (rho_i rho_j) + Pi_ij,
//   Pi_ij = -alpha c mu_ij / rhobar_ij if v_ij . x_ij < 0 else 0,
//   mu_ij = h v_ij . x_ij / (r^2 + 0.01 h^2).
// The viscous term is computed for every pair and chosen without a branch (its sign test is
// a coin flip in still water): the same value as adding it under the if.
template <class T>
inline T momentum_pair(T p_i, T p_j, T rho_i, T rho_j, T vdotx, T r2, double h, double alpha_c,
                       double h2_001) {
  const T s = (p_i + p_j) / (rho_i * rho_j);
  const T mu = sph::monaghan_mu(vdotx, r2, h, h2_001);
  return pick(vdotx < T{}, s + sph::monaghan_pi(mu, T(0.5 * (rho_i + rho_j)), alpha_c), s);
}

// Eq. 12, XSPH: dx_i/dt = v_i + eps sum_j (m_j / rho_j) (v_j - v_i) W_ij; this is the pair
// weight (m_j / rho_j) W_ij of (v_j - v_i).
template <class T>
inline T xsph_pair(T vol_j, T w) { return vol_j * w; }

}  // namespace floe::fluid
