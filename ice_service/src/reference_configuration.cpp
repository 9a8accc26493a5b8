#include "floe/ice/reference_configuration.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace floe::ice {

namespace {

constexpr int kQ = 5;  // quadratic basis (xi, eta, xi^2/2, xi eta, eta^2/2), lengths in dx

// Solves A z = e_0 and A z = e_1 (the two gradient rows of A^-1; A symmetric) by Gaussian
// elimination with partial pivoting. False when a pivot falls below `rel` of the largest
// diagonal entry (the neighbours do not determine the fit).
bool gradient_rows(std::array<double, kQ * kQ> a, std::array<double, kQ> (&z)[2], double rel) {
  double scale = 0.0;
  for (int r = 0; r < kQ; ++r) scale = std::max(scale, std::abs(a[r * kQ + r]));
  std::array<double, kQ * 2> b{};
  b[0 * 2 + 0] = 1.0;
  b[1 * 2 + 1] = 1.0;
  for (int c = 0; c < kQ; ++c) {
    int p = c;
    for (int r = c + 1; r < kQ; ++r)
      if (std::abs(a[r * kQ + c]) > std::abs(a[p * kQ + c])) p = r;
    if (!(std::abs(a[p * kQ + c]) > rel * scale)) return false;
    if (p != c) {
      for (int k = 0; k < kQ; ++k) std::swap(a[c * kQ + k], a[p * kQ + k]);
      std::swap(b[c * 2], b[p * 2]);
      std::swap(b[c * 2 + 1], b[p * 2 + 1]);
    }
    for (int r = c + 1; r < kQ; ++r) {
      const double f = a[r * kQ + c] / a[c * kQ + c];
      for (int k = c; k < kQ; ++k) a[r * kQ + k] -= f * a[c * kQ + k];
      b[r * 2] -= f * b[c * 2];
      b[r * 2 + 1] -= f * b[c * 2 + 1];
    }
  }
  for (int col = 0; col < 2; ++col)
    for (int r = kQ - 1; r >= 0; --r) {
      double v = b[r * 2 + col];
      for (int k = r + 1; k < kQ; ++k) v -= a[r * kQ + k] * z[col][k];
      z[col][r] = v / a[r * kQ + r];
    }
  return true;
}

}  // namespace

void ReferenceConfiguration::rebuild(const BondList& bonds, std::span<const double> x0,
                                     std::span<const double> y0, const sph::WendlandC2& kernel,
                                     double dx, ReferenceFit fit) {
  const std::size_t n = bonds.particle_count();
  start_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] = start_[i] + bonds.neighbours(i).size();
  gx_.assign(start_[n], 0.0);
  gy_.assign(start_[n], 0.0);
  reverse_.assign(start_[n], 0);
  fit_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto nb = bonds.neighbours(i);
    // Linear moments (Eq. 13 on X) and the quadratic normal matrix, both with w = W / r^2.
    Mat2 m;
    std::array<double, kQ * kQ> a{};
    for (std::uint32_t j : nb) {
      const double X = x0[j] - x0[i], Y = y0[j] - y0[i];
      const double r2 = X * X + Y * Y;
      const double w = kernel.value(std::sqrt(r2)) / r2;
      m.xx += w * X * X;
      m.xy += w * X * Y;
      m.yy += w * Y * Y;
      const double xi = X / dx, eta = Y / dx;
      const std::array<double, kQ> p{xi, eta, 0.5 * xi * xi, xi * eta, 0.5 * eta * eta};
      for (int r = 0; r < kQ; ++r)
        for (int c = 0; c < kQ; ++c) a[r * kQ + c] += w * dx * dx * p[r] * p[c];
    }
    m.yx = m.xy;
    std::array<double, kQ> z[2];
    const bool quad = fit == ReferenceFit::quadratic && gradient_rows(a, z, 1e-6);
    const double tr = m.xx + m.yy;
    // Same spanning test as the updated SFDI (sfdi.hpp): det relative to the trace squared.
    const bool lin = det(m) > 1e-8 * tr * tr;
    if (!quad && !lin) continue;
    fit_[i] = quad ? 2 : 1;
    const Mat2 minv = lin ? inverse(m, 0.0) : Mat2{};
    std::size_t k = start_[i];
    for (std::uint32_t j : nb) {
      const double X = x0[j] - x0[i], Y = y0[j] - y0[i];
      const double r2 = X * X + Y * Y;
      const double w = kernel.value(std::sqrt(r2)) / r2;
      if (quad) {
        const double xi = X / dx, eta = Y / dx;
        const std::array<double, kQ> p{xi, eta, 0.5 * xi * xi, xi * eta, 0.5 * eta * eta};
        double sx = 0.0, sy = 0.0;
        for (int r = 0; r < kQ; ++r) {
          sx += z[0][r] * p[r];
          sy += z[1][r] * p[r];
        }
        // d/dX = (1/dx) d/dxi; the normal matrix carried w dx^2.
        gx_[k] = w * dx * sx;
        gy_[k] = w * dx * sy;
      } else {
        gx_[k] = w * (minv.xx * X + minv.xy * Y);
        gy_[k] = w * (minv.yx * X + minv.yy * Y);
      }
      // Lists are short (about 20) and not sorted by index: search.
      const auto nj = bonds.neighbours(j);
      reverse_[k] = static_cast<std::uint32_t>(
          std::find(nj.begin(), nj.end(), static_cast<std::uint32_t>(i)) - nj.begin());
      ++k;
    }
  }
}

}  // namespace floe::ice
