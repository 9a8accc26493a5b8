#pragma once
// Piston wavemakers: displacement X(t), velocity and acceleration of the paddle, measured from
// its rest position (x = 0 of the tank), with t the time since the paddle started moving.
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "floe/fluid/config.hpp"

namespace floe::fluid {

struct PistonState {
  double x = 0.0, v = 0.0, a = 0.0;
};

// Linear wave theory helpers (docs/physics.md, "Waves").
// Wavenumber k of omega^2 = g k tanh(k d), by Newton.
double wavenumber(double omega, double depth, double g);
// Linear group velocity c_g = (omega / 2k) (1 + 2kd / sinh 2kd).
double group_velocity(double omega, double depth, double g);
// Biesel piston transfer function H / S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd).
double biesel_ratio(double kd);
// Breaking limit of a regular wave: H/L <= 0.142 tanh(kd) and H/d <= 0.78.
bool steeper_than_breaking(double height, double k, double depth);

// What a piston's stroke is matched to: Biesel's transfer function H / S = F(kd) (a wave of
// height H far from the paddle), or the volume flux of the progressive wave, S = H / (kd) (the
// wall behind a relaxation zone: it supplies the flux the zone's target wave carries and no
// more, so the zone's water level follows the target; docs/fluid-model.md, "Relaxation zone").
enum class PistonTransfer { biesel, flux };

class Wavemaker {
 public:
  virtual ~Wavemaker() = default;
  virtual PistonState at(double t) const = 0;
  // Upper bound of |X(t)| over all t (sizes the wall under the paddle).
  virtual double max_excursion() const = 0;
};

// Second-order piston stroke for a regular wave (Madsen 1971): the amplitude X_2 of
// X_2 sin(2 omega t) that makes the paddle's 2-omega volume flux the Stokes bound harmonic's, so
// that no free second harmonic leaves the paddle. Valid for H L^2 / d^3 < 8 pi^2 / 3.
double madsen_second_order_stroke(double height, double kd, double depth);
// The 2-omega stroke that carries the Stokes bound harmonic's flux, for PistonTransfer::flux.
double flux_second_order_stroke(double height, double kd, double depth);
// Madsen's validity bound on the Ursell number H L^2 / d^3.
inline constexpr double kMadsenUrsellLimit = 8.0 * std::numbers::pi * std::numbers::pi / 3.0;

// Regular waves: X(t) = r(t) (S/2) sin(omega t) [+ r(t)^2 X_2 sin(2 omega t + phi)],
// S = H / F(kd), r(t) a cosine ramp; the second term (second_order) is Madsen's (phi = 0) or a
// measured one, ramped as the square of the first order's amplitude.
struct SecondOrderStroke {
  bool on = false;
  double stroke = std::numeric_limits<double>::quiet_NaN();  // m; NaN: Madsen's
  double phase = 0.0;                                        // rad
};

class RegularWavePiston final : public Wavemaker {
 public:
  // second_order with a NaN stroke: Madsen's X_2 (biesel), or the 2-omega flux of the Stokes
  // bound harmonic, (3 H^2 / 32 d) cosh kd / sinh^3 kd (flux).
  RegularWavePiston(double height, double period, double depth, double g, double ramp_periods,
                    SecondOrderStroke second_order = {},
                    PistonTransfer transfer = PistonTransfer::biesel);
  PistonState at(double t) const override;
  double max_excursion() const override { return 0.5 * stroke_ + std::abs(x2_); }
  double stroke() const { return stroke_; }
  double second_order_amplitude() const { return x2_; }
  double wavenumber() const { return k_; }
  double omega() const { return omega_; }

 private:
  double omega_, k_, stroke_, ramp_, x2_, phase2_;
};

// Solitary wave, Goring (1978): X = (H/K)[tanh chi + tanh(K lambda / d)],
// chi = (K/d)(c t - X - lambda), K = sqrt(3H/(4d)), c = sqrt(g(d+H)); Newton for X at each t.
class SolitaryWavePiston final : public Wavemaker {
 public:
  SolitaryWavePiston(double height, double depth, double g, double tanh_start = 3.8);
  PistonState at(double t) const override;
  double max_excursion() const override { return stroke(); }
  double stroke() const;  // X(inf) - X(0) = 2H/K = sqrt(16 H d / 3)
  double celerity() const { return c_; }
  double lambda() const { return lambda_; }

 private:
  double h_, d_, kk_, c_, lambda_;
};

// Focused group: N equal-amplitude linear components over [f_min, f_max] (Hz), phased so that
// eta(x, t) = sum_n a_n cos(k_n (x - x_f) - omega_n (t - t_f)), a_n = A_f / N.
// Piston X(t) = r(t) sum_n (a_n / F_n) sin(omega_n (t - t_f) + k_n x_f).
class FocusedWavePiston final : public Wavemaker {
 public:
  FocusedWavePiston(double amplitude, double x_focus, double t_focus, double f_min, double f_max,
                    int components, double depth, double g, double ramp_time,
                    PistonTransfer transfer = PistonTransfer::biesel);
  PistonState at(double t) const override;
  double max_excursion() const override;
  // Linear elevation of the group at (x, t) without the ramp.
  double elevation(double x, double t) const;
  const std::vector<double>& amplitudes() const { return a_; }
  const std::vector<double>& omegas() const { return omega_; }
  const std::vector<double>& wavenumbers() const { return k_; }

 private:
  double xf_, tf_, ramp_;
  std::vector<double> a_, omega_, k_, f_;  // f_: Biesel ratio per component
};

// Cosine ramp r(t) = (1 - cos(pi t / T_r)) / 2 over [0, T_r], 1 after, and its first two
// derivatives: the wavemakers' and the relaxation zone's smooth start.
struct Ramp {
  double r = 1.0, dr = 0.0, ddr = 0.0;
};
Ramp cosine_ramp(double t, double ramp_time);

// Builds the configured wavemaker (nullptr for none): the piston (generation: piston) or the
// wall behind a relaxation zone (generation: relaxation_zone, PistonTransfer::flux).
std::unique_ptr<Wavemaker> make_wavemaker(const WavemakerConfig& c, double depth, double g);

}  // namespace floe::fluid
