// Regular-wave piston: X(t) = r(t) (S/2) sin(omega t) + r(t)^2 X_2 sin(2 omega t + phi),
// S = H / F(kd) (Biesel) or H / kd (the flux of the wave, behind a relaxation zone), X_2 Madsen's (1971) second-order stroke, a measured one or 0, with a cosine ramp
// r(t) = (1 - cos(pi t / T_r)) / 2 over T_r = ramp_periods * T.
#include <cmath>
#include <numbers>

#include "floe/fluid/wavemaker.hpp"

namespace floe::fluid {

// X_2 = (H^2 / 32 d) (3 cosh kd / sinh^3 kd - 2 / F(kd)), Madsen's flux balance at the paddle:
// the bound harmonic's depth-integrated 2-omega flux, (3/16) H^2 omega cosh kd / sinh^3 kd,
// less the paddle's own second-order flux through its moving wetted height, eta U, taken in his
// long-wave approximation (the -2 / F term). In deep water X_2 -> -H^2 / (32 d).
double madsen_second_order_stroke(double height, double kd, double depth) {
  const double s = std::sinh(kd);
  return height * height / (32.0 * depth) *
         (3.0 * std::cosh(kd) / (s * s * s) - 2.0 / biesel_ratio(kd));
}

// The 2-omega volume flux of the Stokes bound harmonic through a section, (3/16) H^2 omega
// cosh kd / sinh^3 kd, carried by a piston over the depth: X_2 = (3 H^2 / 32 d) cosh kd / sinh^3 kd.
double flux_second_order_stroke(double height, double kd, double depth) {
  const double s = std::sinh(kd);
  return 3.0 * height * height / (32.0 * depth) * std::cosh(kd) / (s * s * s);
}

RegularWavePiston::RegularWavePiston(double height, double period, double depth, double g,
                                     double ramp_periods, SecondOrderStroke second_order,
                                     PistonTransfer transfer)
    : omega_(2.0 * std::numbers::pi / period),
      k_(fluid::wavenumber(omega_, depth, g)),
      stroke_(height / (transfer == PistonTransfer::biesel ? biesel_ratio(k_ * depth) : k_ * depth)),
      ramp_(ramp_periods * period),
      x2_(!second_order.on ? 0.0
          : !std::isnan(second_order.stroke) ? second_order.stroke
          : transfer == PistonTransfer::biesel ? madsen_second_order_stroke(height, k_ * depth, depth)
                                               : flux_second_order_stroke(height, k_ * depth, depth)),
      phase2_(second_order.on ? second_order.phase : 0.0) {}

PistonState RegularWavePiston::at(double t) const {
  if (t <= 0.0) return {};
  const auto [r, dr, ddr] = cosine_ramp(t, ramp_);
  const double a = 0.5 * stroke_;
  const double s = a * std::sin(omega_ * t);
  const double ds = a * omega_ * std::cos(omega_ * t);
  const double dds = -omega_ * omega_ * s;
  PistonState out{r * s, dr * s + r * ds, ddr * s + 2.0 * dr * ds + r * dds};
  if (x2_ != 0.0) {
    const double w2 = 2.0 * omega_;
    const double r2 = r * r, dr2 = 2.0 * r * dr, ddr2 = 2.0 * (dr * dr + r * ddr);
    const double q = x2_ * std::sin(w2 * t + phase2_), dq = x2_ * w2 * std::cos(w2 * t + phase2_);
    const double ddq = -w2 * w2 * q;
    out.x += r2 * q;
    out.v += dr2 * q + r2 * dq;
    out.a += ddr2 * q + 2.0 * dr2 * dq + r2 * ddq;
  }
  return out;
}

}  // namespace floe::fluid
