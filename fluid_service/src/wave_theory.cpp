// Linear wave theory used by the wavemakers (docs/physics.md, "Waves").
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "floe/fluid/wavemaker.hpp"

namespace floe::fluid {

// Dispersion relation omega^2 = g k tanh(k d), solved for k by Newton from the deep-water guess.
double wavenumber(double omega, double depth, double g) {
  if (!(omega > 0.0) || !(depth > 0.0)) throw std::invalid_argument("wavenumber: omega, depth > 0");
  const double w2 = omega * omega;
  double k = std::max(w2 / g, omega / std::sqrt(g * depth));
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(k * depth);
    const double f = g * k * t - w2;
    const double df = g * t + g * k * depth * (1.0 - t * t);
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) < 1e-14 * k) break;
  }
  return k;
}

double group_velocity(double omega, double depth, double g) {
  const double k = wavenumber(omega, depth, g), kd2 = 2.0 * k * depth;
  return 0.5 * omega / k * (1.0 + kd2 / std::sinh(kd2));
}

// Biesel: H / S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd)
double biesel_ratio(double kd) {
  return 2.0 * (std::cosh(2.0 * kd) - 1.0) / (std::sinh(2.0 * kd) + 2.0 * kd);
}

Ramp cosine_ramp(double t, double ramp_time) {
  if (!(t < ramp_time)) return {};
  const double w = std::numbers::pi / ramp_time;
  return {0.5 * (1.0 - std::cos(w * t)), 0.5 * w * std::sin(w * t), 0.5 * w * w * std::cos(w * t)};
}

bool steeper_than_breaking(double height, double k, double depth) {
  const double length = 2.0 * std::numbers::pi / k;
  return height / length > 0.142 * std::tanh(k * depth) || height / depth > 0.78;
}

}  // namespace floe::fluid
