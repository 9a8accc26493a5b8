// Validation of the fluid solver alone against closed-form and published results
// (docs/physics.md, "Reference solutions the tests use"; the published data in tests/data/).
// Each test runs its case file from cases/validation/ and overrides only the resolution (dx)
// and the end time; FLOE_FLUID_FINE=1 halves dx (label long).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fine_resolution.hpp"
#include "floe/fluid/solver.hpp"
#include "wave_split.hpp"

using namespace floe;
using namespace floe::fluid;

namespace {

struct Case {
  FluidConfig fluid;
  double t_end;
};

Case load(const std::string& name, double dx, double dx_fine) {
  const std::string file = std::string(FLOE_SOURCE_DIR) + "/cases/validation/" + name + ".yaml";
  auto root = config::Section::parse_file(file);
  auto fluid = root.child("fluid");
  Case c{parse_fluid_section(fluid, root), root.child("run").positive("t_end")};
  c.fluid.dx = fine() ? dx_fine : dx;
  validate(c.fluid, file);
  return c;
}

}  // namespace

// Still water: hydrostatic pressure, quiescence, walls hold, exact mass, no energy growth.
// h_over_dx > 0 and the lattice override the case file (the small-kernel variants).
void run_still_tank(double h_over_dx = 0.0, Lattice lattice = Lattice::square,
                    bool check_pressure = true) {
  auto c = load("still_tank", 0.02, 0.01);
  if (h_over_dx > 0.0) {
    c.fluid.h_over_dx = h_over_dx;
    c.fluid.lattice = lattice;
  }
  FluidSolver s(c.fluid);
  const double m0 = s.total_mass();
  const double d = c.fluid.depth, g = c.fluid.gravity, rho0 = c.fluid.rho0;
  Energies e_settled{};
  bool settled = false;
  double worst_wall = 0.0;
  while (s.time() < c.t_end) {
    s.step(s.dt_bound());
    if (!settled && s.time() >= c.fluid.settle_time) {
      e_settled = s.energies();
      settled = true;
    }
    const auto& p = s.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      worst_wall = std::max({worst_wall, -p.x[i], p.x[i] - c.fluid.tank_length, -p.y[i]});
    }
  }
  const auto& p = s.particles();
  // Pressure vs rho0 g (D - y) below the top 4 layers (the SPH free surface is smeared over
  // the kernel support, 3 dx): 2% of the local hydrostatic value, per particle.
  double worst_p = 0.0, worst_v = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.y[i] < d - 4.0 * c.fluid.dx) {
      const double ref = rho0 * g * (d - p.y[i]);
      worst_p = std::max(worst_p, std::abs(p.p[i] - ref) / ref);
    }
    worst_v = std::max(worst_v, std::hypot(p.vx[i], p.vy[i]));
  }
  const Energies e_end = s.energies();
  std::printf("still tank (h/dx %.3f, %s lattice): n=%zu max |p - rho g (D-y)| / rho g (D-y) = %.4f, max |v| / sqrt(gD) "
              "= %.3g, wall overshoot = %.3g m, E_end - E_settled = %.3g J\n",
              c.fluid.h_over_dx, c.fluid.lattice == Lattice::square ? "square" : "hexagonal",
              s.particle_count(), worst_p, worst_v / std::sqrt(g * d), worst_wall,
              e_end.total() - e_settled.total());
  if (check_pressure) {
    EXPECT_LT(worst_p, 0.02);
  }
  EXPECT_LT(worst_v, 1e-3 * std::sqrt(g * d));
  EXPECT_LE(worst_wall, 0.0) << "a particle crossed a wall";
  EXPECT_EQ(s.total_mass(), m0);  // exact: particles are neither created nor removed
  // Total energy (kinetic + potential + compression) must not grow after settling: allow
  // 1e-6 of the potential energy m g D/2 for round-off.
  const double scale = m0 * g * d * 0.5;
  EXPECT_LE(e_end.total() - e_settled.total(), 1e-6 * scale);
}

TEST(FluidValidation, StillTank) { run_still_tank(); }

// Small kernels (docs/fluid-model.md, lattice stability): the square lattice is quiescent at
// h/dx = 1.385 (inside its stable window); at 1.5 it grows currents. The triangular start
// lattice is stable at h/dx = 1.3 (its pressure is 2-3% high from the lattice moment deficit
// at D/20, so only quiescence is checked there, in StillTankHexagonal).
TEST(FluidValidation, StillTankSmallKernel) { run_still_tank(1.385, Lattice::square); }
TEST(FluidValidation, StillTankHexagonal) { run_still_tank(1.3, Lattice::hexagonal, false); }

// Dam break on a dry bed: surge front vs Martin & Moyce (1952) and Koshizuka & Oka (1996).
struct DamBreakErrors {
  double worst_early = 0.0, worst_all = 0.0;
  double worst_over_ritter = -1e9;  // max of Z_sph - (1 + 2T), Ritter's inviscid front
  int points = 0;
};

DamBreakErrors run_dam_break() {
  auto c = load("dam_break", 0.005, 0.0025);
  FluidSolver s(c.fluid);
  const double a = c.fluid.water_length, g = c.fluid.gravity;
  const double tscale = std::sqrt(2.0 * g / a);
  std::vector<double> ts, zs;
  auto front = [&] {
    double xm = 0.0;
    for (double x : s.particles().x) xm = std::max(xm, x);
    return (xm + 0.5 * c.fluid.dx) / a;
  };
  ts.push_back(0.0);
  zs.push_back(front());
  DamBreakErrors e;
  while (s.time() < c.t_end) {
    s.step(s.dt_bound());
    ts.push_back(s.time() * tscale);
    zs.push_back(front());
    e.worst_over_ritter = std::max(e.worst_over_ritter, zs.back() - (1.0 + 2.0 * ts.back()));
  }
  // Martin & Moyce (1952) and Koshizuka & Oka (1996), sources in tests/data/README.md.
  const std::string published = std::string(FLOE_TEST_DATA_DIR) + "/dam_break_front.csv";
  std::ifstream csv(published);
  EXPECT_TRUE(csv) << published << ": cannot be read; the published dam-break fronts are part of the "
                   << "repository (tests/data/)";
  std::string line;
  while (std::getline(csv, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("set", 0) == 0) continue;
    std::stringstream ls(line);
    std::string set, tt, zz;
    std::getline(ls, set, ',');
    std::getline(ls, tt, ',');
    std::getline(ls, zz, ',');
    const double t = std::stod(tt), z = std::stod(zz);
    if (t > ts.back()) continue;
    const auto k = static_cast<std::size_t>(std::lower_bound(ts.begin(), ts.end(), t) - ts.begin());
    const double zsim =
        k == 0 ? zs[0] : zs[k - 1] + (zs[k] - zs[k - 1]) * (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
    const double err = std::abs(zsim - z) / z;
    std::printf("dam break: %s T=%.3f Z_exp=%.3f Z_sph=%.3f err=%+.1f%%\n", set.c_str(), t, z,
                zsim, 100.0 * (zsim - z) / z);
    if (t <= 3.0) e.worst_early = std::max(e.worst_early, err);
    e.worst_all = std::max(e.worst_all, err);
    ++e.points;
  }
  std::printf("dam break: n=%zu worst error T<=3: %.1f%%, all: %.1f%%, max Z - Ritter: %.3f\n",
              s.particle_count(), 100 * e.worst_early, 100 * e.worst_all, e.worst_over_ritter);
  return e;
}

// Label validation. The SPH front runs ahead of both experiments (+8..+21%, the usual finding
// for an instantaneous dam release; the experiments' gates open in finite time and the beds
// have friction), converged in dx (a/30 and a/60 agree within 2%). Checked here: the front
// never passes Ritter's inviscid shallow-water front Z = 1 + 2T, and the error stays within
// 25% of the data; the brief's 5% / 10% targets are the strict test below (label long, a known
// failure, docs/fluid-model.md).
TEST(FluidValidation, DamBreak) {
  const auto e = run_dam_break();
  EXPECT_GT(e.points, 20);
  EXPECT_LT(e.worst_over_ritter, 0.0);
  EXPECT_LT(e.worst_early, 0.25);
  EXPECT_LT(e.worst_all, 0.25);
}

// The brief's targets: within 5% up to T = 3 and 10% over the whole series (not met).
TEST(FluidValidation, DamBreakStrict) {
  const auto e = run_dam_break();
  EXPECT_LT(e.worst_early, 0.05);
  EXPECT_LT(e.worst_all, 0.10);
}

// Solitary wave from a Goring piston: celerity sqrt(g (D + H)) within 3%, crest height within
// 5% of H after 10 D of travel.
TEST(FluidValidation, SolitaryWave) {
  auto c = load("solitary_wave", 0.02, 0.01);
  ASSERT_GE(c.fluid.probes.size(), 3u);
  FluidSolver s(c.fluid);
  const std::size_t np = c.fluid.probes.size();
  std::vector<double> crest(np, -1.0), t_crest(np, 0.0);
  while (s.time() < c.t_end) {
    s.step(s.dt_bound());
    const auto eta = s.probe_elevations();
    for (std::size_t k = 0; k < np; ++k)
      if (eta[k] > crest[k]) {
        crest[k] = eta[k];
        t_crest[k] = s.time();
      }
  }
  const double d = c.fluid.depth, h = c.fluid.wavemaker.height;
  const double c_exact = std::sqrt(c.fluid.gravity * (d + h));
  const double c_sph = (c.fluid.probes[np - 1] - c.fluid.probes[0]) / (t_crest[np - 1] - t_crest[0]);
  // The probe 10 D from the paddle.
  std::size_t k10 = 0;
  for (std::size_t k = 0; k < np; ++k)
    if (std::abs(c.fluid.probes[k] - 10.0 * d) < std::abs(c.fluid.probes[k10] - 10.0 * d)) k10 = k;
  for (std::size_t k = 0; k < np; ++k)
    std::printf("solitary: probe x=%.2f crest %.4f m at t=%.3f s\n", c.fluid.probes[k], crest[k],
                t_crest[k]);
  std::printf("solitary: n=%zu celerity %.4f vs %.4f (%+.2f%%), crest at 10 D %.4f vs H %.4f "
              "(%+.2f%%)\n",
              s.particle_count(), c_sph, c_exact, 100 * (c_sph - c_exact) / c_exact, crest[k10],
              h, 100 * (crest[k10] - h) / h);
  EXPECT_NEAR(c_sph, c_exact, 0.03 * c_exact);
  EXPECT_NEAR(crest[k10], h, 0.05 * h);
}


// Regular waves (cases/validation/regular_wave.yaml at D/16): the incident and reflected waves
// separated by pairs of probes a quarter wavelength apart, one and two wavelengths from the
// paddle, over the last three periods. One wavelength out the incident height is within 5% of the
// height the piston's transfer function (Biesel) aims at; it loses less than 5% over the next
// wavelength; the sponge reflects less than 5%. Measured: -4.0% at one wavelength and -6.9% at two
// (at D/20, -5.2% at two), reflection 2.0% and 0.9%.
TEST(FluidValidation, RegularWave) {
  auto c = load("regular_wave", 0.025, 0.0125);
  const double period = c.fluid.wavemaker.period, omega = 2.0 * std::numbers::pi / period;
  const double k = wavenumber(omega, c.fluid.depth, c.fluid.gravity), length = 2.0 * std::numbers::pi / k;
  c.fluid.probes = {length, 1.25 * length, 2.0 * length, 2.25 * length};
  FluidSolver s(c.fluid);
  const auto z = first_harmonic_over_last_three_periods(s, omega, period, c.t_end);
  const auto& x = c.fluid.probes;
  const auto [near_i, near_r] = split_incident_reflected(z[0], z[1], x[0], x[1], k);
  const auto [far_i, far_r] = split_incident_reflected(z[2], z[3], x[2], x[3], k);
  const double h = c.fluid.wavemaker.height, h_near = 2.0 * std::abs(near_i), h_far = 2.0 * std::abs(far_i);
  std::printf("regular wave: n=%zu, L = %.3f m: incident height %.4f at 1 L, %.4f at 2 L vs target %.4f "
              "(%+.1f%%, %+.1f%%), reflection %.3f, %.3f\n",
              s.particle_count(), length, h_near, h_far, h, 100 * (h_near - h) / h, 100 * (h_far - h) / h,
              std::abs(near_r) / std::abs(near_i), std::abs(far_r) / std::abs(far_i));
  EXPECT_NEAR(h_near, h, 0.05 * h) << "incident wave height one wavelength out against the wavemaker theory";
  EXPECT_GT(h_far, 0.95 * h_near) << "the wave's loss over one wavelength";
  EXPECT_LT(std::abs(far_r), 0.05 * std::abs(far_i)) << "reflection from the far end";
  EXPECT_LT(std::abs(near_r), 0.05 * std::abs(near_i)) << "reflection from the far end";
}

// A focused group (cases/validation/focused_wave.yaml at D/25, A_f = 0.1 D): the group the
// piston makes focuses where and when linear theory puts it, about as high. Expected values are
// the group's own linear sum (FocusedWavePiston::elevation, whose dispersion relation and
// Biesel ratios are checked against their closed forms in Wavemaker.*), not an SPH run. The
// linear crest is flat within 2% over 1 D either side of the focus, so the place is told by the
// phase: at each probe the crest passes when the linear crest passes there, and at the focus it
// is the linear group's crest, A_f at t_f. Bands: each crest within 12% of the linear one (the
// regular waves lose 4-7% over one or two wavelengths at this resolution, and a group this
// steep, k_c A_f = 0.13, gains about k_c A_f / 2 at its crest by second order); each crest's
// time within a tenth of the central period; the series at the focus within 20% of A_f (rms) of
// the linear one over two central periods either side. Measured: crests 0.0380-0.0387 m against
// 0.0395-0.0400 m (2.0-4.6% low), 0.014-0.027 T_c early, rms 7.5% of A_f at the focus.
TEST(FluidValidation, FocusedGroup) {
  auto c = load("focused_wave", 0.016, 0.008);
  const auto& w = c.fluid.wavemaker;
  const auto maker = make_wavemaker(w, c.fluid.depth, c.fluid.gravity);
  const auto* group = dynamic_cast<const FocusedWavePiston*>(maker.get());
  ASSERT_NE(group, nullptr);
  const std::vector<double>& x = c.fluid.probes;
  const std::size_t focus = static_cast<std::size_t>(std::find(x.begin(), x.end(), w.x_focus) - x.begin());
  ASSERT_LT(focus, x.size()) << "a probe at the focus";
  const double t_c = 2.0 / (w.f_min + w.f_max);  // the central period
  // The linear crest at each probe: the highest elevation within a central period of t_f.
  std::vector<double> linear(x.size(), -1.0), t_linear(x.size(), 0.0);
  for (std::size_t k = 0; k < x.size(); ++k)
    for (double t = w.t_focus - t_c; t <= w.t_focus + t_c; t += 1e-3)
      if (const double e = group->elevation(x[k], t); e > linear[k]) {
        linear[k] = e;
        t_linear[k] = t;
      }
  FluidSolver s(c.fluid);
  std::vector<double> crest(x.size(), -1.0), t_crest(x.size(), 0.0);
  double sq = 0.0;
  std::size_t n_sq = 0;
  while (s.time() < c.t_end) {
    s.step(s.dt_bound());
    const auto eta = s.probe_elevations();
    for (std::size_t k = 0; k < x.size(); ++k)
      if (eta[k] > crest[k]) {
        crest[k] = eta[k];
        t_crest[k] = s.time();
      }
    if (std::abs(s.time() - w.t_focus) <= 2.0 * t_c) {
      const double d = eta[focus] - group->elevation(w.x_focus, s.time());
      sq += d * d;
      ++n_sq;
    }
  }
  const double rms = std::sqrt(sq / static_cast<double>(std::max<std::size_t>(n_sq, 1)));
  for (std::size_t k = 0; k < x.size(); ++k) {
    std::printf("focused: x = %.3f m: crest %.4f m at t = %.3f s; linear %.4f m at %.3f s (%+.1f%%, %+.3f T_c)\n", x[k],
                crest[k], t_crest[k], linear[k], t_linear[k], 100 * (crest[k] - linear[k]) / linear[k],
                (t_crest[k] - t_linear[k]) / t_c);
    EXPECT_NEAR(crest[k], linear[k], 0.12 * linear[k]) << "the crest at x = " << x[k] << " m";
    EXPECT_NEAR(t_crest[k], t_linear[k], 0.1 * t_c) << "when the crest passes x = " << x[k] << " m";
  }
  std::printf("focused: n = %zu, crest at the focus %.4f m vs A_f %.4f (%+.1f%%) at t = %.3f vs t_f %.3f s; "
              "rms vs linear %.4f m (%.1f%% of A_f)\n",
              s.particle_count(), crest[focus], w.amplitude, 100 * (crest[focus] - w.amplitude) / w.amplitude,
              t_crest[focus], w.t_focus, rms, 100 * rms / w.amplitude);
  EXPECT_NEAR(linear[focus], w.amplitude, 1e-3 * w.amplitude) << "the linear group focuses at x_f, t_f";
  EXPECT_NEAR(t_linear[focus], w.t_focus, 2e-3);
  EXPECT_LT(rms, 0.2 * w.amplitude) << "the series at the focus against the linear group";
}
