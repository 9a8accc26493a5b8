// The `fluid:` section of a case file (schema in docs/fluid-model.md).
#include <cmath>
#include <numbers>
#include <sstream>

#include "floe/fluid/config.hpp"
#include "floe/fluid/wavemaker.hpp"

namespace floe::fluid {

using Q = config::Quantity;
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& msg) {
  throw config::CaseError(file + ": fluid." + key + ": " + msg);
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// n * dx == length within round-off.
bool fits(double length, double dx) {
  const double n = std::round(length / dx);
  return n >= 1.0 && std::abs(n * dx - length) <= 1e-9 * std::max(1.0, length);
}

}  // namespace

WaterColumns water_columns(const FluidConfig& c) {
  WaterColumns w;
  w.count = std::max(1L, std::lround(c.water_length / c.dx));
  w.fitted = !fits(c.water_length, c.dx);
  w.spacing = w.fitted ? c.water_length / static_cast<double>(w.count) : c.dx;
  return w;
}

SiteRange lattice_sites(const FluidConfig::Region& r, double dx) {
  // Site i is inside when x0 <= (i + 1/2) dx <= x1, to within round-off of the lattice.
  const double eps = 1e-9;
  SiteRange s;
  s.i0 = std::lround(std::ceil(r.x0 / dx - 0.5 - eps));
  s.i1 = std::lround(std::floor(r.x1 / dx - 0.5 + eps));
  s.j0 = std::lround(std::ceil(r.y0 / dx - 0.5 - eps));
  s.j1 = std::lround(std::floor(r.y1 / dx - 0.5 + eps));
  return s;
}

void validate(const FluidConfig& c, const std::string& file) {
  auto positive = [&](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v)) fail(file, key, "must be a positive number, got " + num(v));
  };
  positive(c.dx, "dx");
  positive(c.h_over_dx, "h_over_dx");
  if (c.h_over_dx < 1.0 || c.h_over_dx > 2.5)
    fail(file, "h_over_dx", "must lie in [1, 2.5] (got " + num(c.h_over_dx) + ")");
  positive(c.rho0, "rho0");
  positive(c.gravity, "gravity");
  positive(c.u_max, "u_max");
  positive(c.cfl, "cfl");
  if (c.cfl > 0.5) fail(file, "cfl", "must not exceed 0.5 (Eq. 15 uses 0.25), got " + num(c.cfl));
  if (c.delta < 0.0 || c.delta > 1.0) fail(file, "delta", "must lie in [0, 1]");
  if (c.alpha < 0.0 || c.alpha > 1.0) fail(file, "alpha", "must lie in [0, 1]");
  if (c.xsph_eps < 0.0 || c.xsph_eps > 1.0) fail(file, "xsph_eps", "must lie in [0, 1]");
  if (c.reorder_interval < 1) fail(file, "reorder_interval", "must be >= 1");
  if (c.settle_time < 0.0) fail(file, "settle_time", "must be >= 0");
  if (!(c.escaped_fraction_limit >= 0.0 && c.escaped_fraction_limit < 1.0))
    fail(file, "escaped_fraction_limit", "must lie in [0, 1) (a fraction of the particles), got " +
                                             num(c.escaped_fraction_limit));
  positive(c.tank_length, "tank.length");
  positive(c.tank_height, "tank.height");
  positive(c.water_length, "water.length");
  positive(c.depth, "water.depth");
  if (c.water_length < 0.5 * c.dx)
    fail(file, "water.length", num(c.water_length) + " m is shorter than dx / 2 = " + num(0.5 * c.dx) +
                                   " m; expected at least one column of particles");
  if (!fits(c.depth, c.dx))
    fail(file, "dx", "water.depth = " + num(c.depth) + " m is not a multiple of dx = " +
                         num(c.dx) + " m");
  if (c.water_x0 < 0.0 || (c.water_x0 > 0.0 && !fits(c.water_x0, c.dx)))
    fail(file, "water.x0", "must be >= 0 and a multiple of dx");
  if (c.water_x0 + c.water_length > c.tank_length * (1.0 + 1e-12))
    fail(file, "water.length", "water block [" + num(c.water_x0) + ", " +
                                   num(c.water_x0 + c.water_length) +
                                   "] overlaps the wall at tank.length = " + num(c.tank_length));
  if (c.depth > c.tank_height * (1.0 + 1e-12))
    fail(file, "water.depth", "exceeds tank.height = " + num(c.tank_height));
  for (std::size_t i = 0; i < c.water_blocks.size(); ++i) {
    const auto& b = c.water_blocks[i];
    const std::string key = "water.blocks[" + std::to_string(i) + "]";
    if (!(b.x1 > b.x0) || !(b.y1 > b.y0)) fail(file, key, "needs x0 < x1 and y0 < y1");
    if (b.x0 < 0.0 || b.x1 > c.tank_length * (1.0 + 1e-12) || b.y0 < 0.0 || b.y1 > c.tank_height * (1.0 + 1e-12))
      fail(file, key, "must lie inside the tank [0, " + num(c.tank_length) + "] x [0, " + num(c.tank_height) + "]");
    if (b.y0 < c.depth * (1.0 - 1e-12) && b.x0 < c.water_x0 + c.water_length && b.x1 > c.water_x0)
      fail(file, key, "overlaps the water block; expected y0 >= water.depth = " + num(c.depth) + " over it");
    if (c.lattice != Lattice::square) fail(file, key, "needs lattice: square (its particles sit on the dx lattice)");
    const SiteRange r = lattice_sites(b, c.dx);
    if (r.empty())
      fail(file, key, "holds no lattice site ((i + 1/2) dx, (j + 1/2) dx); make it at least dx = " + num(c.dx) + " wide and high");
    for (std::size_t k = 0; k < i; ++k) {
      const SiteRange o = lattice_sites(c.water_blocks[k], c.dx);
      if (r.i0 <= o.i1 && o.i0 <= r.i1 && r.j0 <= o.j1 && o.j0 <= r.j1)
        fail(file, key, "shares lattice sites with water.blocks[" + std::to_string(k) + "]; expected blocks apart");
    }
  }
  if (c.tank_length / c.dx > 4.0e6 || c.tank_height / c.dx > 4.0e6)
    fail(file, "dx", "too small for the tank");
  for (std::size_t i = 0; i < c.probes.size(); ++i)
    if (!(c.probes[i] > 0.0 && c.probes[i] < c.tank_length))
      fail(file, "probes[" + std::to_string(i) + "]",
           "x = " + num(c.probes[i]) + " m is not inside the tank; expected 0 < x < tank.length = " +
               num(c.tank_length) + " m (off the paddle and the far wall)");
  for (std::size_t i = 0; i < c.pressure_probes.size(); ++i) {
    const auto& q = c.pressure_probes[i];
    if (!(q.x >= 0.0 && q.x <= c.tank_length && q.y >= 0.0 && q.y <= c.tank_height))
      fail(file, "pressure_probes[" + std::to_string(i) + "]",
           "(" + num(q.x) + ", " + num(q.y) + ") m is not inside the tank; expected 0 <= x <= tank.length = " +
               num(c.tank_length) + " m and 0 <= y <= tank.height = " + num(c.tank_height) +
               " m (a point on a wall face is allowed)");
  }
  if (c.sponge.length < 0.0 || c.sponge.length >= c.tank_length)
    fail(file, "sponge.length", "must lie in [0, tank.length)");
  if (c.sponge.strength < 0.0) fail(file, "sponge.strength", "must be >= 0");

  const auto& w = c.wavemaker;
  const double d = c.depth, g = c.gravity;
  if (w.start_time < 0.0) fail(file, "wavemaker.start_time", "must be >= 0");
  if (w.generation == WaveGeneration::relaxation_zone) {
    positive(w.zone_length, "wavemaker.zone_length");
    if (w.zone_rate < 0.0) fail(file, "wavemaker.zone_rate", "must be >= 0");
    const double end = c.tank_length - c.sponge.length;
    if (w.zone_length >= end)
      fail(file, "wavemaker.zone_length", num(w.zone_length) + " m reaches the sponge (from x = " + num(end) +
                                              " m); expected a zone shorter than that");
    for (std::size_t i = 0; i < c.solid_regions.size(); ++i)
      if (c.solid_regions[i].x0 < w.zone_length + 2.0 * c.h())
        fail(file, "wavemaker.zone_length", num(w.zone_length) + " m reaches within 2h of the floe (left edge " +
                                                num(c.solid_regions[i].x0) + " m); expected the zone to end at least " +
                                                num(2.0 * c.h()) + " m before it");
  }
  if (w.type != WavemakerType::none && c.water_x0 != 0.0)
    fail(file, "water.x0", "must be 0 with a wavemaker (water touches the paddle)");
  if (w.type == WavemakerType::regular) {
    positive(w.height, "wavemaker.height");
    positive(w.period, "wavemaker.period");
    if (w.ramp_periods < 0.0) fail(file, "wavemaker.ramp_periods", "must be >= 0");
    const double k = wavenumber(2.0 * std::numbers::pi / w.period, d, g);
    const double len = 2.0 * std::numbers::pi / k;
    if (w.height / d > 0.78)
      fail(file, "wavemaker.height", "H/D = " + num(w.height / d) + " exceeds the breaking limit 0.78");
    if (steeper_than_breaking(w.height, k, d))
      fail(file, "wavemaker.height", "H/L = " + num(w.height / len) +
                                         " exceeds the breaking limit 0.142 tanh(kD) = " +
                                         num(0.142 * std::tanh(k * d)));
    const double ursell = w.height * len * len / (d * d * d);
    if (w.second_order && std::isnan(w.second_order_stroke) && ursell >= kMadsenUrsellLimit)
      fail(file, "wavemaker.second_order", "Madsen's second-order control holds for H L^2 / D^3 < 8 pi^2 / 3 = " +
                                               num(kMadsenUrsellLimit) + "; this wave's is " + num(ursell) +
                                               " (expected a shorter or lower wave, or second_order: false)");
  } else if (w.type == WavemakerType::solitary) {
    positive(w.height, "wavemaker.height");
    if (w.height / d > 0.78)
      fail(file, "wavemaker.height", "H/D = " + num(w.height / d) + " exceeds the breaking limit 0.78");
    positive(w.tanh_start, "wavemaker.tanh_start");
  } else if (w.type == WavemakerType::focused) {
    if (w.generation == WaveGeneration::relaxation_zone && !(w.x_focus > w.zone_length))
      fail(file, "wavemaker.x_focus", "x = " + num(w.x_focus) + " m lies in the relaxation zone [0, " +
                                          num(w.zone_length) + "] m; expected the focus beyond it");
    positive(w.amplitude, "wavemaker.amplitude");
    positive(w.f_min, "wavemaker.f_min");
    positive(w.f_max, "wavemaker.f_max");
    if (w.f_max < w.f_min) fail(file, "wavemaker.f_max", "must be >= f_min");
    if (w.components < 1) fail(file, "wavemaker.components", "must be >= 1");
    if (w.x_focus <= 0.0 || w.x_focus > c.tank_length)
      fail(file, "wavemaker.x_focus", "must lie inside the tank");
    positive(w.t_focus, "wavemaker.t_focus");
    // Linear crest A_f at focus: a wave of height ~2 A_f at the central frequency.
    const double k = wavenumber(std::numbers::pi * (w.f_min + w.f_max), d, g);
    const double height = 2.0 * w.amplitude;
    if (height / d > 0.78)
      fail(file, "wavemaker.amplitude", "2 A_f / D = " + num(height / d) +
                                            " exceeds the breaking limit 0.78");
    if (steeper_than_breaking(height, k, d))
      fail(file, "wavemaker.amplitude", "2 A_f / L = " + num(height * k / (2.0 * std::numbers::pi)) +
                                            " at the central frequency exceeds 0.142 tanh(kD)");
  }
}

FluidConfig parse_fluid_section(const config::Section& f, const config::Section& root) {
  FluidConfig c;
  c.dx = f.positive("dx", Q::length);
  c.h_over_dx = f.positive("h_over_dx", c.h_over_dx, Q::ratio);
  c.rho0 = f.positive("rho0", c.rho0, Q::density);
  if (root.has("gravity") && f.has("gravity"))
    f.fail("gravity", "given both here and at the root; keep one");
  c.gravity = root.has("gravity") ? root.positive("gravity", Q::acceleration) : f.positive("gravity", c.gravity, Q::acceleration);
  c.delta = f.non_negative("delta", c.delta, Q::ratio);
  c.alpha = f.non_negative("alpha", c.alpha, Q::ratio);
  c.xsph_eps = f.non_negative("xsph_eps", c.xsph_eps, Q::ratio);
  c.cfl = f.number("cfl", c.cfl, Q::ratio);
  if (!(c.cfl > 0.0)) f.fail("cfl", "must be > 0 (a zero time step never advances)");
  c.wall_slip = f.choice("wall_slip", {"free_slip", "no_slip"}, "free_slip") == "no_slip"
                    ? WallSlip::no_slip
                    : WallSlip::free_slip;
  c.lattice = f.choice("lattice", {"square", "hexagonal"}, "square") == "hexagonal"
                  ? Lattice::hexagonal
                  : Lattice::square;
  c.reorder_interval = static_cast<int>(f.integer("reorder_interval", c.reorder_interval));
  c.settle_time = f.non_negative("settle_time", 0.0, Q::time);

  const auto tank = f.child("tank");
  c.tank_length = tank.positive("length", Q::length);
  c.tank_height = tank.positive("height", Q::length);
  c.lid = tank.flag("lid", false);
  c.escaped = f.choice("escaped_particles", {"remove", "stop"}, "remove") == "stop" ? FluidConfig::Escaped::stop
                                                                                  : FluidConfig::Escaped::remove;
  c.escaped_fraction_limit = f.non_negative("escaped_fraction_limit", c.escaped_fraction_limit, Q::ratio);
  const auto water = f.child("water");
  c.water_x0 = water.non_negative("x0", 0.0, Q::length);
  c.water_length = water.positive("length", c.tank_length - c.water_x0, Q::length);
  c.depth = water.positive("depth", Q::length);
  for (const auto& b : water.list("blocks"))
    c.water_blocks.push_back({b.number("x0", Q::length), b.number("y0", Q::length), b.number("x1", Q::length),
                              b.number("y1", Q::length)});

  if (auto w = f.optional_child("wavemaker")) {
    auto& m = c.wavemaker;
    const std::string type =
        w->choice("type", {"none", "regular", "solitary", "focused"}, "none");
    m.type = type == "regular"    ? WavemakerType::regular
             : type == "solitary" ? WavemakerType::solitary
             : type == "focused"  ? WavemakerType::focused
                                  : WavemakerType::none;
    m.start_time = w->non_negative("start_time", 0.0, Q::time);
    if (m.type != WavemakerType::none &&
        w->choice("generation", {"piston", "relaxation_zone"}, "piston") == "relaxation_zone") {
      m.generation = WaveGeneration::relaxation_zone;
      m.zone_length = w->positive("zone_length", Q::length);
      m.zone_rate = w->non_negative("zone_rate", 0.0, Q::frequency);
    } else if (w->has("zone_length") || w->has("zone_rate")) {
      w->fail(w->has("zone_length") ? "zone_length" : "zone_rate",
              "belongs to generation: relaxation_zone (this wavemaker is a piston)");
    }
    if (m.type == WavemakerType::regular) {
      m.height = w->positive("height", Q::length);
      m.period = w->positive("period", Q::time);
      m.ramp_periods = w->non_negative("ramp_periods", m.ramp_periods, Q::ratio);
      m.second_order = w->flag("second_order", false);
      if (w->has("second_order_stroke") || w->has("second_order_phase_deg")) {
        if (!m.second_order)
          w->fail(w->has("second_order_stroke") ? "second_order_stroke" : "second_order_phase_deg",
                  "needs second_order: true (a measured 2-omega stroke replaces Madsen's)");
        if (w->has("second_order_stroke")) m.second_order_stroke = w->positive("second_order_stroke", Q::length);
        m.second_order_phase_deg = w->number("second_order_phase_deg", 0.0, Q::ratio);
        if (!(std::abs(m.second_order_phase_deg) <= 360.0))
          w->fail("second_order_phase_deg", "must lie in [-360, 360] degrees, got " + num(m.second_order_phase_deg));
      }
    } else if (m.type == WavemakerType::solitary) {
      m.height = w->positive("height", Q::length);
      m.tanh_start = w->positive("tanh_start", m.tanh_start, Q::ratio);
    } else if (m.type == WavemakerType::focused) {
      m.amplitude = w->positive("amplitude", Q::length);
      m.x_focus = w->positive("x_focus", Q::length);
      m.t_focus = w->positive("t_focus", Q::time);
      m.f_min = w->positive("f_min", Q::frequency);
      m.f_max = w->positive("f_max", Q::frequency);
      m.components = static_cast<int>(w->integer("components", m.components));
      m.ramp_periods = w->non_negative("ramp_periods", m.ramp_periods, Q::ratio);
    }
  }
  if (auto s = f.optional_child("sponge")) {
    c.sponge.length = s->non_negative("length", 0.0, Q::length);
    c.sponge.strength = s->non_negative("strength", 0.0, Q::frequency);
  }
  if (f.has("probes")) c.probes = f.numbers("probes", Q::length);
  for (const auto& p : f.points("pressure_probes", Q::length)) c.pressure_probes.push_back({p[0], p[1]});
  if (auto ii = f.optional_child("ice_interface")) {
    c.ice_pressure_model =
        ii->choice("pressure_model", {"zhang_eq32", "adami_eq37"}, "zhang_eq32") == "adami_eq37"
            ? coupling::DummyPressureModel::adami_eq37
            : coupling::DummyPressureModel::zhang_eq32;
    c.ice_no_slip = ii->flag("no_slip", true);
    c.ice_max_distance_ratio = ii->positive("max_distance_ratio", 1.5, Q::ratio);
    if (ii->has("alpha")) {
      c.ice_alpha = ii->non_negative("alpha", 0.0, Q::ratio);
      if (c.ice_alpha > 1.0)
        ii->fail("alpha", "must lie in [0, 1] (the fluid-ice pairs' Monaghan viscosity), got " + num(c.ice_alpha));
    }
  }

  // u_max: the case's expected largest flow speed (q_f = 10 u_max). Default: sqrt(g (D + H))
  // for waves of height H, sqrt(2 g D) (free fall over the depth) otherwise (docs/physics.md,
  // "Fluid").
  double wave_h = 0.0;
  if (c.wavemaker.type == WavemakerType::regular || c.wavemaker.type == WavemakerType::solitary)
    wave_h = c.wavemaker.height;
  else if (c.wavemaker.type == WavemakerType::focused)
    wave_h = 2.0 * c.wavemaker.amplitude;
  const double u_default = c.wavemaker.type == WavemakerType::none
                               ? std::sqrt(2.0 * c.gravity * c.depth)
                               : std::sqrt(c.gravity * (c.depth + wave_h));
  c.u_max = f.positive("u_max", u_default, Q::speed);
  validate(c, f.file());
  return c;
}

}  // namespace floe::fluid
