#include "floe/ice/floating_beam.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Dense>

namespace floe::ice {

// In complex amplitudes, w = Re(W(x) e^{-i omega t}): E' I W'''' + (rho_w g - rho_I th omega^2) W
// = rho_w g a e^{ikx}. W is the particular solution plus the four free waves e^{lambda x},
// lambda^4 = -K / E'I, whose coefficients make W'' = W''' = 0 (no moment, no shear) at both ends.
WaveBending wave_bending(const FloatingBeam& b, double amplitude, double k, double omega) {
  using C = std::complex<double>;
  const double EI = b.youngs_modulus / (1.0 - b.poisson_ratio * b.poisson_ratio) *
                    std::pow(b.thickness, 3) / 12.0;
  const double K = b.water_density * b.gravity - b.ice_density * b.thickness * omega * omega;
  const C forced = b.water_density * b.gravity * amplitude / (EI * std::pow(k, 4) + K);
  const C ik(0.0, k);
  auto particular = [&](double x, int d) { return forced * std::pow(ik, d) * std::exp(ik * x); };
  // The four roots of lambda^4 = -K / E'I (K < 0 only past the floe's own heave resonance).
  const C q(-K / EI, 0.0);
  Eigen::Vector4cd lambda;
  for (int j = 0; j < 4; ++j)
    lambda[j] = std::polar(std::pow(std::abs(q), 0.25), (std::arg(q) + 2.0 * std::numbers::pi * j) / 4.0);
  const double half = 0.5 * b.length;
  Eigen::Matrix4cd A;
  Eigen::Vector4cd rhs;
  int row = 0;
  for (double x : {-half, half})
    for (int d : {2, 3}) {
      for (int j = 0; j < 4; ++j) A(row, j) = std::pow(lambda[j], d) * std::exp(lambda[j] * x);
      rhs[row++] = -particular(x, d);
    }
  const Eigen::Vector4cd coef = A.colPivHouseholderQr().solve(rhs);
  WaveBending best;
  constexpr int samples = 400;
  for (int s = 0; s <= samples; ++s) {
    const double x = -half + b.length * s / samples;
    C curvature = particular(x, 2);
    for (int j = 0; j < 4; ++j) curvature += coef[j] * lambda[j] * lambda[j] * std::exp(lambda[j] * x);
    const double stress = 6.0 * EI * std::abs(curvature) / (b.thickness * b.thickness);
    if (stress > best.surface_stress) best = {stress, x + half};
  }
  return best;
}

}  // namespace floe::ice
