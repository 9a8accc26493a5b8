// The relaxation zone's target waves and the wall behind the zone, against closed forms:
// continuity and the free-surface conditions of each wave, the return current against the
// depth-integrated Stokes drift, the wall's volume flux against the target's, the weight.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "floe/fluid/target_wave.hpp"
#include "floe/fluid/wavemaker.hpp"

using namespace floe::fluid;

namespace {

constexpr double kDepth = 0.4, kG = 9.81;

WavemakerConfig regular(bool stokes) {
  WavemakerConfig c;
  c.type = WavemakerType::regular;
  c.generation = WaveGeneration::relaxation_zone;
  c.height = 0.04;
  c.period = 1.2;
  c.ramp_periods = 2.0;
  c.second_order = stokes;
  return c;
}

WavemakerConfig focused() {
  WavemakerConfig c;
  c.type = WavemakerType::focused;
  c.generation = WaveGeneration::relaxation_zone;
  c.amplitude = 0.03;
  c.x_focus = 3.0;
  c.t_focus = 12.0;
  c.f_min = 0.6;
  c.f_max = 1.2;
  c.components = 15;
  c.ramp_periods = 1.0;
  return c;
}

WavemakerConfig solitary() {
  WavemakerConfig c;
  c.type = WavemakerType::solitary;
  c.generation = WaveGeneration::relaxation_zone;
  c.height = 0.06;
  return c;
}

// Depth-integrated u over the still column (Gauss-Legendre, 20 panels of 3 points).
double depth_flux(const TargetWave& w, double x, double t) {
  const double g3[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w3[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const int panels = 20;
  const double hp = kDepth / panels;
  double q = 0.0;
  for (int p = 0; p < panels; ++p)
    for (int k = 0; k < 3; ++k) q += 0.5 * hp * w3[k] * w.velocity(x, (p + 0.5 + 0.5 * g3[k]) * hp, t).u;
  return q;
}

}  // namespace

// du/dx + dv/dy = 0 inside the column, by central differences, for each wave (after the ramp).
TEST(TargetWave, VelocityIsDivergenceFree) {
  for (const auto& cfg : {regular(false), regular(true), focused(), solitary()}) {
    const auto w = make_target_wave(cfg, kDepth, kG);
    const double e = 1e-5;
    double worst = 0.0, scale = 0.0;
    for (double x = 0.3; x < 3.0; x += 0.37)
      for (double y = 0.05; y < kDepth; y += 0.07) {
        const double t = 5.3;
        const double div = (w->velocity(x + e, y, t).u - w->velocity(x - e, y, t).u) / (2 * e) +
                           (w->velocity(x, y + e, t).v - w->velocity(x, y - e, t).v) / (2 * e);
        const double dudx = (w->velocity(x + e, y, t).u - w->velocity(x - e, y, t).u) / (2 * e);
        worst = std::max(worst, std::abs(div));
        scale = std::max(scale, std::abs(dudx));
      }
    // The solitary wave's u is depth-uniform and v = -y du/dx on the real height: its divergence
    // on the stretched height is of order eta / D of du/dx.
    const double allowed = cfg.type == WavemakerType::solitary ? 0.2 : 1e-6;
    EXPECT_LT(worst, allowed * scale) << "wave type " << static_cast<int>(cfg.type);
  }
}

// Linear kinematic surface condition: d eta / dt = v at the still surface, and no flow
// through the bed (v = 0 at y = 0).
TEST(TargetWave, LinearSurfaceAndBedConditions) {
  for (const auto& cfg : {regular(false), focused()}) {
    const auto w = make_target_wave(cfg, kDepth, kG);
    const double e = 1e-6;
    for (double x = 0.5; x < 3.0; x += 0.61) {
      const double t = 13.1;
      const double deta_dt = (w->elevation(x, t + e) - w->elevation(x, t - e)) / (2 * e);
      EXPECT_NEAR(w->velocity(x, kDepth, t).v, deta_dt, 1e-6);
      EXPECT_EQ(w->velocity(x, 0.0, t).v, 0.0);
    }
  }
}

// The linear regular wave's elevation: amplitude H/2 and the dispersion relation's wavenumber.
TEST(TargetWave, RegularElevationIsTheLinearWave) {
  const auto cfg = regular(false);
  const auto w = make_target_wave(cfg, kDepth, kG);
  const double omega = 2 * std::numbers::pi / cfg.period, k = wavenumber(omega, kDepth, kG);
  for (double x : {0.0, 0.7, 1.9})
    for (double t : {3.0, 3.31, 4.77})
      EXPECT_NEAR(w->elevation(x, t), 0.02 * std::cos(k * x - omega * t), 1e-15);
  EXPECT_EQ(w->elevation(1.0, -0.1), 0.0) << "still water before start_time";
  // The Stokes crest is higher than the trough is deep by twice the bound harmonic's amplitude.
  const auto s = make_target_wave(regular(true), kDepth, kG);
  const double kd = k * kDepth;
  const double a2 = k * 0.02 * 0.02 / 4 * std::cosh(kd) * (2 + std::cosh(2 * kd)) / std::pow(std::sinh(kd), 3);
  EXPECT_NEAR(s->elevation(0.0, 3.0 * cfg.period) + s->elevation(0.0, 3.5 * cfg.period), 2 * a2, 1e-12);
}

// The return current carries back the depth-integrated Stokes drift, g a^2 / (2 c) for a
// linear wave: the drift of u_s(y) = a^2 omega k cosh(2ky) / (2 sinh^2 kD) integrated over D.
TEST(TargetWave, ReturnCurrentCancelsTheStokesDrift) {
  const auto cfg = regular(false);
  const auto w = make_target_wave(cfg, kDepth, kG);
  const double omega = 2 * std::numbers::pi / cfg.period, k = wavenumber(omega, kDepth, kG);
  const double a = 0.02, c = omega / k;
  EXPECT_NEAR(-w->return_current(10.0) * kDepth, kG * a * a / (2 * c), 1e-12);
  const double s = std::sinh(k * kDepth);
  const double drift = a * a * omega * k / (2 * s * s) * std::sinh(2 * k * kDepth) / (2 * k);
  EXPECT_NEAR(-w->return_current(10.0) * kDepth, drift, 1e-12);
  EXPECT_EQ(make_target_wave(solitary(), kDepth, kG)->return_current(3.0), 0.0);
}

// The wall behind the zone moves with the target's depth-mean velocity at x = 0: its volume
// flux D X'(t) is the wave's, so the zone neither fills nor empties (after the ramp).
TEST(TargetWave, WallSuppliesTheTargetFlux) {
  for (const auto& cfg : {regular(false), regular(true), focused(), solitary()}) {
    const auto w = make_target_wave(cfg, kDepth, kG);
    const auto wall = make_wavemaker(cfg, kDepth, kG);
    // Goring's paddle moves at c eta / (D + eta) of the wave at its face, X(t) (a stroke of
    // several depths); the periodic walls move a few mm and are matched at their rest position.
    const bool at_face = cfg.type == WavemakerType::solitary;
    double worst = 0.0, scale = 0.0;
    for (double t = at_face ? 0.5 : 4.0; t < (at_face ? 4.0 : 16.0); t += 0.0173) {
      const double x = at_face ? wall->at(t).x : 0.0;
      worst = std::max(worst, std::abs(wall->at(t).v * kDepth - depth_flux(*w, x, t)));
      scale = std::max(scale, std::abs(depth_flux(*w, x, t)));
    }
    const double allowed = 1e-9;
    EXPECT_LT(worst, allowed * scale) << "wave type " << static_cast<int>(cfg.type);
    EXPECT_GT(scale, 0.0);
  }
}

TEST(TargetWave, RelaxationWeight) {
  EXPECT_DOUBLE_EQ(relaxation_weight(0.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(relaxation_weight(-0.01, 2.0), 1.0) << "behind the wall's rest position";
  EXPECT_EQ(relaxation_weight(2.0, 2.0), 0.0);
  EXPECT_EQ(relaxation_weight(2.5, 2.0), 0.0);
  double prev = 1.0;
  for (double x = 0.1; x < 2.0; x += 0.1) {
    const double w = relaxation_weight(x, 2.0);
    EXPECT_LT(w, prev);
    prev = w;
  }
  EXPECT_NEAR(relaxation_weight(1.0, 2.0), (std::exp(std::pow(0.5, 3.5)) - 1) / (std::numbers::e - 1), 1e-15);
}
