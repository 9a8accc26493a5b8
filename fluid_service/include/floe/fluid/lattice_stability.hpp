#pragma once
// Linear stability of a uniformly compressed SPH particle lattice (docs/fluid-model.md,
// "Lattice stability"). Used by tests and to choose h/dx; not called while stepping.
//
// Perturb the particles of an infinite lattice (spacing vectors a1, a2, pressure p0 > 0, no
// gravity) by dx_j = X exp(i k . x_j). Linearising Eq. 10 (either symmetric pressure form) and
// Eq. 9 (without the diffusive term) gives  X'' = -A(k) X  with
//   A(k) = (m / rho^2) [ 2 p0 K(k) + (c^2 - 2 p0 / rho) rho V S S^T ],
//   K(k) = sum_j (1 - cos k.r_j) Hess W(r_j),   S(k) = sum_j sin(k.r_j) grad_i W_ij,
// over the lattice offsets r_j. The sound-speed term only stiffens the mode along S; the
// "geometric" term 2 p0 K has no sound-speed counterpart, so where K has a negative eigenvalue
// the lattice is unstable with growth rate sqrt(-lambda_min(A)) ~ sqrt(p0 / rho) / h.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "floe/sph/kernel.hpp"

namespace floe::fluid {

struct LatticeVectors {
  double a1x, a2x, a2y;  // a1 = (a1x, 0), a2 = (a2x, a2y), m
};

inline LatticeVectors square_lattice(double dx) { return {dx, 0.0, dx}; }
// Triangular lattice with the same area per particle dx^2.
inline LatticeVectors hexagonal_lattice(double dx) {
  const double s = dx / std::sqrt(std::sqrt(3.0) / 2.0);
  return {s, 0.5 * s, 0.5 * std::sqrt(3.0) * s};
}

// Largest growth rate (1/s) over an n x n sampling of the Brillouin zone; 0 if stable.
inline double lattice_growth_rate(const sph::WendlandC2& kernel, LatticeVectors l, double p0,
                                  double rho, double c, int n = 61) {
  const double h = kernel.h(), support = kernel.support();
  const double vol = l.a1x * l.a2y, m = rho * vol;
  const long range = static_cast<long>(std::ceil(support / std::min(l.a1x, l.a2y))) + 2;
  // Reciprocal vectors b1 = 2 pi (1/a1x, -a2x/(a1x a2y)), b2 = 2 pi (0, 1/a2y).
  const double tp = 2.0 * std::numbers::pi;
  const double b1x = tp / l.a1x, b1y = -tp * l.a2x / vol, b2y = tp / l.a2y;
  double worst = 0.0;
  for (int u1 = 0; u1 < n; ++u1)
    for (int u2 = 0; u2 < n; ++u2) {
      const double s1 = u1 / (n - 1.0) - 0.5, s2 = u2 / (n - 1.0) - 0.5;
      const double kx = s1 * b1x, ky = s1 * b1y + s2 * b2y;
      double kxx = 0, kxy = 0, kyy = 0, sx = 0, sy = 0;
      for (long i = -range; i <= range; ++i)
        for (long j = -range; j <= range; ++j) {
          if (i == 0 && j == 0) continue;
          const double rx = i * l.a1x + j * l.a2x, ry = j * l.a2y, r = std::hypot(rx, ry);
          if (r >= support) continue;
          // Hess W = F I + (dF/dr / r) r r^T with F = (dW/dr) / r.
          const double q = r / h, t = 1.0 - 0.5 * q;
          const double f = kernel.gradient_factor(r);
          const double dfr = kernel.gradient_factor(0.0) * 3.0 * t * t * (-0.5 / h) / r;
          const double one_cos = 1.0 - std::cos(kx * rx + ky * ry), sn = std::sin(kx * rx + ky * ry);
          kxx += one_cos * (f + dfr * rx * rx);
          kxy += one_cos * dfr * rx * ry;
          kyy += one_cos * (f + dfr * ry * ry);
          sx += sn * (-f * rx);  // grad_i W_ij at x_ij = -r_j
          sy += sn * (-f * ry);
        }
      const double cs = (c * c - 2.0 * p0 / rho) * rho * vol, pre = m / (rho * rho);
      const double axx = pre * (2 * p0 * kxx + cs * sx * sx);
      const double axy = pre * (2 * p0 * kxy + cs * sx * sy);
      const double ayy = pre * (2 * p0 * kyy + cs * sy * sy);
      const double half_tr = 0.5 * (axx + ayy), det = axx * ayy - axy * axy;
      const double lam = half_tr - std::sqrt(std::max(0.0, half_tr * half_tr - det));
      worst = std::min(worst, lam);
    }
  return std::sqrt(-worst);
}

}  // namespace floe::fluid
