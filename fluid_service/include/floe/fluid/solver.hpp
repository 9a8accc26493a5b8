#pragma once
// Weakly compressible delta-SPH fluid solver (paper Sections 2.1, 3, 4.1; docs/physics.md, "Fluid").
//
// One force evaluation per step, at the END of the step (kick-drift-kick, Stormer-Verlet):
//   v^{n+1/2} = v^n + dt/2 a^n
//   x^{n+1}   = x^n + dt (v^{n+1/2} + xsph^n)
//   evaluation at x^{n+1}, t^{n+1} (walls, piston and ice at t^{n+1}), one neighbour search:
//     drho = Eq. 9 (x^{n+1}, v^{n+1/2}, rho^n);  rho^{n+1} = rho^n + dt drho;  p^{n+1} = Eq. 3
//     a^{n+1} = Eq. 10 (x^{n+1}, v^{n+1/2}, p^{n+1});  xsph^{n+1} = Eq. 12
//   v^{n+1}   = v^{n+1/2} + dt/2 a^{n+1}
// The density is a configuration variable updated with the half-step velocity, so (rho, v)
// form a leapfrog pair and acoustic modes do not grow (a predictor for rho at the end of the
// step makes them grow by (dt omega)^4 / 4 per step). a^{n+1} is reused by the next step's
// first kick; set_ice() before step k gives the ice at t^{k+1} that acts as dummy particles in
// that evaluation (docs/physics.md, "Coupled time stepping"; docs/architecture.md).
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "floe/coupling/interface.hpp"
#include "floe/fluid/config.hpp"
#include "floe/fluid/eos.hpp"
#include "floe/fluid/particles.hpp"
#include "floe/fluid/target_wave.hpp"
#include "floe/fluid/wavemaker.hpp"
#include "floe/sph/cell_grid.hpp"
#include "floe/sph/kernel.hpp"

namespace floe::sph {
class SnapshotSeries;
}

namespace floe::fluid {

// NaN or a particle leaving the domain (exit code 4). what() names step, id and position.
class NumericalFailure : public std::runtime_error {
 public:
  NumericalFailure(const std::string& what, long step, std::int64_t id, double x, double y)
      : std::runtime_error(what), step_(step), id_(id), x_(x), y_(y) {}
  long step() const { return step_; }
  std::int64_t id() const { return id_; }
  double x() const { return x_; }
  double y() const { return y_; }

 private:
  long step_;
  std::int64_t id_;
  double x_, y_;
};

struct Energies {
  double kinetic = 0.0;    // sum m |v|^2 / 2
  double potential = 0.0;  // sum m g y
  double internal = 0.0;   // sum m e(rho), compression energy of the Tait EOS
  double total() const { return kinetic + potential + internal; }
};

struct ProbeSample {
  double t;
  std::vector<double> eta;  // free-surface elevation above the still depth, per probe
};

class FluidSolver {
 public:
  explicit FluidSolver(FluidConfig config);
  ~FluidSolver();
  FluidSolver(const FluidSolver&) = delete;
  FluidSolver& operator=(const FluidSolver&) = delete;

  const FluidConfig& config() const { return cfg_; }
  const TaitEos& eos() const { return eos_; }
  const sph::WendlandC2& kernel() const { return kernel_; }

  // Advances one step of dt (> 0, finite), e.g. dt_bound() or the coordinator's dt_f.
  // Throws NumericalFailure on NaN or a lost particle.
  void step(double dt);
  // Eq. 15 from the latest force evaluation: 0.25 min(sqrt(h/a_max), h/(q_f + v_max)).
  double dt_bound() const { return dt_bound_; }

  double time() const { return time_; }
  long step_count() const { return step_; }
  std::size_t particle_count() const { return fp_.size(); }
  // Particles taken out after leaving the tank (fluid.escaped_particles: remove).
  std::size_t escaped_count() const { return initial_count_ - fp_.size(); }
  std::size_t wall_count() const { return wp_.size(); }
  const FluidParticles& particles() const { return fp_; }
  const WallParticles& walls() const { return wp_; }
  PistonState piston() const { return piston_; }

  // Coupling (Section 4): ice particles as dummy particles in the next force evaluation.
  void set_ice(const coupling::IceState& ice);
  void clear_ice();
  bool has_ice() const { return interface_ != nullptr && ice_present_; }
  // Eq. 19 force on each ice particle from the latest evaluation (aligned with the ice ids).
  const std::vector<double>& coupling_force_x() const { return ice_fx_; }
  // The interface's closest approach and pressures at the last evaluation (has_ice() only).
  coupling::InterfaceStats interface_stats() const { return interface_->stats(); }
  const std::vector<double>& coupling_force_y() const { return ice_fy_; }
  // Fluid positions within 1.5 dx + 2h of any ice particle (separation test, Section 4.6).
  const std::vector<double>& fluid_points_near_ice_x() const { return near_x_; }
  const std::vector<double>& fluid_points_near_ice_y() const { return near_y_; }
  // Recomputes the coupling forces and near points for the current fluid state and current
  // ice without advancing (the ablation "force every ice sub-step").
  void evaluate_coupling_only();
  // Recomputes a, drho, xsph at the current state (e.g. after set_ice at t^0).
  void refresh_forces();

  // Wave probes: elevation at each configured x now, and the history recorded every step.
  std::vector<double> probe_elevations() const;
  const std::vector<ProbeSample>& probe_history() const { return probe_history_; }
  // Highest-particle free-surface elevation above the still water depth near x; NaN if dry.
  double surface_elevation(double x) const;
  // Pressure probes: the Shepard-normalised kernel mean of the fluid pressure around each
  // configured point now (Pa; NaN where no fluid particle is within 2h).
  std::vector<double> probe_pressures() const;
  double pressure_at(double x, double y) const;

  Energies energies() const;
  double total_mass() const;  // sum of particle masses (constant: no particle is created)

  // Writes id, x, y, vx, vy, rho, p of the fluid particles.
  void write_snapshot(sph::SnapshotSeries& series) const;

  // Exact binary checkpoint of the full state; restore() needs a solver built from the same
  // configuration and continues bit-identically.
  void save(std::ostream& out) const;
  void restore(std::istream& in);

  // Timers of the last steps (seconds, accumulated), for profiling.
  struct Timers {
    double grid = 0, walls = 0, gradient = 0, forces = 0, integrate = 0, other = 0;
  };
  const Timers& timers() const { return timers_; }
  // Heap bytes held by the particle arrays, neighbour lists and grids (for the <= 1 KiB per
  // particle budget).
  std::size_t memory_bytes() const;
  // Number of fluid-fluid and fluid-wall pairs in the latest evaluation.
  std::uint64_t pair_count() const { return pairs_; }

 private:
  void build_particles();
  void set_piston(double t);
  void evaluate(double dt);  // the force evaluation at the end of a step of dt (0: none)
  void build_grids();
  void update_walls();
  void compute_neighbours();
  void compute_continuity(double dt);
  void compute_momentum(double dt);
  // rho += dt * rate and the pressure from the EOS (Eq. 3), for every fluid particle.
  void advance_density(const std::vector<double>& rate, double dt);
  void apply_sponge(double dt);
  void apply_relaxation_zone(double dt);
  double relaxation_rate() const;  // 1/s, at the wall
  void check_state() const;
  // After the drift: fails on a non-finite particle; one that left the tank is removed and
  // counted (escaped_particles: remove) or fails the run (stop, or past the limit).
  void handle_bad_particles();
  void reorder();
  coupling::FluidView fluid_view() const;

  FluidConfig cfg_;
  TaitEos eos_;
  sph::WendlandC2 kernel_;
  std::unique_ptr<Wavemaker> wavemaker_;
  std::unique_ptr<TargetWave> target_;  // generation: relaxation_zone
  FluidParticles fp_;
  WallParticles wp_;
  sph::CellGrid fluid_grid_, wall_grid_;
  NeighbourLists nbr_;
  std::vector<double> scratch_;
  // V_j = m_j / rho_j of the current density (rho^n in the gradient and continuity passes,
  // rho^{n+1} in the momentum pass): one division per particle instead of one per pair.
  std::vector<double> vol_;
  std::vector<std::uint32_t> slot_of_;
  double max_a2_ = 0.0, max_v2_ = 0.0;  // from the latest momentum pass (Eq. 15)
  bool wall_grid_built_ = false;         // wall grid is rebuilt only when the piston moved
  double wall_grid_piston_x_ = 0.0;
  bool particle_bad(std::size_t i) const;  // non-finite or outside the domain  // fluid grid slot of each particle (neighbour search)
  std::vector<std::int64_t> id_scratch_;
  double time_ = 0.0;
  long step_ = 0;
  double dt_bound_ = 0.0;
  PistonState piston_;
  double x_min_ = 0, x_max_ = 0, y_min_ = 0, y_max_ = 0;  // domain for the lost-particle check
  std::uint64_t pairs_ = 0;
  std::size_t initial_count_ = 0;  // fluid particles at the start
  double particle_area_ = 0.0;  // area per particle of the start lattice (dx^2 on a square one)
  Timers timers_;

  std::unique_ptr<coupling::Interface> interface_;
  bool ice_present_ = false;
  std::vector<double> ice_fx_, ice_fy_, near_x_, near_y_;
  std::vector<ProbeSample> probe_history_;
};

// In-process driver for tests: runs to t_end with dt = dt_bound(), writes a snapshot every
// snapshot_interval seconds (0: none) into out_dir (empty: no output). Returns the solver.
std::unique_ptr<FluidSolver> run_fluid_case(const FluidConfig& config, double t_end,
                                            const std::string& out_dir = "",
                                            double snapshot_interval = 0.0);

}  // namespace floe::fluid
