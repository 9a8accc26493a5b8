// FluidSolver: set-up, the kick-drift-kick step with one force evaluation at the end of the
// step, coupling calls and the numerical failure check.
#include "floe/fluid/solver.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "floe/sph/snapshot_series.hpp"

namespace floe::fluid {

double eq15_time_step(double a2, double v2, double h, double sound_speed, double cfl);

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

FluidSolver::FluidSolver(FluidConfig config)
    : cfg_(std::move(config)),
      eos_(cfg_.rho0, cfg_.sound_speed()),
      kernel_(cfg_.h()),
      fluid_grid_(kernel_.support()),
      wall_grid_(kernel_.support()) {
  validate(cfg_);
  wavemaker_ = make_wavemaker(cfg_.wavemaker, cfg_.depth, cfg_.gravity);
  if (cfg_.wavemaker.generation == WaveGeneration::relaxation_zone)
    target_ = make_target_wave(cfg_.wavemaker, cfg_.depth, cfg_.gravity);
  build_particles();
  initial_count_ = fp_.size();
  set_piston(0.0);
  reorder();
  evaluate(0.0);
}

FluidSolver::~FluidSolver() = default;

void FluidSolver::evaluate(double dt) {
  const double t0 = now();
  build_grids();
  compute_neighbours();  // and the density gradient
  const double t1 = now();
  timers_.grid += t1 - t0;
  compute_continuity(dt);
  const double t2 = now();
  timers_.gradient += t2 - t1;
  update_walls();
  const double t3 = now();
  timers_.walls += t3 - t2;
  if (has_ice()) interface_->prepare(fluid_view());
  compute_momentum(dt);
  const double t4 = now();
  timers_.forces += t4 - t3;
  dt_bound_ = eq15_time_step(max_a2_, max_v2_, kernel_.h(), eos_.sound_speed(), cfg_.cfl);
}

void FluidSolver::refresh_forces() {
  set_piston(time_);
  evaluate(0.0);
}

inline bool FluidSolver::particle_bad(std::size_t i) const {
  const double x = fp_.x[i], y = fp_.y[i];
  const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(fp_.vx[i]) &&
                      std::isfinite(fp_.vy[i]) && std::isfinite(fp_.rho[i]);
  return !finite || x < x_min_ || x > x_max_ || y < y_min_ || y > y_max_;
}

void FluidSolver::step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("FluidSolver::step: time step must be positive and finite, got " +
                                std::to_string(dt));
  const double t0 = now();
  const std::size_t n = fp_.size();
  const double half = 0.5 * dt;
  FluidParticles& f = fp_;
  // Kick with a^n and drift; the evaluation sees v^{n+1/2}.
  // The failure check (check_state) is folded into the kick loops: check_state() runs, and
  // throws, only if a loop found a bad particle.
  bool bad = false;
#pragma omp parallel for schedule(static) reduction(|| : bad)
  for (std::size_t i = 0; i < n; ++i) {
    f.vx[i] += half * f.ax[i];
    f.vy[i] += half * f.ay[i];
    f.x[i] += dt * (f.vx[i] + f.xsx[i]);
    f.y[i] += dt * (f.vy[i] + f.xsy[i]);
    bad = bad || particle_bad(i);
  }
  time_ += dt;
  ++step_;
  set_piston(time_);
  if (step_ % cfg_.reorder_interval == 0) reorder();
  const double t1 = now();
  timers_.integrate += t1 - t0;
  // Check before the evaluation, so a NaN is reported by id rather than by the grid.
  if (bad) handle_bad_particles();
  evaluate(dt);
  const double t2 = now();
  // Second kick with a^{n+1}; optional settling damping, relaxation zone and sponge.
  const double settle = cfg_.settle_time;
  double damp = 0.0;
  if (time_ < settle) {
    // Damping rate fading from 4 sqrt(g/D) to zero over the settling time.
    damp = 4.0 * std::sqrt(cfg_.gravity / cfg_.depth) * 0.5 *
           (1.0 + std::cos(std::numbers::pi * time_ / settle));
  }
  const double s = 1.0 / (1.0 + damp * dt);
  const bool sponge = cfg_.sponge.length > 0.0;
  bad = false;
#pragma omp parallel for schedule(static) reduction(|| : bad)
  for (std::size_t i = 0; i < n; ++i) {
    f.vx[i] += half * f.ax[i];
    f.vy[i] += half * f.ay[i];
    if (damp > 0.0) {
      f.vx[i] *= s;
      f.vy[i] *= s;
    }
    bad = bad || particle_bad(i);
  }
  if (target_) apply_relaxation_zone(dt);
  if (sponge) {
    apply_sponge(dt);
    check_state();
  } else if (bad) {
    check_state();
  }
  if (!cfg_.probes.empty()) probe_history_.push_back({time_, probe_elevations()});
  timers_.integrate += now() - t2;
}

void FluidSolver::check_state() const {
  const std::size_t n = fp_.size();
  std::size_t bad = std::numeric_limits<std::size_t>::max();
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (std::size_t i = 0; i < n; ++i) {
    const double x = fp_.x[i], y = fp_.y[i];
    const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(fp_.vx[i]) &&
                        std::isfinite(fp_.vy[i]) && std::isfinite(fp_.rho[i]);
    if (!finite || x < x_min_ || x > x_max_ || y < y_min_ || y > y_max_) bad = std::min(bad, i);
  }
  if (bad == std::numeric_limits<std::size_t>::max()) return;
  const double x = fp_.x[bad], y = fp_.y[bad];
  const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(fp_.vx[bad]) &&
                      std::isfinite(fp_.vy[bad]) && std::isfinite(fp_.rho[bad]);
  std::ostringstream s;
  s << "fluid: numerical failure at step " << step_ << " (t = " << time_ << " s): particle id "
    << fp_.id[bad] << " at (" << x << ", " << y << ") "
    << (finite ? "left the domain" : "has a non-finite position, velocity or density");
  throw NumericalFailure(s.str(), step_, fp_.id[bad], x, y);
}

void FluidSolver::handle_bad_particles() {
  if (cfg_.escaped == FluidConfig::Escaped::stop) return check_state();
  const std::size_t n = fp_.size();
  std::vector<std::uint32_t> kept;
  kept.reserve(n);
  std::size_t last = n;
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::isfinite(fp_.x[i]) && std::isfinite(fp_.y[i]) && std::isfinite(fp_.vx[i]) &&
                        std::isfinite(fp_.vy[i]) && std::isfinite(fp_.rho[i]);
    if (!finite) return check_state();  // a NaN is a failure whatever the setting
    if (particle_bad(i)) last = i;
    else kept.push_back(static_cast<std::uint32_t>(i));
  }
  if (last == n) return;
  const std::int64_t id = fp_.id[last];
  const double x = fp_.x[last], y = fp_.y[last];
  fp_.keep(kept, scratch_, id_scratch_);
  const std::size_t gone = escaped_count();
  if (static_cast<double>(gone) > cfg_.escaped_fraction_limit * static_cast<double>(initial_count_)) {
    std::ostringstream s;
    s << "fluid: " << gone << " of " << initial_count_ << " particles (" << 100.0 * static_cast<double>(gone) / static_cast<double>(initial_count_)
      << "%) have left the tank, more than fluid.escaped_fraction_limit = " << 100.0 * cfg_.escaped_fraction_limit
      << "% allows; the last, id " << id << ", at (" << x << ", " << y << ") at step " << step_ << " (t = " << time_
      << " s); close the tank (fluid.tank.lid: true) or raise the limit";
    throw NumericalFailure(s.str(), step_, id, x, y);
  }
}

coupling::FluidView FluidSolver::fluid_view() const {
  coupling::FluidView v;
  v.x = fp_.x;
  v.y = fp_.y;
  v.vx = fp_.vx;
  v.vy = fp_.vy;
  v.rho = fp_.rho;
  v.p = fp_.p;
  v.mass = fp_.mass;
  v.grid = &fluid_grid_;
  return v;
}

void FluidSolver::set_ice(const coupling::IceState& ice) {
  if (!interface_) {
    coupling::InterfaceParams ip;
    ip.h = kernel_.h();
    ip.dx = cfg_.dx;
    ip.rho_fluid = cfg_.rho0;
    ip.sound_speed = eos_.sound_speed();
    ip.alpha = cfg_.interface_alpha();
    ip.gx = 0.0;
    ip.gy = -cfg_.gravity;
    ip.max_distance_ratio = cfg_.ice_max_distance_ratio;
    ip.no_slip = cfg_.ice_no_slip;
    ip.pressure_model = cfg_.ice_pressure_model;
    interface_ = std::make_unique<coupling::Interface>(ip);
  }
  interface_->set_ice(ice);
  ice_present_ = ice.size() > 0;
}

void FluidSolver::clear_ice() {
  ice_present_ = false;
  ice_fx_.clear();
  ice_fy_.clear();
  near_x_.clear();
  near_y_.clear();
}

void FluidSolver::evaluate_coupling_only() {
  if (!has_ice()) return;
  build_grids();
  const auto view = fluid_view();
  interface_->prepare(view);
  interface_->forces_on_ice(view, ice_fx_, ice_fy_);
  interface_->fluid_points_near_ice(view, 1.5 * cfg_.dx + kernel_.support(), near_x_, near_y_);
}

Energies FluidSolver::energies() const {
  // Serial sums in id order: deterministic for any thread count and storage order.
  Energies e;
  // Ids run over the start's particles; those that left the tank are gaps.
  constexpr std::size_t gone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> at(initial_count_, gone);
  for (std::size_t i = 0; i < fp_.size(); ++i) at[static_cast<std::size_t>(fp_.id[i])] = i;
  for (const std::size_t i : at) {
    if (i == gone) continue;
    const double m = fp_.mass[i];
    e.kinetic += 0.5 * m * (fp_.vx[i] * fp_.vx[i] + fp_.vy[i] * fp_.vy[i]);
    e.potential += m * cfg_.gravity * fp_.y[i];
    e.internal += m * eos_.internal_energy(fp_.rho[i]);
  }
  return e;
}

double FluidSolver::total_mass() const {
  // Summed in id order, so the value does not depend on the cell-order reordering.
  std::vector<double> by_id(initial_count_, 0.0);  // 0 for a particle that left the tank
  for (std::size_t i = 0; i < fp_.size(); ++i)
    by_id[static_cast<std::size_t>(fp_.id[i])] = fp_.mass[i];
  double s = 0.0;
  for (double m : by_id) s += m;
  return s;
}

void FluidSolver::write_snapshot(sph::SnapshotSeries& series) const {
  const sph::IdColumn ids[] = {{"id", fp_.id}};
  const sph::Column cols[] = {{"x", fp_.x},   {"y", fp_.y},     {"vx", fp_.vx},
                              {"vy", fp_.vy}, {"rho", fp_.rho}, {"p", fp_.p}};
  series.write(time_, ids, cols);
}

}  // namespace floe::fluid

namespace floe::fluid {

std::size_t FluidSolver::memory_bytes() const {
  std::size_t b = fp_.id.capacity() * sizeof(std::int64_t);
  for (const auto* v : {&fp_.x, &fp_.y, &fp_.vx, &fp_.vy, &fp_.rho, &fp_.p, &fp_.mass, &fp_.ax,
                        &fp_.ay, &fp_.drho, &fp_.xsx, &fp_.xsy, &fp_.drho_ice, &fp_.grx, &fp_.gry,
                        &wp_.x, &wp_.y, &wp_.x_rest, &wp_.vx, &wp_.vy, &wp_.ax, &wp_.ay, &wp_.p,
                        &wp_.rho, &wp_.vvx, &wp_.vvy, &scratch_, &vol_})
    b += v->capacity() * sizeof(double);
  b += id_scratch_.capacity() * sizeof(std::int64_t);
  b += (nbr_.count.capacity() + nbr_.fluid_count.capacity() + nbr_.index.capacity() +
        slot_of_.capacity()) *
       sizeof(std::uint32_t);
  // CellGrid keeps per point: cell id, sorted index, x, y, (4 + 4 + 8 + 8 bytes), plus cells.
  b += (fluid_grid_.size() + wall_grid_.size()) * 24;
  return b;
}

}  // namespace floe::fluid
