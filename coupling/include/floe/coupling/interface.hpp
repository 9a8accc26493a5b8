#pragma once
// The fluid-ice interface model (paper Sections 4.2-4.4). Ice particles in a fluid particle's
// support act as its dummy particles. The fluid solver owns one Interface and calls it from
// its force evaluation:
//   interface.set_ice(state)            ice at the time the fluid evaluates (t^{k+1})
//   interface.dummy_continuity_rate(f)  Eq. 18a for fluid particle f, in the continuity pass
//   interface.prepare(fluid)            Eqs. 20-21 and 32-36 after the density update: dummy
//                                       pressure (from p^{n+1}) and velocity
//   interface.add_dummy_force(f, ...)   Eq. 18b for fluid particle f, in the momentum pass
//   interface.forces_on_ice(fluid, ...) Eq. 19 for every ice particle
// Eq. 18b and Eq. 19 come from one pair function, so the momentum exchanged sums to zero.
#include <cstdint>
#include <span>
#include <vector>

#include "floe/sph/cell_grid.hpp"
#include "floe/sph/kernel.hpp"

namespace floe::coupling {

enum class DummyPressureModel { zhang_eq32, adami_eq37 };

// Ice state the fluid needs (structure of arrays, one entry per ice particle).
struct IceState {
  std::vector<std::int64_t> id;
  // ax, ay: the ice particle's acceleration WITHOUT the fluid force of Eq. 19 (internal stress,
  // gravity, loads, damping), e.g. the macro-step mean (v^{k+1} - v^k) / (n dt_I) - Phi^k / m.
  // The interface adds the fluid force itself, consistently with the dummy pressure (Eq. 32).
  std::vector<double> x, y, vx, vy, ax, ay, rho, volume, mass;
  std::size_t size() const { return id.size(); }
  void resize(std::size_t n);
};

// Read-only view of the fluid particles, with a grid built over them (indices into the spans).
struct FluidView {
  std::span<const double> x, y, vx, vy, rho, p, mass;
  const sph::CellGrid* grid = nullptr;
};

struct InterfaceParams {
  double h = 0.0;              // smoothing length (fluid and ice share it at the interface)
  double dx = 0.0;             // initial particle spacing
  double rho_fluid = 1000.0;   // rest density of water
  double sound_speed = 0.0;    // q_f of the fluid (Eq. 3)
  double alpha = 0.02;         // Monaghan viscosity coefficient at the interface (Eq. 10)
  double gx = 0.0, gy = -9.81; // gravity
  double max_distance_ratio = 1.5;  // cap of d_bd/d_bf in Eq. 20 (docs/physics.md, "Fluid-ice interface")
  bool no_slip = true;         // Eq. 21 dummy velocity in the viscous term, else ice velocity
  DummyPressureModel pressure_model = DummyPressureModel::zhang_eq32;
  // true: IceState ax, ay exclude the fluid force, and Eq. 32 is solved with Eq. 39 for a_i
  // (docs/coupling.md). false: ax, ay are the total acceleration, used as given (explicit; the
  // per-exchange gain lagged_gain() is then that of an added-mass instability).
  bool solve_acceleration = true;
};

// What prepare() saw at the interface: how close the fluid came to the ice and the pressures
// there. A fluid particle a fraction of dx from the ice is where a weakly compressible pressure
// spike starts (docs/notes/validation-notebook.md).
struct InterfaceStats {
  double min_gap = 0.0;                 // smallest fluid-ice particle distance [m]
  double fluid_pressure_at_min_gap = 0.0;  // pressure of that fluid particle [Pa]
  double max_fluid_pressure = 0.0;      // largest pressure of a fluid particle in an ice support
  double max_fluid_pressure_x = 0.0;    // x of the ice particle whose support holds it [m]
  double max_dummy_pressure = 0.0;      // largest dummy pressure (Eq. 32 or 37)
};

class Interface {
 public:
  explicit Interface(InterfaceParams params);

  void set_ice(const IceState& ice);
  const IceState& ice() const { return ice_; }
  const InterfaceParams& params() const { return params_; }

  // Dummy pressure (Eq. 32 or 37) and no-slip velocity (Eq. 21) of every ice particle from
  // its fluid neighbours; the a_i of Eq. 32 is the ice's ax, ay plus the Eq. 19 force that this
  // pressure produces, over m_i (solved per particle, exactly: both are affine). Ice particles with no fluid neighbour get no dummy values.
  void prepare(const FluidView& fluid);

  // Eq. 18a: the ice dummies' part of fluid particle f's continuity rate d rho_f / dt. It needs
  // only the ice state (set_ice), so it joins the fluid-fluid sum of Eq. 9 and the density the
  // pressures of Eqs. 10, 18b, 19 and 32 are taken from is that of the same step.
  double dummy_continuity_rate(std::size_t f, const FluidView& fluid) const;

  // Adds Eq. 18b / m_f to (ax, ay) for fluid particle f (after prepare()).
  void add_dummy_force(std::size_t f, const FluidView& fluid, double& ax, double& ay) const;

  // Eq. 19: force on every ice particle (aligned with ice().id), summed over fluid neighbours.
  void forces_on_ice(const FluidView& fluid, std::vector<double>& fx,
                     std::vector<double>& fy) const;

  // Positions of fluid particles within `radius` of any ice particle (for the separation
  // test of Section 4.6, which needs fluid particles near bond midpoints).
  void fluid_points_near_ice(const FluidView& fluid, double radius, std::vector<double>& px,
                             std::vector<double>& py) const;

  std::span<const double> dummy_pressure() const { return p_dum_; }
  std::span<const double> dummy_vx() const { return vx_dum_; }
  // Per ice particle: Lambda . G / m_i, the gain an explicit (lagged) a_i in Eq. 32 would have
  // per exchange (magnitude; the sign alternates). 0 without fluid neighbours.
  std::span<const double> lagged_gain() const { return gain_; }
  std::span<const double> dummy_vy() const { return vy_dum_; }
  const sph::CellGrid& ice_grid() const { return ice_grid_; }
  // Reduced from the last prepare() in ice order (deterministic); NaN with no fluid near.
  InterfaceStats stats() const;

 private:
  InterfaceParams params_;
  sph::WendlandC2 kernel_;
  IceState ice_;
  sph::CellGrid ice_grid_;
  std::vector<double> p_dum_, vx_dum_, vy_dum_, gain_;
  // Per ice particle, from prepare(): nearest fluid distance^2, that fluid's pressure, the
  // largest fluid pressure in the support.
  std::vector<double> gap2_, p_at_gap_, p_max_;
};

}  // namespace floe::coupling
