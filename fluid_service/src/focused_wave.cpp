// Focused wave group (docs/physics.md, "Waves"): N equal-amplitude linear components, frequencies
// evenly spaced over [f_min, f_max], a_n = A_f / N, phased to focus at (x_f, t_f):
//   eta(x, t) = sum_n a_n cos(k_n (x - x_f) - omega_n (t - t_f)),
//   X(t) = r(t) sum_n (a_n / F_n) sin(omega_n (t - t_f) + k_n x_f), F_n Biesel's H/S at k_n d
//   (or k_n d, the flux of the component, for the wall behind a relaxation zone).
// r(t) is a cosine ramp over ramp_time, so the paddle starts from rest.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "floe/fluid/wavemaker.hpp"

namespace floe::fluid {

FocusedWavePiston::FocusedWavePiston(double amplitude, double x_focus, double t_focus,
                                     double f_min, double f_max, int components, double depth,
                                     double g, double ramp_time, PistonTransfer transfer)
    : xf_(x_focus), tf_(t_focus), ramp_(ramp_time) {
  if (components < 1) throw std::invalid_argument("FocusedWavePiston: components >= 1");
  const auto n = static_cast<std::size_t>(components);
  a_.assign(n, amplitude / components);
  omega_.resize(n);
  k_.resize(n);
  f_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double f = components == 1 ? 0.5 * (f_min + f_max)
                                     : f_min + (f_max - f_min) * static_cast<double>(i) /
                                                   static_cast<double>(n - 1);
    omega_[i] = 2.0 * std::numbers::pi * f;
    k_[i] = wavenumber(omega_[i], depth, g);
    f_[i] = transfer == PistonTransfer::biesel ? biesel_ratio(k_[i] * depth) : k_[i] * depth;
  }
}

double FocusedWavePiston::elevation(double x, double t) const {
  double eta = 0.0;
  for (std::size_t i = 0; i < a_.size(); ++i)
    eta += a_[i] * std::cos(k_[i] * (x - xf_) - omega_[i] * (t - tf_));
  return eta;
}

double FocusedWavePiston::max_excursion() const {
  double s = 0.0;
  for (std::size_t i = 0; i < a_.size(); ++i) s += a_[i] / f_[i];
  return s;
}

PistonState FocusedWavePiston::at(double t) const {
  if (t <= 0.0) return {};
  double s = 0.0, ds = 0.0, dds = 0.0;
  for (std::size_t i = 0; i < a_.size(); ++i) {
    const double amp = a_[i] / f_[i];
    const double ph = omega_[i] * (t - tf_) + k_[i] * xf_;
    const double sn = std::sin(ph), cs = std::cos(ph);
    s += amp * sn;
    ds += amp * omega_[i] * cs;
    dds -= amp * omega_[i] * omega_[i] * sn;
  }
  const auto [r, dr, ddr] = cosine_ramp(t, ramp_);
  return {r * s, dr * s + r * ds, ddr * s + 2.0 * dr * ds + r * dds};
}

std::unique_ptr<Wavemaker> make_wavemaker(const WavemakerConfig& c, double depth, double g) {
  const PistonTransfer transfer =
      c.generation == WaveGeneration::piston ? PistonTransfer::biesel : PistonTransfer::flux;
  switch (c.type) {
    case WavemakerType::none:
      return nullptr;
    case WavemakerType::regular:
      return std::make_unique<RegularWavePiston>(
          c.height, c.period, depth, g, c.ramp_periods,
          SecondOrderStroke{c.second_order, c.second_order_stroke,
                            c.second_order_phase_deg * std::numbers::pi / 180.0},
          transfer);
    case WavemakerType::solitary:  // Goring's paddle moves with the wave's depth-mean velocity
      return std::make_unique<SolitaryWavePiston>(c.height, depth, g, c.tanh_start);
    case WavemakerType::focused:
      return std::make_unique<FocusedWavePiston>(c.amplitude, c.x_focus, c.t_focus, c.f_min,
                                                 c.f_max, c.components, depth, g,
                                                 c.ramp_periods * c.central_period(), transfer);
  }
  return nullptr;
}

}  // namespace floe::fluid
