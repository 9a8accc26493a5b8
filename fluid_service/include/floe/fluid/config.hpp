#pragma once
// Parameters of the fluid solver, read from the `fluid:` section of a case file
// (schema in docs/fluid-model.md). SI units.
#include <limits>
#include <string>
#include <vector>

#include "floe/config/section.hpp"
#include "floe/coupling/interface.hpp"

namespace floe::fluid {

enum class WavemakerType { none, regular, solitary, focused };
// How the wave enters the tank: a piston at x = 0 (Biesel's transfer), or a relaxation zone
// [0, zone_length] whose particles are relaxed towards the target wave's velocity, in front of
// a wall that moves with the target's flux (docs/fluid-model.md, "Relaxation zone").
enum class WaveGeneration { piston, relaxation_zone };
enum class WallSlip { free_slip, no_slip };
// Initial arrangement of the water particles (docs/fluid-model.md, lattice stability).
enum class Lattice { square, hexagonal };

struct WavemakerConfig {
  WavemakerType type = WavemakerType::none;
  double start_time = 0.0;    // s, paddle at rest before (settling)
  // regular
  double height = 0.0;        // m, target wave height H (regular, solitary)
  double period = 0.0;        // s (regular)
  double ramp_periods = 3.0;  // smooth start over this many periods (regular, focused)
  bool second_order = false;  // regular: Madsen (1971) 2-omega stroke, no free second harmonic
  // regular, second_order: the 2-omega stroke X_2 sin(2 omega t + phase); X_2 a measured one
  // (tools/research.py second_harmonic_split --calibrate), NaN: Madsen's; the phase applies to either
  double second_order_stroke = std::numeric_limits<double>::quiet_NaN();  // m
  double second_order_phase_deg = 0.0;
  // focused group
  double amplitude = 0.0;     // m, linear crest amplitude A_f at focus
  double x_focus = 0.0;       // m from the paddle's rest position
  double t_focus = 0.0;       // s after start_time
  double f_min = 0.0, f_max = 0.0;  // Hz, frequency band
  int components = 29;
  // solitary
  double tanh_start = 3.8;    // K lambda / d: initial offset of the Goring trajectory
  // relaxation zone
  WaveGeneration generation = WaveGeneration::piston;
  double zone_length = 0.0;   // m, from the wall at x = 0
  double zone_rate = 0.0;     // 1/s, relaxation rate at the wall; 0: 20 sqrt(g / D)
  double central_period() const { return 2.0 / (f_min + f_max); }  // focused group, s
};

struct SpongeConfig {
  double length = 0.0;     // m, absorbing zone at the far end (0: none)
  double strength = 0.0;   // 1/s, peak damping rate; 0: sqrt(g / D) * 5
};

struct FluidConfig {
  // Resolution and kernel
  double dx = 0.0;          // m, initial particle spacing
  double h_over_dx = 2.0;   // smoothing length h = h_over_dx * dx (docs/fluid-model.md)
  // Material and equation of state (Eq. 3)
  double rho0 = 1000.0;
  double gravity = 9.81;    // m/s^2, acting in -y
  double u_max = 0.0;       // m/s, expected largest flow speed; q_f = 10 u_max
  // Numerics
  double delta = 0.01;      // delta-SPH coefficient (Eq. 9), the paper's value
  double alpha = 0.02;      // Monaghan artificial viscosity (Eq. 10)
  double xsph_eps = 0.1;    // XSPH (Eq. 12)
  double cfl = 0.25;        // coefficient of Eq. 15
  WallSlip wall_slip = WallSlip::free_slip;
  Lattice lattice = Lattice::square;  // start lattice; area per particle dx^2 either way
  int reorder_interval = 20;  // steps between cell-order reorderings
  double settle_time = 0.0;   // s of velocity damping at the start (still water)
  // Geometry: tank [0, length] x [0, height] with walls at x = 0 (or the piston), x = length
  // and y = 0; water block [water_x0, water_x0 + water_length] x [0, depth].
  double tank_length = 0.0, tank_height = 0.0;
  bool lid = false;  // tank.lid: a closed top, dummy wall layers above y = tank_height
  // A particle thrown out of the tank (over a wall, through a corner): `stop` ends the run
  // (exit 4); `remove` takes it out of the simulation and counts it, and the run stops only
  // when more than escaped_fraction_limit of the particles have left (docs/fluid-model.md).
  enum class Escaped { stop, remove };
  Escaped escaped = Escaped::remove;
  double escaped_fraction_limit = 1e-3;
  double water_x0 = 0.0, water_length = 0.0, depth = 0.0;
  WavemakerConfig wavemaker;
  SpongeConfig sponge;
  std::vector<double> probes;  // x of wave probes (m)
  // Pressure probes: points in the fluid or on a wall face (m); each reads the Shepard-normalised
  // kernel mean of the fluid pressure around it (docs/fluid-model.md, "Probes").
  struct Point {
    double x = 0.0, y = 0.0;
  };
  std::vector<Point> pressure_probes;
  // Regions the ice occupies at the start: no water particle is placed inside them. Filled from
  // the case's ice: section (the floe's rectangle), not from fluid: keys.
  struct Region {
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
    bool contains(double x, double y) const { return x > x0 && x < x1 && y > y0 && y < y1; }
  };
  std::vector<Region> solid_regions;
  // Extra water at rest above the main block (`water.blocks`, square lattice only): drops or a
  // film left on the floe, e.g. the overwash a wave strands on its corner. p = 0, rho = rho0.
  std::vector<Region> water_blocks;
  // Fluid-ice interface (Sections 4.2-4.4), passed to coupling::InterfaceParams.
  coupling::DummyPressureModel ice_pressure_model = coupling::DummyPressureModel::zhang_eq32;
  bool ice_no_slip = true;
  double ice_max_distance_ratio = 1.5;
  // Monaghan viscosity of the fluid-ice pairs (Eq. 18b); negative: the fluid's alpha. A few
  // fluid particles on the ice (a drop, a film on a corner) are a stiff light oscillator that
  // the frozen force of Section 4.5 pumps at n = 12; 0.1 damps it (docs/coupling.md).
  double ice_alpha = -1.0;
  double interface_alpha() const { return ice_alpha >= 0.0 ? ice_alpha : alpha; }

  double h() const { return h_over_dx * dx; }
  double sound_speed() const { return 10.0 * u_max; }  // q_f = 10 u_max (Eq. 15)
};

// The lattice sites ((i + 1/2) dx, (j + 1/2) dx) inside a region, i in [i0, i1], j in [j0, j1]
// (water.blocks: the check and the set-up use the same sites).
struct SiteRange {
  long i0 = 0, i1 = -1, j0 = 0, j1 = -1;
  bool empty() const { return i1 < i0 || j1 < j0; }
};
SiteRange lattice_sites(const FluidConfig::Region& r, double dx);

// The square lattice's columns across the water block: water.length / dx of them, dx apart, when
// dx divides it; otherwise round(water.length / dx) columns stretched (or squeezed) by less than
// 1/(2n) to fill it, so that the walls stay where the case puts them (docs/fluid-model.md).
struct WaterColumns {
  long count = 0;
  double spacing = 0.0;  // m
  bool fitted = false;   // true when dx does not divide water.length
};
WaterColumns water_columns(const FluidConfig& c);

// The particles a case makes and the memory they take, without allocating them. Measured peak
// resident memory of a run is about 600 bytes per fluid particle (`floecoupler check` at 23k and
// 92k particles, session 24); the estimate takes 1 KiB, the solver's budget.
struct SizeEstimate {
  double fluid = 0.0, walls = 0.0;  // particles
  double bytes = 0.0;
};
constexpr double kBytesPerParticle = 1024.0;
SizeEstimate estimate_size(const FluidConfig& c);

// Reads `fluid:` (every key under it) and the optional root key `gravity` (m/s^2).
// root is the case-file root (so `gravity` may be shared with the ice section).
// Throws config::CaseError with the dotted key for missing, mistyped or unphysical input.
// Does not call finish(): the caller owns the root and checks unknown keys once.
FluidConfig parse_fluid_section(const config::Section& fluid, const config::Section& root);

// The same checks on a FluidConfig built in code (tests, benchmarks); file label in messages.
void validate(const FluidConfig& c, const std::string& file = "<code>");

}  // namespace floe::fluid
