#include "floe/ice_service/handler.hpp"

#include <algorithm>
#include <istream>
#include <map>
#include <ostream>
#include <stdexcept>
#include <memory>

#include "floe/config/memory_budget.hpp"
#include "floe/config/section.hpp"
#include "floe/build_version.hpp"
#include "floe/ice/ice_solver.hpp"
#include "floe/service_kit/outputs.hpp"
#include "rigid_floe.hpp"

namespace floe::ice_service {

namespace {

template <class T>
void write_pod(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
T read_pod(std::istream& in) {
  T v{};
  in.read(reinterpret_cast<char*>(&v), sizeof v);
  if (!in) throw std::runtime_error("ice checkpoint: truncated coupling state");
  return v;
}
void write_vector(std::ostream& out, const std::vector<double>& v) {
  write_pod<std::uint64_t>(out, v.size());
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
}
std::vector<double> read_vector(std::istream& in) {
  const auto n = read_pod<std::uint64_t>(in);
  if (n > (std::uint64_t{1} << 32)) throw std::runtime_error("ice checkpoint: corrupt coupling state");
  std::vector<double> v(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double)));
  if (!in) throw std::runtime_error("ice checkpoint: truncated coupling state");
  return v;
}

void add(floe::v1::IceStepReply& r, const std::string& name, double value) {
  service_kit::add_diagnostic(r.mutable_diagnostics(), name, value);
}

class IceAdapter final : public service_kit::SolverAdapter {
 public:
  // half_kick_correction: false under the subiterated schedule, whose frozen force already is
  // the macro step's mean force (coordinator/src/schedule.cpp).
  IceAdapter(ice::IceConfig cfg, bool half_kick_correction)
      : solver_(std::move(cfg)), zero_(solver_.size(), 0.0), half_kick_correction_(half_kick_correction) {}

  void step(const service_kit::Envelope& request, service_kit::Envelope& reply) override {
    if (!request.has_ice_step_request())
      throw std::invalid_argument("ice service got a " + std::to_string(request.body_case()) + " step");
    const auto& req = request.ice_step_request();
    const auto& f = req.frozen_force();
    const std::size_t n = solver_.size();
    if (f.fx_size() == 0) {
      solver_.set_external_force(zero_, zero_);
    } else {
      if (static_cast<std::size_t>(f.fx_size()) != n || static_cast<std::size_t>(f.fy_size()) != n)
        throw std::invalid_argument("ice_step_request.frozen_force: expected " + std::to_string(n) +
                                    " fx and fy (one per ice particle), got " + std::to_string(f.fx_size()));
      solver_.set_external_force({f.fx().data(), n}, {f.fy().data(), n});
    }
    const auto& pts = req.fluid_points();
    if (pts.x_size() != pts.y_size()) throw std::invalid_argument("ice_step_request.fluid_points: x and y differ in length");
    solver_.set_fluid_points({pts.x().data(), static_cast<std::size_t>(pts.x_size())},
                             {pts.y().data(), static_cast<std::size_t>(pts.y_size())});
    if (req.substeps() > 0 && !(req.dt() > 0.0)) throw std::invalid_argument("ice_step_request.dt must be positive");
    if (req.substeps() > 0) {
      // The frozen force Phi^{k-1} also drove the last half-kick of the previous macro step; with
      // the force at t^k now known, that half-kick is redone with Phi^k: v += (T_prev / 2)
      // (Phi^k - Phi^{k-1}) / m. Over the macro steps the ice's velocity then sees the
      // trapezoidal mean of the frozen forces (velocity Verlet at the coupling level) instead of
      // the one-sided Phi^k, which pumps energy into the floe's heave on the compressible water
      // at a rate ~ (omega T)^2 / 4 per step (docs/coupling.md).
      const bool have_now = f.fx_size() != 0;
      if (half_kick_correction_ && prev_t_ > 0.0) {
        dfx_.resize(n);
        dfy_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
          dfx_[i] = (have_now ? f.fx(static_cast<int>(i)) : 0.0) - prev_fx_[i];
          dfy_[i] = (have_now ? f.fy(static_cast<int>(i)) : 0.0) - prev_fy_[i];
        }
        solver_.kick_external(dfx_, dfy_, 0.5 * prev_t_);
      }
      prev_fx_.assign(n, 0.0);
      prev_fy_.assign(n, 0.0);
      if (have_now) {
        std::copy(f.fx().begin(), f.fx().end(), prev_fx_.begin());
        std::copy(f.fy().begin(), f.fy().end(), prev_fy_.begin());
      }
      prev_t_ = req.substeps() * req.dt();
    }
    vx0_.assign(solver_.vx().begin(), solver_.vx().end());
    vy0_.assign(solver_.vy().begin(), solver_.vy().end());
    try {
      for (std::uint32_t k = 0; k < req.substeps(); ++k) solver_.substep(req.dt());
    } catch (const ice::NumericalFailure& e) {
      throw service_kit::NumericalFailure(std::string("ice: ") + e.what());
    }
    auto* r = reply.mutable_ice_step_reply();
    auto* b = r->mutable_ice();
    b->mutable_id()->Assign(solver_.ids().begin(), solver_.ids().end());
    b->mutable_x()->Assign(solver_.x().begin(), solver_.x().end());
    b->mutable_y()->Assign(solver_.y().begin(), solver_.y().end());
    b->mutable_vx()->Assign(solver_.vx().begin(), solver_.vx().end());
    b->mutable_vy()->Assign(solver_.vy().begin(), solver_.vy().end());
    // The acceleration the fluid needs for Eq. 32 is the ice's acceleration WITHOUT the fluid
    // force (coupling::IceState): the fluid adds F_i / m_i for the force its dummy pressure
    // produces, solving Eqs. 32 and 39 together (docs/coupling.md). Here the macro-step mean
    // (v^{k+1} - v^k) / (n dt_I) - Phi^k / m_i, exact since Phi^k is frozen over the sub-steps;
    // the mean, not the instantaneous value, so the ice's stress waves (periods of a few dt_I)
    // do not feed back through the dummy pressure as noise. Before the first step: internal
    // forces and gravity at the initial state.
    const bool no_force = f.fx_size() == 0;
    const std::span<const double> fx_used = no_force ? std::span<const double>(zero_) : std::span<const double>(f.fx().data(), n);
    const std::span<const double> fy_used = no_force ? std::span<const double>(zero_) : std::span<const double>(f.fy().data(), n);
    mean_ax_.resize(n);
    mean_ay_.resize(n);
    if (req.substeps() > 0) {
      const double inv_t = 1.0 / (req.substeps() * req.dt());
      for (std::size_t i = 0; i < n; ++i) {
        mean_ax_[i] = (solver_.vx()[i] - vx0_[i]) * inv_t - fx_used[i] / solver_.mass()[i];
        mean_ay_[i] = (solver_.vy()[i] - vy0_[i]) * inv_t - fy_used[i] / solver_.mass()[i];
      }
    } else if (!started_) {
      for (std::size_t i = 0; i < n; ++i) {
        mean_ax_[i] = solver_.ax()[i] - fx_used[i] / solver_.mass()[i];
        mean_ay_[i] = solver_.ay()[i] - fy_used[i] / solver_.mass()[i];
      }
    }
    started_ = started_ || req.substeps() > 0;
    b->mutable_ax()->Assign(mean_ax_.begin(), mean_ax_.end());
    b->mutable_ay()->Assign(mean_ay_.begin(), mean_ay_.end());
    b->mutable_rho()->Assign(solver_.rho().begin(), solver_.rho().end());
    b->mutable_volume()->Assign(solver_.volume().begin(), solver_.volume().end());
    b->mutable_mass()->Assign(solver_.mass().begin(), solver_.mass().end());
    r->set_dt_bound(solver_.dt_bound());
    r->set_thickness_crossing_time(solver_.thickness_crossing_time());
    r->set_pieces(static_cast<std::uint32_t>(solver_.piece_count()));
    r->set_broken_bonds(solver_.broken_bond_count());
    r->set_max_plastic_strain(solver_.max_plastic_strain());
    r->mutable_piece_of()->Assign(solver_.piece().begin(), solver_.piece().end());
    const auto t = solver_.totals();
    add(*r, "dx_m", solver_.config().dx);
    add(*r, "kinetic_energy_J", t.kinetic_energy);
    add(*r, "strain_energy_J", t.strain_energy);
    add(*r, "momentum_x", t.momentum_x);
    add(*r, "momentum_y", t.momentum_y);
    add(*r, "max_principal_stress_Pa", t.max_principal_stress);
    add(*r, "max_principal_stress_x_m", t.max_principal_stress_x);
    add(*r, "max_principal_stress_along_m", t.max_principal_stress_along);
    add(*r, "max_plastic_strain_along_m", t.max_plastic_strain_along);
    add(*r, "max_plastic_strain_away_from_ends", t.max_plastic_strain_away_from_ends);
    add(*r, "max_plastic_strain_away_from_ends_along_m", t.max_plastic_strain_away_from_ends_along);
    r->clear_cracks();
    const auto sites = solver_.crack_sites();
    for (const auto& c : sites) {
      auto* site = r->add_cracks();
      site->set_along_m(c.along);
      site->set_depth_fraction(c.depth_fraction);
      site->set_max_plastic_strain(c.max_plastic_strain);
      site->set_begin_m(c.begin);
      site->set_end_m(c.end);
    }
    // How many sites this reply has, of any depth; its presence tells the coordinator that this
    // ice service reports cracks at all (a solver that does not sends neither).
    add(*r, "crack_sites", static_cast<double>(sites.size()));
  }

  std::string snapshot(const std::string& out_dir, unsigned index) override {
    solver_.write_snapshot(snapshots_.series(out_dir, index));
    return snapshots_.index_path(out_dir);
  }

  // The solver's state, then the coupling memory of this adapter (Phi^{k-1} and its macro-step
  // length for the half-kick correction, the started flag), so a resumed run gives the same bits.
  void save(std::ostream& out) const override {
    solver_.save(out);
    write_pod(out, prev_t_);
    write_pod(out, static_cast<std::uint8_t>(started_));
    write_vector(out, prev_fx_);
    write_vector(out, prev_fy_);
  }
  void restore(std::istream& in) override {
    solver_.restore(in);
    prev_t_ = read_pod<double>(in);
    started_ = read_pod<std::uint8_t>(in) != 0;
    prev_fx_ = read_vector(in);
    prev_fy_ = read_vector(in);
  }
  void write_last_snapshot() override {
    if (!snapshots_.last_folder().empty()) solver_.write_snapshot(snapshots_.series(snapshots_.last_folder(), 0));
  }

 private:
  ice::IceSolver solver_;
  std::vector<double> zero_;
  std::vector<double> vx0_, vy0_, mean_ax_, mean_ay_;  // for the macro-step mean acceleration
  bool started_ = false;
  std::vector<double> prev_fx_, prev_fy_, dfx_, dfy_;  // Phi^{k-1}, for the half-kick correction
  double prev_t_ = 0.0;                                // its macro step n dt_I (0: none yet)
  bool half_kick_correction_ = true;
  service_kit::SnapshotFolders snapshots_{"ice"};
};

// The rigid floe (ice_service/rigid/rigid_floe.hpp): same reply, one piece, no stress.
class RigidAdapter final : public service_kit::SolverAdapter {
 public:
  explicit RigidAdapter(const ice::IceConfig& cfg) : floe_(cfg) {}

  void step(const service_kit::Envelope& request, service_kit::Envelope& reply) override {
    if (!request.has_ice_step_request())
      throw std::invalid_argument("ice service got a " + std::to_string(request.body_case()) + " step");
    const auto& req = request.ice_step_request();
    const auto& f = req.frozen_force();
    if (f.fx_size() != f.fy_size())
      throw std::invalid_argument("ice_step_request.frozen_force: fx and fy differ in length");
    floe_.set_external_force({f.fx().data(), static_cast<std::size_t>(f.fx_size())},
                             {f.fy().data(), static_cast<std::size_t>(f.fy_size())});
    if (req.substeps() > 0 && !(req.dt() > 0.0)) throw std::invalid_argument("ice_step_request.dt must be positive");
    try {
      for (std::uint32_t k = 0; k < req.substeps(); ++k) floe_.substep(req.dt());
    } catch (const std::runtime_error& e) {
      throw service_kit::NumericalFailure(std::string("ice (rigid): ") + e.what());
    }
    auto* r = reply.mutable_ice_step_reply();
    auto* b = r->mutable_ice();
    b->mutable_id()->Assign(floe_.ids().begin(), floe_.ids().end());
    b->mutable_x()->Assign(floe_.x().begin(), floe_.x().end());
    b->mutable_y()->Assign(floe_.y().begin(), floe_.y().end());
    b->mutable_vx()->Assign(floe_.vx().begin(), floe_.vx().end());
    b->mutable_vy()->Assign(floe_.vy().begin(), floe_.vy().end());
    // As for the deformable ice: the acceleration without the fluid force (coupling::IceState).
    const std::size_t n = floe_.size();
    const bool no_force = static_cast<std::size_t>(f.fx_size()) != n;
    other_ax_.resize(n);
    other_ay_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      other_ax_[i] = floe_.ax()[i] - (no_force ? 0.0 : f.fx(static_cast<int>(i)) / floe_.mass()[i]);
      other_ay_[i] = floe_.ay()[i] - (no_force ? 0.0 : f.fy(static_cast<int>(i)) / floe_.mass()[i]);
    }
    b->mutable_ax()->Assign(other_ax_.begin(), other_ax_.end());
    b->mutable_ay()->Assign(other_ay_.begin(), other_ay_.end());
    b->mutable_rho()->Assign(floe_.rho().begin(), floe_.rho().end());
    b->mutable_volume()->Assign(floe_.volume().begin(), floe_.volume().end());
    b->mutable_mass()->Assign(floe_.mass().begin(), floe_.mass().end());
    r->set_dt_bound(floe_.dt_bound());
    r->set_pieces(1);
    r->set_broken_bonds(0);
    r->set_max_plastic_strain(0.0);
    r->mutable_piece_of()->Resize(static_cast<int>(floe_.size()), 0);
    add(*r, "dx_m", floe_.config().dx);
    add(*r, "kinetic_energy_J", floe_.kinetic_energy());
    add(*r, "strain_energy_J", 0.0);
    add(*r, "momentum_x", floe_.total_mass() * floe_.velocity_x());
    add(*r, "momentum_y", floe_.total_mass() * floe_.velocity_y());
    add(*r, "angle_rad", floe_.angle());
    add(*r, "angular_velocity_rad_s", floe_.angular_velocity());
  }

  std::string snapshot(const std::string& out_dir, unsigned index) override {
    floe_.write_snapshot(snapshots_.series(out_dir, index));
    return snapshots_.index_path(out_dir);
  }

  void save(std::ostream& out) const override { floe_.save(out); }
  void restore(std::istream& in) override { floe_.restore(in); }

 private:
  ice::RigidFloe floe_;
  std::vector<double> other_ax_, other_ay_;
  service_kit::SnapshotFolders snapshots_{"ice"};
};

}  // namespace

const std::vector<std::string>& model_names() {
  static const std::vector<std::string> names = {"elastoplastic", "elastic", "rigid"};
  return names;
}

floe::v1::Hello hello(const std::string& model) {
  floe::v1::Hello h;
  h.set_role(floe::v1::ICE);
  h.set_solver_name(model.empty() ? "floe_ice" : "floe_ice/" + model);
  h.set_solver_version(floe::build_version());
  h.add_capabilities("checkpoint");
  h.add_capabilities("snapshot");
  h.add_capabilities("separation");
  return h;
}

ice::IceConfig config_from_case(const config::Section& root) {
  std::optional<double> shared_dx;
  if (root.has("fluid") && root.child("fluid").has("dx")) shared_dx = root.child("fluid").number("dx", config::Quantity::length);
  return ice::parse_ice_section(root.child("ice"), shared_dx);
}

service_kit::Handler make_handler(const std::string& case_text, const std::string& label, const std::string& model) {
  const config::Section root = config::Section::parse_text(case_text, label);
  ice::IceConfig cfg = config_from_case(root);
  const ice::IceSizeEstimate e = ice::estimate_size(cfg);
  config::require_memory_for(root.child("ice"), cfg.dx, e.particles, "ice", e.bytes);
  const bool subiterated = root.has("run") && root.child("run").has("schedule") &&
                           root.child("run").text("schedule", "") == "subiterated";
  if (model == "elastoplastic") cfg.model = ice::IceModel::elastoplastic;
  if (model == "elastic") cfg.model = ice::IceModel::elastic;
  if (model == "rigid") return service_kit::make_handler(std::make_shared<RigidAdapter>(cfg), "ice");
  return service_kit::make_handler(std::make_shared<IceAdapter>(std::move(cfg), !subiterated), "ice");
}

}  // namespace floe::ice_service
