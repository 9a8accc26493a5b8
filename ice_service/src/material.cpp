#include <cmath>
#include <numbers>

#include "floe/ice/material.hpp"

namespace floe::ice {

DruckerPrager derive_drucker_prager(const Material& m) {
  DruckerPrager dp;
  const double E = m.youngs_modulus, nu = m.poisson_ratio;
  dp.bulk_modulus = E / (3.0 * (1.0 - 2.0 * nu));
  dp.shear_modulus = E / (2.0 * (1.0 + nu));
  const double phi = m.friction_angle_deg * std::numbers::pi / 180.0;
  const double psi = m.dilatancy_ratio * phi;
  const double sp = std::sin(phi), spsi = std::sin(psi);
  const double sqrt3 = std::sqrt(3.0);
  // (A.4): eta with the friction angle, eta-bar with the dilatancy angle psi.
  dp.eta = 6.0 * sp / (sqrt3 * (3.0 - sp));
  dp.eta_bar = 6.0 * spsi / (sqrt3 * (3.0 - spsi));
  dp.xi = 6.0 * std::cos(phi) / (sqrt3 * (3.0 - sp));  // (A.6)
  // (A.9): sigma_c = ratio sigma_f; phi = asin((sigma_c - sigma_t) / (sigma_c + sigma_t)) fixes
  // sigma_t; c_0 = sigma_c sigma_t / (sigma_c - sigma_t) tan(phi) is the Mohr-Coulomb cohesion.
  dp.compressive_strength = m.compressive_to_flexural * m.flexural_strength * m.strength_scale;
  dp.tensile_strength = dp.compressive_strength * (1.0 - sp) / (1.0 + sp);
  dp.cohesion0 = dp.compressive_strength * dp.tensile_strength /
                 (dp.compressive_strength - dp.tensile_strength) * std::tan(phi);
  dp.cohesion_residual = m.residual_ratio * dp.cohesion0;
  dp.softening_modulus = m.softening * dp.cohesion0;
  return dp;
}

// Elastic plane strain with sigma_yy = 0: sigma = diag(S, 0, nu S), so
// I_1 = S (1 + nu) / 3 and sqrt(J_2) = |S| sqrt((1 - nu + nu^2) / 3). F = 0 gives
// |S| (sqrt((1 - nu + nu^2) / 3) +- eta (1 + nu) / 3) = xi c_0.
double plane_strain_tensile_yield(const DruckerPrager& dp, double nu) {
  const double a = std::sqrt((1.0 - nu + nu * nu) / 3.0), b = dp.eta * (1.0 + nu) / 3.0;
  return dp.xi * dp.cohesion0 / (a + b);
}

double plane_strain_compressive_yield(const DruckerPrager& dp, double nu) {
  const double a = std::sqrt((1.0 - nu + nu * nu) / 3.0), b = dp.eta * (1.0 + nu) / 3.0;
  return dp.xi * dp.cohesion0 / (a - b);
}

}  // namespace floe::ice
