// Unit tests of the fluid solver's pieces against closed-form values (docs/physics.md,
// "Reference solutions the tests use").
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "floe/fluid/eos.hpp"
#include "floe/fluid/lattice_stability.hpp"
#include "floe/fluid/solver.hpp"
#include "floe/fluid/wavemaker.hpp"

using namespace floe;
using namespace floe::fluid;

namespace {
config::Section parse(const std::string& text) { return config::Section::parse_text(text, "test.yaml"); }

const char* kSmallTank = R"(
fluid:
  dx: 0.02
  delta: 0.1
  tank: {length: 0.4, height: 0.3}
  water: {length: 0.4, depth: 0.2}
)";

FluidConfig small_tank() {
  auto root = parse(kSmallTank);
  return parse_fluid_section(root.child("fluid"), root);
}

// Expects a CaseError whose one-line message names the dotted key.
void expect_case_error(const std::string& yaml, const std::string& key) {
  auto root = parse(yaml);
  try {
    parse_fluid_section(root.child("fluid"), root);
    FAIL() << "no CaseError for " << key;
  } catch (const config::CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(key), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}
}  // namespace

TEST(TaitEos, InverseAndConstants) {
  const TaitEos eos(1000.0, 20.0);
  EXPECT_DOUBLE_EQ(eos.b(), 20.0 * 20.0 * 1000.0 / 7.0);  // B = q_f^2 rho0 / 7
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  for (double p : {-1000.0, 0.0, 10.0, 3924.0, 1.0e5}) {
    EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-9 * (1.0 + std::abs(p)));
  }
  // Small compression: dp/drho = c0^2 at rho0.
  const double e = 1e-4;
  EXPECT_NEAR((eos.pressure(1000.0 + e) - eos.pressure(1000.0 - e)) / (2 * e), 400.0, 1e-4);
  // Internal energy: de/drho = p / rho^2.
  const double r = 1010.0;
  EXPECT_NEAR((eos.internal_energy(r + e) - eos.internal_energy(r - e)) / (2 * e),
              eos.pressure(r) / (r * r), 1e-6);
}

TEST(Wavemaker, DispersionAndBiesel) {
  const double g = 9.81, d = 0.4, w = 2.0 * std::numbers::pi / 1.2;
  const double k = wavenumber(w, d, g);
  EXPECT_NEAR(g * k * std::tanh(k * d), w * w, 1e-10);
  // Biesel limits: shallow water H/S -> kd, deep water -> 2.
  EXPECT_NEAR(biesel_ratio(1e-3) / 1e-3, 1.0, 1e-3);
  EXPECT_NEAR(biesel_ratio(20.0), 2.0, 1e-9);
  const double kd = 1.3;
  EXPECT_NEAR(biesel_ratio(kd),
              2.0 * (std::cosh(2 * kd) - 1.0) / (std::sinh(2 * kd) + 2 * kd), 1e-15);
  RegularWavePiston piston(0.04, 1.2, d, g, 2.0);
  EXPECT_NEAR(piston.stroke(), 0.04 / biesel_ratio(k * d), 1e-14);
  // After the ramp the amplitude of X is S/2; velocity is dX/dt (finite difference).
  double xmax = 0;
  for (double t = 2.4; t < 3.6; t += 1e-3) xmax = std::max(xmax, piston.at(t).x);
  EXPECT_NEAR(xmax, 0.5 * piston.stroke(), 1e-5);
  for (double t : {0.3, 1.1, 2.9}) {
    const double e = 1e-6;
    EXPECT_NEAR(piston.at(t).v, (piston.at(t + e).x - piston.at(t - e).x) / (2 * e), 1e-7);
    EXPECT_NEAR(piston.at(t).a, (piston.at(t + e).v - piston.at(t - e).v) / (2 * e), 1e-5);
  }
  EXPECT_EQ(piston.at(0.0).x, 0.0);
}

// Madsen (1971): in shallow water the second-order stroke makes the whole Stokes bound harmonic,
// a_2 = 3 a^2 / (4 k^2 d^3), with the long-wave transfer F = k_2 d, k_2 = 2 k; in deep water
// it tends to -H^2 / (32 d). Case B (kD = 0.96) by hand: X_2 = 3.514e-4 D.
TEST(Wavemaker, MadsenSecondOrderStroke) {
  const double d = 0.4, h = 0.01;
  for (double kd : {0.02, 0.05}) {
    const double k = kd / d, a = 0.5 * h;
    const double bound = 3.0 * a * a / (4.0 * k * k * d * d * d);
    EXPECT_NEAR(madsen_second_order_stroke(h, kd, d) * 2.0 * kd / bound, 1.0, 2.0 * kd * kd) << kd;
  }
  EXPECT_NEAR(madsen_second_order_stroke(h, 30.0, d), -h * h / (32.0 * d), 1e-12);
  const double D = 0.4, g = 9.81, T = 7.43 * std::sqrt(D / g);
  RegularWavePiston b(0.1 * D, T, D, g, 3.0, SecondOrderStroke{true});
  EXPECT_NEAR(b.wavenumber() * D, 0.9605, 5e-4);
  EXPECT_NEAR(b.second_order_amplitude() / D, 3.514e-4, 0.002e-4);
  EXPECT_EQ(RegularWavePiston(0.1 * D, T, D, g, 3.0).second_order_amplitude(), 0.0);
}

// After the ramp X = (S/2) sin wt + X_2 sin 2wt; the ramp multiplies X_2 by r^2; v and a are
// the derivatives of x.
TEST(Wavemaker, SecondOrderPistonMotion) {
  const double D = 0.4, g = 9.81, T = 7.43 * std::sqrt(D / g);
  RegularWavePiston p(0.1 * D, T, D, g, 2.0, SecondOrderStroke{true}), lin(0.1 * D, T, D, g, 2.0);
  const double w = p.omega(), x2 = p.second_order_amplitude();
  for (double t : {2.1 * T, 2.37 * T, 3.9 * T})
    EXPECT_NEAR(p.at(t).x, 0.5 * p.stroke() * std::sin(w * t) + x2 * std::sin(2 * w * t), 1e-15);
  const double t_r = 0.6 * T, r = 0.5 * (1.0 - std::cos(std::numbers::pi * t_r / (2.0 * T)));
  EXPECT_NEAR(p.at(t_r).x - lin.at(t_r).x, r * r * x2 * std::sin(2 * w * t_r), 1e-15);
  for (double t : {0.3 * T, 1.1 * T, 2.9 * T}) {
    const double e = 1e-6;
    EXPECT_NEAR(p.at(t).v, (p.at(t + e).x - p.at(t - e).x) / (2 * e), 1e-8);
    EXPECT_NEAR(p.at(t).a, (p.at(t + e).v - p.at(t - e).v) / (2 * e), 1e-6);
  }
  EXPECT_GE(p.max_excursion(), 0.5 * p.stroke() + x2);
  // A measured stroke and phase replace Madsen's: X_2 sin(2 w t + phi).
  RegularWavePiston m(0.1 * D, T, D, g, 2.0, SecondOrderStroke{true, 1.2e-3 * D, 0.3});
  EXPECT_EQ(m.second_order_amplitude(), 1.2e-3 * D);
  for (double t : {2.1 * T, 3.3 * T})
    EXPECT_NEAR(m.at(t).x, 0.5 * m.stroke() * std::sin(w * t) + 1.2e-3 * D * std::sin(2 * w * t + 0.3), 1e-15);
  const double e = 1e-6, t = 2.7 * T;
  EXPECT_NEAR(m.at(t).v, (m.at(t + e).x - m.at(t - e).x) / (2 * e), 1e-8);
  EXPECT_NEAR(m.at(t).a, (m.at(t + e).v - m.at(t - e).v) / (2 * e), 1e-6);
}

TEST(Wavemaker, GroupVelocityIsDomegaDk) {
  const double g = 9.81, d = 0.4;
  const auto omega_of = [&](double k) { return std::sqrt(g * k * std::tanh(k * d)); };
  for (double T : {0.8, 1.2, 3.0}) {
    const double w = 2.0 * std::numbers::pi / T, k = wavenumber(w, d, g), e = 1e-6 * k;
    EXPECT_NEAR(group_velocity(w, d, g), (omega_of(k + e) - omega_of(k - e)) / (2 * e), 1e-7) << "T = " << T;
  }
  // Deep water: g / (2 omega); shallow: sqrt(g d).
  EXPECT_NEAR(group_velocity(2.0 * std::numbers::pi / 0.3, d, g), g / (2.0 * 2.0 * std::numbers::pi / 0.3), 1e-9);
  EXPECT_NEAR(group_velocity(2.0 * std::numbers::pi / 200.0, d, g) / std::sqrt(g * d), 1.0, 1e-4);
}

TEST(Wavemaker, GoringStroke) {
  const double g = 9.81, d = 0.4, h = 0.08;
  SolitaryWavePiston s(h, d, g);
  EXPECT_NEAR(s.stroke(), std::sqrt(16.0 * h * d / 3.0), 1e-14);
  EXPECT_NEAR(s.celerity(), std::sqrt(g * (d + h)), 1e-14);
  EXPECT_EQ(s.at(0.0).x, 0.0);
  const double t_end = 2.0 * s.lambda() / s.celerity() + 2.0;
  EXPECT_NEAR(s.at(t_end).x, s.stroke(), 1e-3 * s.stroke());
  // Implicit equation satisfied, and dX/dt = c eta / (d + eta) consistent with X(t).
  for (double t : {0.5, 1.0, 1.5}) {
    const auto st = s.at(t);
    const double kk = std::sqrt(3 * h / (4 * d));
    const double chi = kk / d * (s.celerity() * t - st.x - s.lambda());
    EXPECT_NEAR(st.x, h / kk * (std::tanh(chi) + std::tanh(kk * s.lambda() / d)), 1e-12);
    const double e = 1e-6;
    EXPECT_NEAR(st.v, (s.at(t + e).x - s.at(t - e).x) / (2 * e), 1e-7);
    EXPECT_NEAR(st.a, (s.at(t + e).v - s.at(t - e).v) / (2 * e), 1e-5);
  }
}

TEST(Wavemaker, FocusedGroupFocusesAtXfTf) {
  const double g = 9.81, d = 0.4, af = 0.05, xf = 10.0, tf = 30.0;
  FocusedWavePiston p(af, xf, tf, 0.5, 1.3, 29, d, g, 5.0);
  EXPECT_NEAR(p.elevation(xf, tf), af, 1e-12);  // all 29 crests coincide
  double best = 0, bx = 0, bt = 0;
  for (double x = 0; x <= 20.0; x += 0.05)
    for (double t = 0; t <= 60.0; t += 0.05) {
      const double e = p.elevation(x, t);
      if (e > best) {
        best = e;
        bx = x;
        bt = t;
      }
    }
  EXPECT_NEAR(bx, xf, 0.05);
  EXPECT_NEAR(bt, tf, 0.05);
  // The paddle signal: each component's stroke times Biesel's ratio is its elevation at x=0.
  const double t = 40.0, e = 1e-6;
  double eta0 = 0, vel = 0;
  for (std::size_t n = 0; n < p.omegas().size(); ++n) {
    const double w = p.omegas()[n], k = p.wavenumbers()[n];
    eta0 += af / 29 * std::cos(w * (t - tf) + k * xf);
    vel += af / 29 / biesel_ratio(k * d) * w * std::cos(w * (t - tf) + k * xf);
  }
  EXPECT_NEAR(p.elevation(0.0, t), eta0, 1e-12);
  EXPECT_NEAR((p.at(t + e).x - p.at(t - e).x) / (2 * e), vel, 1e-6);
}

TEST(FluidConfig, ParsesDefaults) {
  const auto c = small_tank();
  EXPECT_DOUBLE_EQ(c.h_over_dx, 2.0);
  EXPECT_DOUBLE_EQ(c.alpha, 0.02);
  EXPECT_DOUBLE_EQ(c.xsph_eps, 0.1);
  EXPECT_DOUBLE_EQ(c.u_max, std::sqrt(2 * 9.81 * 0.2));
  EXPECT_DOUBLE_EQ(c.sound_speed(), 10.0 * c.u_max);
  auto root = parse("gravity: 9.80665\nfluid:\n  dx: 0.1\n  tank: {length: 1, height: 1}\n"
                    "  water: {depth: 0.5}\n");
  const auto c2 = parse_fluid_section(root.child("fluid"), root);
  EXPECT_DOUBLE_EQ(c2.gravity, 9.80665);
  EXPECT_DOUBLE_EQ(c2.delta, 0.01);  // the paper's value by default
  EXPECT_DOUBLE_EQ(c2.water_length, 1.0);
}

TEST(FluidConfig, RejectsBadInput) {
  // Water block overlapping the right wall.
  expect_case_error("fluid:\n  dx: 0.1\n  tank: {length: 1, height: 1}\n"
                    "  water: {x0: 0.5, length: 0.7, depth: 0.5}\n",
                    "fluid.water.length");
  // Deeper than the tank.
  expect_case_error("fluid:\n  dx: 0.1\n  tank: {length: 1, height: 1}\n"
                    "  water: {depth: 1.5}\n",
                    "fluid.water.depth");
  // dx does not divide the depth (it need not divide the tank: FittedLattice.*).
  expect_case_error("fluid:\n  dx: 0.25\n  tank: {length: 1, height: 1}\n"
                    "  water: {depth: 0.6}\n",
                    "fluid.dx");
  // Zero time step coefficient.
  expect_case_error("fluid:\n  dx: 0.1\n  cfl: 0\n  tank: {length: 1, height: 1}\n"
                    "  water: {depth: 0.5}\n",
                    "fluid.cfl");
  // Zero spacing.
  expect_case_error("fluid:\n  dx: 0\n  tank: {length: 1, height: 1}\n  water: {depth: 0.5}\n",
                    "fluid.dx");
  // Regular wave steeper than H/L = 0.142 tanh(kD): T = 0.6 s on D = 0.4 (L ~ 0.56 m).
  expect_case_error("fluid:\n  dx: 0.02\n  tank: {length: 4, height: 1}\n  water: {depth: 0.4}\n"
                    "  wavemaker: {type: regular, height: 0.1, period: 0.6}\n",
                    "fluid.wavemaker.height");
  // Solitary wave higher than 0.78 D.
  expect_case_error("fluid:\n  dx: 0.02\n  tank: {length: 4, height: 1}\n  water: {depth: 0.4}\n"
                    "  wavemaker: {type: solitary, height: 0.35}\n",
                    "fluid.wavemaker.height");
  // Unknown wavemaker type.
  expect_case_error("fluid:\n  dx: 0.02\n  tank: {length: 4, height: 1}\n  water: {depth: 0.4}\n"
                    "  wavemaker: {type: flap}\n",
                    "fluid.wavemaker.type");
  // A relaxation zone: its length is needed, belongs to it only, and must end before the sponge.
  expect_case_error("fluid:\n  dx: 0.02\n  tank: {length: 4, height: 1}\n  water: {depth: 0.4}\n"
                    "  wavemaker: {type: regular, height: 0.04, period: 1.2, generation: relaxation_zone}\n",
                    "fluid.wavemaker.zone_length");
  expect_case_error("fluid:\n  dx: 0.02\n  tank: {length: 4, height: 1}\n  water: {depth: 0.4}\n"
                    "  wavemaker: {type: regular, height: 0.04, period: 1.2, zone_length: 2}\n",
                    "fluid.wavemaker.zone_length: belongs to generation: relaxation_zone");
  expect_case_error("fluid:\n  dx: 0.02\n  tank: {length: 4, height: 1}\n  water: {depth: 0.4}\n"
                    "  wavemaker: {type: regular, height: 0.04, period: 1.2, generation: relaxation_zone, zone_length: 2.5}\n"
                    "  sponge: {length: 2}\n",
                    "fluid.wavemaker.zone_length: 2.5 m reaches the sponge (from x = 2 m)");
  // Madsen's second order beyond its Ursell number (T = 5 s: L ~ 9.8 m, H L^2 / D^3 ~ 150).
  expect_case_error("fluid:\n  dx: 0.02\n  tank: {length: 4, height: 1}\n  water: {depth: 0.4}\n"
                    "  wavemaker: {type: regular, height: 0.1, period: 5, second_order: true}\n",
                    "fluid.wavemaker.second_order: Madsen's second-order control holds for H L^2 / D^3 < 8 pi^2 / 3");
  // A measured 2-omega stroke without second-order control; a phase beyond a turn.
  expect_case_error("fluid:\n  dx: 0.02\n  tank: {length: 4, height: 1}\n  water: {depth: 0.4}\n"
                    "  wavemaker: {type: regular, height: 0.04, period: 1.5, second_order_stroke: 0.001}\n",
                    "fluid.wavemaker.second_order_stroke: needs second_order: true");
  expect_case_error("fluid:\n  dx: 0.02\n  tank: {length: 4, height: 1}\n  water: {depth: 0.4}\n"
                    "  wavemaker: {type: regular, height: 0.04, period: 1.5, second_order: true,\n"
                    "              second_order_phase_deg: 400}\n",
                    "fluid.wavemaker.second_order_phase_deg");
}

// Compressed-lattice instability (lattice_stability.hpp, docs/fluid-model.md): with p0 = rho g D
// of the still tank (D = 0.4 m, dx = D/20, q_f = 10 sqrt(2 g D)), the square lattice is stable
// only in narrow windows of h/dx (about 1.375-1.40 and 1.97-2.01 for Wendland C2); the
// triangular lattice is stable at h/dx = 1.3. The rate scales as sqrt(p0) and as 1/dx.
TEST(LatticeStability, SquareAndHexagonalWindows) {
  const double rho = 1000.0, g = 9.81, d = 0.4, dx = d / 20.0, p0 = rho * g * d;
  const double c = 10.0 * std::sqrt(2.0 * g * d);
  auto rate = [&](double hdx, LatticeVectors l, double p = -1.0, double ddx = -1.0) {
    const double s = ddx > 0.0 ? ddx : dx;
    if (ddx > 0.0) l = {l.a1x * ddx / dx, l.a2x * ddx / dx, l.a2y * ddx / dx};
    return lattice_growth_rate(sph::WendlandC2(hdx * s), l, p > 0.0 ? p : p0, rho, c);
  };
  // "Stable": growth below 1e-3 of the acoustic rate c / h (round-off at k = 0).
  const double tiny = 1e-3 * c / (2.0 * dx);
  EXPECT_LT(rate(2.0, square_lattice(dx)), tiny);
  EXPECT_LT(rate(1.385, square_lattice(dx)), tiny);
  EXPECT_LT(rate(1.3, hexagonal_lattice(dx)), tiny);
  // Unstable where the still tank grew currents: growth of order sqrt(p0/rho)/h.
  const double scale = std::sqrt(p0 / rho) / (1.5 * dx);
  for (double hdx : {1.3, 1.5, 1.7, 1.8}) EXPECT_GT(rate(hdx, square_lattice(dx)), 0.02 * scale);
  EXPECT_GT(rate(1.5, hexagonal_lattice(dx)), 0.02 * scale);
  // Scaling: sqrt(p0) at fixed dx, 1/dx at fixed p0 (the sound term does not stabilise it).
  const double r1 = rate(1.5, square_lattice(dx));
  EXPECT_NEAR(rate(1.5, square_lattice(dx), p0 / 4.0) / r1, 0.5, 0.02);
  EXPECT_NEAR(rate(1.5, square_lattice(dx), -1.0, dx / 2.0) / r1, 2.0, 0.04);
}

TEST(FluidSolver, HexagonalStartFillsTheBlock) {
  auto cfg = small_tank();
  cfg.lattice = Lattice::hexagonal;
  cfg.h_over_dx = 1.3;
  FluidSolver s(cfg);
  // Same water area, about one particle per dx^2 (odd rows hold one particle fewer).
  const double n_sq = 20.0 * 10.0;
  EXPECT_NEAR(static_cast<double>(s.particle_count()), n_sq, 0.06 * n_sq);
  const auto& p = s.particles();
  double m = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GT(p.x[i], 0.0);
    EXPECT_LT(p.x[i], 0.4);
    EXPECT_GT(p.y[i], 0.0);
    EXPECT_LT(p.y[i], 0.2);
    EXPECT_NEAR(s.eos().pressure(p.rho[i]), 1000.0 * 9.81 * (0.2 - p.y[i]), 1e-6 * 1962.0);
    m += p.mass[i];
  }
  // Mass of the hydrostatic block within the odd rows' missing half cells.
  EXPECT_NEAR(m, 1000.0 * 0.4 * 0.2, 0.03 * 80.0);
  // Every wall dummy lies outside the tank, on the water's lattice rows.
  const auto& w = s.walls();
  for (std::size_t k = 0; k < w.size(); ++k)
    EXPECT_TRUE(w.x[k] <= 1e-12 || w.x[k] >= 0.4 - 1e-12 || w.y[k] < 0.0);
}

TEST(FluidSolver, HydrostaticStartAndWalls) {
  FluidSolver s(small_tank());
  EXPECT_EQ(s.particle_count(), 20u * 10u);
  // 3 layers fill the support 2h = 3 dx.
  const auto& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double expect = 1000.0 * 9.81 * (0.2 - p.y[i]);
    EXPECT_NEAR(s.eos().pressure(p.rho[i]), expect, 1e-6 * 1000.0 * 9.81 * 0.2);
  }
  EXPECT_GT(s.dt_bound(), 0.0);
  // Eq. 15 with v = 0: dt <= 0.25 h / q_f at most.
  EXPECT_LE(s.dt_bound(), 0.25 * s.kernel().h() / s.eos().sound_speed() * (1 + 1e-12));
  EXPECT_THROW(s.step(0.0), std::invalid_argument);
  EXPECT_THROW(s.step(std::nan("")), std::invalid_argument);
}

TEST(FluidSolver, CheckpointRestoresBitIdentically) {
  const auto cfg = small_tank();
  FluidSolver a(cfg);
  for (int k = 0; k < 30; ++k) a.step(a.dt_bound());
  std::stringstream buf;
  a.save(buf);
  for (int k = 0; k < 30; ++k) a.step(a.dt_bound());
  FluidSolver b(cfg);
  b.restore(buf);
  EXPECT_EQ(b.step_count(), 30);
  for (int k = 0; k < 30; ++k) b.step(b.dt_bound());
  ASSERT_EQ(a.time(), b.time());
  const auto &pa = a.particles(), &pb = b.particles();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.id[i], pb.id[i]);
    ASSERT_EQ(pa.x[i], pb.x[i]);
    ASSERT_EQ(pa.vy[i], pb.vy[i]);
    ASSERT_EQ(pa.rho[i], pb.rho[i]);
  }
  std::stringstream junk("not a checkpoint");
  EXPECT_THROW(b.restore(junk), std::runtime_error);
}

TEST(FluidSolver, DeterministicAcrossThreadCounts) {
  const auto cfg = small_tank();
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  FluidSolver a(cfg);
  for (int k = 0; k < 25; ++k) a.step(a.dt_bound());
  omp_set_num_threads(2);
  FluidSolver b(cfg);
  for (int k = 0; k < 25; ++k) b.step(b.dt_bound());
  omp_set_num_threads(saved);
  const auto &pa = a.particles(), &pb = b.particles();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.x[i], pb.x[i]);
    ASSERT_EQ(pa.vx[i], pb.vx[i]);
    ASSERT_EQ(pa.rho[i], pb.rho[i]);
  }
  EXPECT_EQ(a.energies().total(), b.energies().total());
}

TEST(FluidSolver, NumericalFailureNamesStepAndParticle) {
  // A time step far beyond Eq. 15 blows the water up; the failure names step, id, position.
  FluidSolver s(small_tank());
  try {
    for (int k = 0; k < 200; ++k) s.step(100.0 * s.dt_bound() + 0.05);
    FAIL() << "no failure";
  } catch (const NumericalFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step " + std::to_string(e.step())), std::string::npos) << what;
    EXPECT_NE(what.find("id " + std::to_string(e.id())), std::string::npos) << what;
    EXPECT_GT(e.step(), 0);
  }
}

// The coupling hook: a block of ice particles (density 890) held in a hole of the still water is
// pushed up by the water (Eq. 19) with the weight of the displaced water, and the fluid points
// near the ice are reported. At t = 0 the force is 0.75 of Archimedes: hydrostatic pressure on a
// lattice is not the discrete equilibrium beside the ice (the fluid's kernel is cut by the hole),
// so the water first gives way and then settles; averaged over steps 500-3000 (t 0.13-0.76 s,
// about 40 sound crossings of the block) the force is 0.981 of Archimedes at dx = 0.01 (0.985 at
// 0.005). Momentum exchange itself is tested in coupling.
TEST(FluidSolver, CouplingHookGivesBuoyancy) {
  std::string yaml = kSmallTank;
  yaml.replace(yaml.find("dx: 0.02"), 8, "dx: 0.01");  // the block 12 particles across, 6 rows under water
  auto root = parse(yaml);
  auto cfg = parse_fluid_section(root.child("fluid"), root);
  const double dx = cfg.dx;
  // Ice block 0.12 m wide, from y = 0.14 to 0.26 (submerged 0.06 m below the surface 0.2).
  const double x0 = 0.14, x1 = 0.26, y0 = 0.14, y1 = 0.26;
  cfg.solid_regions.push_back({x0, y0, x1, 0.3});
  FluidSolver s(cfg);
  coupling::IceState ice;
  const int nx = static_cast<int>(std::lround((x1 - x0) / dx));
  const int ny = static_cast<int>(std::lround((y1 - y0) / dx));
  ice.resize(static_cast<std::size_t>(nx * ny));
  for (int j = 0, k = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i, ++k) {
      const auto u = static_cast<std::size_t>(k);
      ice.id[u] = k;
      ice.x[u] = x0 + (i + 0.5) * dx;
      ice.y[u] = y0 + (j + 0.5) * dx;
      ice.vx[u] = ice.vy[u] = ice.ax[u] = ice.ay[u] = 0.0;
      ice.rho[u] = 890.0;
      ice.volume[u] = dx * dx;
      ice.mass[u] = 890.0 * dx * dx;
    }
  s.set_ice(ice);
  ASSERT_TRUE(s.has_ice());
  s.refresh_forces();
  ASSERT_EQ(s.coupling_force_y().size(), ice.size());
  EXPECT_FALSE(s.fluid_points_near_ice_x().empty());
  const auto total = [&s] {
    double fx = 0.0, fy = 0.0;
    for (std::size_t k = 0; k < s.coupling_force_y().size(); ++k) {
      fx += s.coupling_force_x()[k];
      fy += s.coupling_force_y()[k];
    }
    return std::pair{fx, fy};
  };
  // Archimedes: rho g * submerged area (0.12 m x 0.06 m) per unit width.
  const double buoyancy = 1000.0 * 9.81 * (x1 - x0) * (0.2 - y0);
  double fy_mean = 0.0, fx_mean = 0.0;
  int samples = 0;
  for (int k = 1; k <= 3000; ++k) {
    s.step(s.dt_bound());
    if (k < 500 || k % 10 != 0) continue;
    s.evaluate_coupling_only();
    const auto [fx, fy] = total();
    fx_mean += fx;
    fy_mean += fy;
    ++samples;
  }
  fx_mean /= samples;
  fy_mean /= samples;
  EXPECT_NEAR(fy_mean / buoyancy, 1.0, 0.03) << "mean vertical force on the held block against Archimedes";
  EXPECT_LT(std::abs(fx_mean), 0.01 * buoyancy) << "the block and the tank are symmetric";
}

// water.blocks: the sites on the dx lattice inside each block become particles at rest, p = 0,
// including a site on the block's edge; blocks that share sites or hold none are refused.
TEST(FluidConfig, WaterBlocksPlaceTheirLatticeSites) {
  auto with_blocks = [](const std::string& blocks) {
    std::string yaml = kSmallTank;
    yaml.replace(yaml.find("depth: 0.2}"), 11, "depth: 0.2, blocks: " + blocks + "}");
    return yaml;
  };
  auto root = parse(with_blocks("[{x0: 0.345, x1: 0.35, y0: 0.2, y1: 0.24}, {x0: 0.1, x1: 0.14, y0: 0.22, y1: 0.24}]"));
  const FluidConfig c = parse_fluid_section(root.child("fluid"), root);
  // Block 0: x site 17 (0.35, on its edge), y sites 10 and 11 (0.21, 0.23); block 1: 2 x 1.
  const SiteRange r = lattice_sites(c.water_blocks[0], c.dx);
  EXPECT_EQ(r.i0, 17);
  EXPECT_EQ(r.i1, 17);
  EXPECT_EQ(r.j0, 10);
  EXPECT_EQ(r.j1, 11);
  FluidSolver with(c);
  FluidSolver without(small_tank());
  EXPECT_EQ(with.particle_count(), without.particle_count() + 4);
  expect_case_error(with_blocks("[{x0: 0.1, x1: 0.14, y0: 0.22, y1: 0.26}, {x0: 0.12, x1: 0.2, y0: 0.24, y1: 0.28}]"),
                    "fluid.water.blocks[1]: shares lattice sites with water.blocks[0]");
  expect_case_error(with_blocks("[{x0: 0.101, x1: 0.109, y0: 0.22, y1: 0.24}]"),
                    "fluid.water.blocks[0]: holds no lattice site");
  expect_case_error(with_blocks("[{x0: 0.1, x1: 0.2, y0: 0.1, y1: 0.24}]"),
                    "fluid.water.blocks[0]: overlaps the water block");
}
