// Target waves of the relaxation zone (docs/fluid-model.md, "Relaxation zone"), theta = k x - omega t:
//   regular, linear:  eta = r a cos theta,  u = r a omega cosh(k y) / sinh(kD) cos theta,
//                     v = r a omega sinh(k y) / sinh(kD) sin theta,  a = H / 2;
//   second-order Stokes adds  eta_2 = r^2 (k a^2 / 4) cosh kD (2 + cosh 2kD) / sinh^3 kD cos 2 theta,
//                     u_2 = r^2 (3/4) a^2 omega k cosh(2ky) / sinh^4 kD cos 2 theta (v_2: sinh, sin)
//                     (Dean & Dalrymple 1991, Eqs. 11.5-11.6);
//   focused group:    the linear sum over the components of FocusedWavePiston;
//   solitary:         eta = H sech^2 chi, chi = (K/D)(x - c t + lambda), u = c eta / (D + eta),
//                     v = -y du/dx (Goring's wave, the first-order Boussinesq solitary wave).
// r(t) is the wavemaker's cosine ramp. Before start_time (t <= 0) the target is still water.
#include "floe/fluid/target_wave.hpp"

#include <cmath>
#include <numbers>

#include "floe/fluid/wavemaker.hpp"

namespace floe::fluid {

namespace {

class RegularTarget final : public TargetWave {
 public:
  RegularTarget(const WavemakerConfig& c, double depth, double g)
      : a_(0.5 * c.height),
        omega_(2.0 * std::numbers::pi / c.period),
        k_(wavenumber(omega_, depth, g)),
        ramp_(c.ramp_periods * c.period),
        stokes_(c.second_order) {
    const double kd = k_ * depth, s = std::sinh(kd);
    sinh_kd_ = s;
    eta2_ = k_ * a_ * a_ / 4.0 * std::cosh(kd) * (2.0 + std::cosh(2.0 * kd)) / (s * s * s);
    u2_ = 0.75 * a_ * a_ * omega_ * k_ / (s * s * s * s);
    drift_ = a_ * a_ * omega_ / (2.0 * depth * std::tanh(kd));
  }
  double elevation(double x, double t) const override {
    if (t <= 0.0) return 0.0;
    const double r = cosine_ramp(t, ramp_).r, th = k_ * x - omega_ * t;
    return r * a_ * std::cos(th) + (stokes_ ? r * r * eta2_ * std::cos(2.0 * th) : 0.0);
  }
  WaveVelocity velocity(double x, double ys, double t) const override {
    if (t <= 0.0) return {};
    const double r = cosine_ramp(t, ramp_).r, th = k_ * x - omega_ * t;
    const double amp = r * a_ * omega_ / sinh_kd_;
    WaveVelocity w{amp * std::cosh(k_ * ys) * std::cos(th), amp * std::sinh(k_ * ys) * std::sin(th)};
    if (stokes_) {
      const double amp2 = r * r * u2_;
      w.u += amp2 * std::cosh(2.0 * k_ * ys) * std::cos(2.0 * th);
      w.v += amp2 * std::sinh(2.0 * k_ * ys) * std::sin(2.0 * th);
    }
    return w;
  }
  double return_current(double t) const override {
    if (t <= 0.0) return 0.0;
    const double r = cosine_ramp(t, ramp_).r;
    return -r * r * drift_;
  }

 private:
  double a_, omega_, k_, ramp_;
  bool stokes_;
  double sinh_kd_ = 0.0, eta2_ = 0.0, u2_ = 0.0, drift_ = 0.0;
};

class FocusedTarget final : public TargetWave {
 public:
  FocusedTarget(const WavemakerConfig& c, double depth, double g)
      : group_(c.amplitude, c.x_focus, c.t_focus, c.f_min, c.f_max, c.components, depth, g,
               c.ramp_periods * c.central_period()),
        xf_(c.x_focus),
        tf_(c.t_focus),
        ramp_(c.ramp_periods * c.central_period()) {
    const auto& a = group_.amplitudes();
    for (std::size_t n = 0; n < a.size(); ++n) {
      const double kd = group_.wavenumbers()[n] * depth;
      sinh_kd_.push_back(std::sinh(kd));
      drift_ += a[n] * a[n] * group_.omegas()[n] / (2.0 * depth * std::tanh(kd));
    }
  }
  double elevation(double x, double t) const override {
    if (t <= 0.0) return 0.0;
    return cosine_ramp(t, ramp_).r * group_.elevation(x, t);
  }
  WaveVelocity velocity(double x, double ys, double t) const override {
    if (t <= 0.0) return {};
    const auto& a = group_.amplitudes();
    const auto& k = group_.wavenumbers();
    const auto& omega = group_.omegas();
    WaveVelocity w;
    for (std::size_t n = 0; n < a.size(); ++n) {
      const double th = k[n] * (x - xf_) - omega[n] * (t - tf_);
      const double amp = a[n] * omega[n] / sinh_kd_[n];
      w.u += amp * std::cosh(k[n] * ys) * std::cos(th);
      w.v += amp * std::sinh(k[n] * ys) * std::sin(th);
    }
    const double r = cosine_ramp(t, ramp_).r;
    return {r * w.u, r * w.v};
  }
  double return_current(double t) const override {
    if (t <= 0.0) return 0.0;
    const double r = cosine_ramp(t, ramp_).r;
    return -r * r * drift_;
  }

 private:
  FocusedWavePiston group_;  // the components, their phases and the linear sum
  double xf_, tf_, ramp_;
  std::vector<double> sinh_kd_;
  double drift_ = 0.0;
};

class SolitaryTarget final : public TargetWave {
 public:
  SolitaryTarget(const WavemakerConfig& c, double depth, double g)
      : h_(c.height), d_(depth), piston_(c.height, depth, g, c.tanh_start) {}
  double elevation(double x, double t) const override {
    if (t <= 0.0) return 0.0;
    const double th = std::tanh(chi(x, t));
    return h_ * (1.0 - th * th);
  }
  WaveVelocity velocity(double x, double ys, double t) const override {
    if (t <= 0.0) return {};
    const double c = piston_.celerity(), th = std::tanh(chi(x, t));
    const double eta = h_ * (1.0 - th * th);
    const double deta_dx = -2.0 * eta * th * kk() / d_;
    const double y = ys * (d_ + eta) / d_;  // the real height above the bed
    return {c * eta / (d_ + eta), -y * c * d_ / ((d_ + eta) * (d_ + eta)) * deta_dx};
  }

 private:
  double kk() const { return std::sqrt(3.0 * h_ / (4.0 * d_)); }
  double chi(double x, double t) const {
    return kk() / d_ * (x - piston_.celerity() * t + piston_.lambda());
  }
  double h_, d_;
  SolitaryWavePiston piston_;  // K, c and lambda of Goring's wave
};

}  // namespace

std::unique_ptr<TargetWave> make_target_wave(const WavemakerConfig& c, double depth, double g) {
  switch (c.type) {
    case WavemakerType::none:
      return nullptr;
    case WavemakerType::regular:
      return std::make_unique<RegularTarget>(c, depth, g);
    case WavemakerType::focused:
      return std::make_unique<FocusedTarget>(c, depth, g);
    case WavemakerType::solitary:
      return std::make_unique<SolitaryTarget>(c, depth, g);
  }
  return nullptr;
}

double relaxation_weight(double x, double zone_length) {
  const double s = std::min(1.0, 1.0 - x / zone_length);
  if (!(s > 0.0)) return 0.0;
  return (std::exp(std::pow(s, 3.5)) - 1.0) / (std::numbers::e - 1.0);
}

}  // namespace floe::fluid
