// The relaxation zone against the piston (cases/validation/relaxation_zone.yaml): the regular
// wave a 1 L zone makes in a 3.5 L tank and the wave a Biesel piston makes in a 5 L tank,
// separated into incident and reflected waves by the same pair of probes (Goda & Suzuki) over
// the same three periods.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "fine_resolution.hpp"
#include "floe/fluid/solver.hpp"
#include "wave_split.hpp"

using namespace floe;
using namespace floe::fluid;

namespace {

struct Incident {
  std::complex<double> incident, reflected;
};

// The incident and reflected waves at the case's two probes over the last three periods.
Incident measure(const FluidConfig& cfg, double t_end) {
  const double period = cfg.wavemaker.period, omega = 2.0 * std::numbers::pi / period;
  const double k = wavenumber(omega, cfg.depth, cfg.gravity);
  FluidSolver s(cfg);
  const auto z = first_harmonic_over_last_three_periods(s, omega, period, t_end);
  const auto [i, r] = split_incident_reflected(z[0], z[1], cfg.probes[0], cfg.probes[1], k);
  std::printf("  n = %zu particles, tank %.2f m: incident height %.4f m, phase %+.4f rad, reflection %.3f\n",
              s.particle_count(), cfg.tank_length, 2.0 * std::abs(i), std::arg(i), std::abs(r) / std::abs(i));
  return {i, r};
}

}  // namespace

TEST(FluidValidation, RelaxationZone) {
  const std::string file = std::string(FLOE_SOURCE_DIR) + "/cases/validation/relaxation_zone.yaml";
  auto root = config::Section::parse_file(file);
  FluidConfig zone = parse_fluid_section(root.child("fluid"), root);
  const double t_end = root.child("run").positive("t_end");
  if (fine()) zone.dx *= 0.5;
  validate(zone, file);
  FluidConfig piston = zone;  // the same wave from a piston, the sponge 2 L beyond the probes
  piston.wavemaker.generation = WaveGeneration::piston;
  piston.wavemaker.zone_length = 0.0;
  piston.tank_length = piston.water_length = zone.tank_length + 3.0;
  piston.sponge.length = zone.sponge.length;
  std::printf("relaxation zone:\n");
  const Incident z = measure(zone, t_end);
  std::printf("piston:\n");
  const Incident p = measure(piston, t_end);
  const double h = zone.wavemaker.height;
  const double dphase = std::arg(z.incident / p.incident);  // rad, zone minus piston
  std::printf("relaxation zone against piston: height %+.2f%%, phase %+.4f T; against H: %+.2f%% and %+.2f%%\n",
              100 * (std::abs(z.incident) / std::abs(p.incident) - 1), dphase / (2 * std::numbers::pi),
              100 * (2 * std::abs(z.incident) / h - 1), 100 * (2 * std::abs(p.incident) / h - 1));
  EXPECT_NEAR(std::abs(z.incident), std::abs(p.incident), 0.03 * std::abs(p.incident));
  EXPECT_LT(std::abs(dphase), 0.02 * 2 * std::numbers::pi) << "phase against the piston's, within 2% of a period";
  EXPECT_LT(std::abs(z.reflected), 0.05 * std::abs(z.incident)) << "reflection from the far end";
}
