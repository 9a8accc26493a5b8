#include "floe/coordinator/run.hpp"
#include "floe/coordinator/handshake.hpp"
#include "floe/coordinator/run_folder.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <thread>

#include <zmq.hpp>

#include "floe/bus/coordinator_bus.hpp"
#include "floe/bus/trace.hpp"
#include "floe/config/section.hpp"
#include "floe/build_version.hpp"
#include "floe/coordinator/breakup.hpp"
#include "floe/coordinator/case_file.hpp"
#include "floe/coordinator/checkpoint_state.hpp"
#include "floe/coordinator/crack_tracker.hpp"
#include "floe/coordinator/folder_lock.hpp"
#include "floe/coordinator/interrupt.hpp"
#include "floe/coordinator/launcher.hpp"
#include "floe/coordinator/outputs.hpp"
#include "floe/coordinator/peer.hpp"
#include "floe/coordinator/progress.hpp"
#include "floe/coordinator/schedule.hpp"
#include "floe/coordinator/stop_rules.hpp"
#include "floe/fluid/wavemaker.hpp"
#include "floe/sph/snapshot_series.hpp"
#include "floe/fluid_service/handler.hpp"
#include "floe/ice_service/handler.hpp"

namespace floe::coordinator {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double scalar(const google::protobuf::RepeatedPtrField<floe::v1::Scalar>& list, const std::string& name,
              double fallback = NAN) {
  for (const auto& s : list)
    if (s.name() == name) return s.value();
  return fallback;
}

// Adds the seconds of its scope to a sum.
class TimeInto {
 public:
  explicit TimeInto(double& sum) : sum_(sum), t0_(Clock::now()) {}
  ~TimeInto() { sum_ += seconds_since(t0_); }
  TimeInto(const TimeInto&) = delete;
  TimeInto& operator=(const TimeInto&) = delete;

 private:
  double& sum_;
  Clock::time_point t0_;
};

struct Failure {
  int code;
  std::string message;
};

// Ctrl-C or SIGTERM before the services connected: nothing was computed.
struct HandshakeInterrupted {
  int signal;
};

class Run {
 public:
  Run(const RunOptions& opt, Case c, fs::path out) : opt_(opt), case_(std::move(c)), out_(std::move(out)) {}
  // However the run ended, its ipc socket file goes with it (the bus first: it is bound there).
  ~Run() {
    fluid_.reset();
    ice_.reset();
    bus_.reset();
    if (!ipc_file_.empty()) {
      std::error_code ec;
      fs::remove(ipc_file_, ec);
    }
  }
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  int execute();

 private:
  void start_peers();
  void snapshot();
  void checkpoint();
  void resume_from(const fs::path& folder);
  void record_row();
  std::vector<std::string> make_columns() const;
  void collect_diagnostic_names();
  void map_checkpoint_columns();  // after a resume: this version's row -> the checkpoint's columns
  void write_summary(const std::string& status, const std::string& error);
  struct HeaveWindow {
    double start_s = NAN;  // when the full-height regular wave reaches the floe's middle (NaN: no regular wave)
    double period_s = NAN;
  };
  HeaveWindow heave_window() const;
  double heave_trough_to_peak(const HeaveWindow& w) const;
  std::string where() const;
  void write_cracks(Json& j) const;
  void print_cracks() const;
  // Whether the ice service reports cracks (the crack_sites diagnostic; not every solver does).
  bool reports_cracks() const {
    return peers_.ice && !std::isnan(scalar(state_.ice.diagnostics(), "crack_sites"));
  }
  // The sweep's breaking test (Fig. 13): a chip at the floe's ends does not break the floe. An ice
  // service that does not send the diagnostic is judged by its floe-wide largest strain.
  double max_plastic_strain_away_from_ends() const {
    const double away = scalar(state_.ice.diagnostics(), "max_plastic_strain_away_from_ends");
    return std::isnan(away) ? state_.ice.max_plastic_strain() : away;
  }
  void stop_services(const std::string& reason);
  void note_floe_lattice() const;  // says on stderr when whole particles change the floe's size
  void write_fracture_events(const std::vector<FractureEvent>& events, bool fresh) const;

  const RunOptions& opt_;
  Case case_;
  fs::path out_;
  Clock::time_point start_ = Clock::now();

  std::unique_ptr<zmq::context_t> context_;
  std::unique_ptr<bus::TraceWriter> trace_;
  std::unique_ptr<bus::CoordinatorBus> bus_;
  std::vector<ChildProcess> children_;
  fs::path ipc_file_;                   // the socket file of an ipc:// endpoint
  std::vector<bus::Role> child_roles_;  // the role each child serves
  bool watch_children_ = false;         // from the handshake to the shutdown
  void watch_children();
  // "the ice service (...) died: killed by signal 9 (SIGKILL); its last stderr lines: ..." when
  // the child serving `role` has ended or ends within 0.3 s, else "".
  std::string death_report(bus::Role role);
  std::unique_ptr<Peer> fluid_, ice_;
  std::map<bus::Role, floe::v1::Hello> hellos_;
  Peers peers_;

  CouplingState state_;
  BreakupTracker breakup_;
  CrackTracker cracks_;
  std::unique_ptr<TimeSeries> series_;
  std::vector<std::string> fluid_diag_, ice_diag_;
  // The columns are fixed with the diagnostics' names, from the reply a run starts or resumes
  // with: a checkpoint of a version whose ice sent no cracks keeps its columns after the resume.
  bool crack_column_ = false;
  std::vector<std::ptrdiff_t> checkpoint_column_source_;  // empty: the row is already in column order
  std::uint32_t next_snapshot_ = 0;
  std::uint64_t last_snapshot_step_ = UINT64_MAX;
  std::string ended_by_;  // the run.stop_* key that ended the run before t_end, if one did
  double next_output_s_ = 0.0;
  std::string last_checkpoint_ = "none";
  bool resumed_ = false;   // --resume: the checkpoint is restored (before that, the folder is left alone)
  fs::path resumed_from_;  // the checkpoint a --resume started from
  double handler_seconds_ = 0.0;  // snapshots and checkpoints: the services' work, not messaging
  // The wall of the macro-step loop and the solvers' own step time within it, so that the cost
  // of a mode can be told from its set-up.
  double loop_seconds_ = 0.0;
  double fluid_handler_at_loop_ = 0.0, ice_handler_at_loop_ = 0.0;
};

void Run::start_peers() {
  if (opt_.in_process) {
    if (case_.has_fluid) {
      fluid_ = std::make_unique<InProcessPeer>(floe::v1::FLUID, fluid_service::make_handler(case_.text, case_.file));
      hellos_[floe::v1::FLUID] = fluid_service::hello();
    }
    if (case_.has_ice) {
      ice_ = std::make_unique<InProcessPeer>(floe::v1::ICE, ice_service::make_handler(case_.text, case_.file, ""));
      hellos_[floe::v1::ICE] = ice_service::hello("");
    }
  } else {
    context_ = std::make_unique<zmq::context_t>(1);
    bus::BusOptions bo;
    bo.watch = [this] { watch_children(); };
    bo.heartbeat_ms = case_.run.heartbeat_ms;
    bo.timeout_ms = case_.run.timeout_ms;
    const SecuritySettings& security = case_.run.security;
    if (security.curve) {
      bo.curve_key_dir = security.server_key_dir;
      bo.curve_clients_dir = security.client_key_dir;
    }
    if (!opt_.record_trace.empty()) {
      trace_ = std::make_unique<bus::TraceWriter>(opt_.record_trace);
      bo.trace = trace_.get();
    }
    std::string endpoint = case_.run.endpoint;
    if (endpoint.empty()) {
      remove_stale_sockets();
      endpoint = "ipc:///tmp/floecoupler-" + std::to_string(getpid()) + "-" + case_.hash.substr(0, 8) + ".sock";
    }
    if (endpoint.rfind("ipc://", 0) == 0) ipc_file_ = endpoint.substr(6);  // bound here: removed at the end
    bus_ = std::make_unique<bus::CoordinatorBus>(*context_, endpoint, bo);
    std::vector<bus::Role> roles;
    std::vector<bus::Role>& child_roles = child_roles_;
    auto launch = [&](bus::Role role, const ServiceSettings& s, const char* exe) {
      roles.push_back(role);
      if (!s.endpoint.empty() && s.command.empty()) return;  // already running, connects by itself
      std::vector<std::string> argv = s.command;
      if (argv.empty()) argv.push_back(find_service_executable(exe));
      argv.push_back("--connect");
      argv.push_back(bus_->endpoint());
      if (security.curve && !security.service_key_dir.empty()) {
        argv.insert(argv.end(), {"--curve-server-key", (fs::path(security.server_key_dir) / "public.key").string(),
                                 "--curve-key-dir", security.service_key_dir});
      }
      children_.emplace_back(argv);
      child_roles.push_back(role);
    };
    if (case_.has_fluid) launch(floe::v1::FLUID, case_.run.fluid_service, "fluid_service");
    if (case_.has_ice) launch(floe::v1::ICE, case_.run.ice_service, "ice_service");
    const std::string run_id = case_.run.name + "-" + case_.hash.substr(0, 8);
    // The handshake in slices, so that a service that could not start or died at once is
    // reported when it ends, not at the deadline. A command that exits 0 may have started the
    // service in the background: only a failed one, of a role not yet connected, ends it.
    for (bus::Role role : roles)
      if (std::find(child_roles.begin(), child_roles.end(), role) == child_roles.end())
        std::cerr << "floecoupler: waiting for the " << bus::role_name(role) << " service: start it with "
                  << bus::role_name(role) << "_service --connect " << bus_->endpoint()
                  << (security.curve ? " --curve-server-key " + (fs::path(security.server_key_dir) / "public.key").string() +
                                           " --curve-key-dir " +
                                           (security.service_key_dir.empty()
                                                ? std::string("DIR (its key pair, its public.key in ") +
                                                      security.client_key_dir + ")"
                                                : security.service_key_dir)
                                     : std::string())
                  << "\n";
    const auto deadline = Clock::now() + std::chrono::milliseconds(std::max<std::uint32_t>(30000, case_.run.timeout_ms));
    auto give_up_early = [&] {
      if (const int sig = InterruptWatch::received()) throw HandshakeInterrupted{sig};
      const std::vector<bus::Role> connected = bus_->roles();
      for (std::size_t k = 0; k < children_.size(); ++k)
        if (const int status = children_[k].exit_status();
            status > 0 && std::find(connected.begin(), connected.end(), child_roles[k]) == connected.end())
          throw bus::BusError("the service " + children_[k].describe() + " ended with exit status " + std::to_string(status) +
                              " before it connected" +
                              (status == 127 ? " (127: it could not be executed; expected the build's bin/ folder "
                                               "beside floecoupler, the program on PATH, or run.services.ROLE.command)"
                                             : ""));
    };
    give_up_early();  // an interrupt or a command that failed before the first slice
    try {
      hellos_ = accept_in_slices(*bus_, roles, case_.hash, case_.text, run_id, deadline, give_up_early);
    } catch (const bus::Timeout& e) {
      if (!security.curve) throw;
      throw bus::Timeout(std::string(e.what()) +
                         " (with CURVE, a service given another --curve-server-key than this coordinator's public "
                         "key, or one without CURVE, cannot connect and is not logged; one whose key is not in "
                         "client_key_dir is)");
    }
    watch_children_ = true;
    const auto reply_timeout = std::chrono::milliseconds(case_.run.reply_timeout_ms);
    if (case_.has_fluid) fluid_ = std::make_unique<BusPeer>(*bus_, floe::v1::FLUID, reply_timeout);
    if (case_.has_ice) ice_ = std::make_unique<BusPeer>(*bus_, floe::v1::ICE, reply_timeout);
  }
  peers_.fluid = fluid_.get();
  peers_.ice = ice_.get();
}

// The solvers' own diagnostics become time-series columns, in the order of their first reply.
void Run::collect_diagnostic_names() {
  if (peers_.fluid)
    for (const auto& s : state_.fluid.diagnostics())
      fluid_diag_.push_back(s.name());
  if (peers_.ice)
    for (const auto& s : state_.ice.diagnostics())
      ice_diag_.push_back(s.name());
  crack_column_ = reports_cracks();
}

std::vector<std::string> Run::make_columns() const {
  // dt_*_s: the step just taken; *_bound_s: the bounds the solvers reported after it (Eqs.
  // 14-15), from which the next step's n is chosen.
  // frozen_force_bound_s: run.frozen_force_crossings x th / q_I (0: off or not coupled).
  std::vector<std::string> c = {"t_s",           "macro_step",  "n", "dt_fluid_s", "dt_ice_s",
                                "fluid_bound_s", "ice_bound_s", "frozen_force_bound_s"};
  if (case_.run.depth_m > 0) c.insert(c.begin() + 1, "t_nd");
  if (case_.run.schedule == ScheduleKind::subiterated) {
    c.push_back("subiteration_passes");
    c.push_back("subiteration_residual");
  }
  if (peers_.ice) {
    // pieces: across the floe (BreakupTracker::pieces_across); fragments: every connected part,
    // chips crushed off a corner or a face included.
    for (const char* k : {"pieces", "broken_bonds", "max_plastic_strain", "heave_m", "fracture_events", "fragments"})
      c.push_back(k);
    if (crack_column_) c.push_back("through_cracks");  // CrackTracker::through_count
    if (peers_.fluid) {
      c.push_back("force_x_N");
      c.push_back("force_y_N");
    }
    for (const auto& d : ice_diag_) c.push_back("ice_" + d);
  }
  for (const auto& d : fluid_diag_) c.push_back("fluid_" + d);
  return c;
}

void Run::record_row() {
  std::vector<double> row = {state_.time_s, static_cast<double>(state_.macro_step), static_cast<double>(state_.n),
                             state_.dt_fluid, state_.dt_ice, peers_.fluid ? state_.fluid.dt_bound() : 0.0,
                             peers_.ice ? state_.ice.dt_bound() : 0.0,
                             frozen_force_bound(state_, peers_, case_.run)};
  if (case_.run.depth_m > 0) row.insert(row.begin() + 1, state_.time_s / case_.run.time_unit_s());
  if (case_.run.schedule == ScheduleKind::subiterated) {
    row.push_back(static_cast<double>(state_.subiteration_passes));
    row.push_back(state_.subiteration_residual);
  }
  if (peers_.ice) {
    row.push_back(static_cast<double>(breakup_.pieces_across()));
    row.push_back(static_cast<double>(state_.ice.broken_bonds()));
    row.push_back(state_.ice.max_plastic_strain());
    row.push_back(breakup_.heave_m(state_.ice));
    row.push_back(static_cast<double>(breakup_.events().size()));
    row.push_back(state_.ice.pieces());
    if (crack_column_) row.push_back(static_cast<double>(cracks_.through_count()));
    if (peers_.fluid) {
      double fx = 0, fy = 0;
      for (double v : state_.fluid.forces_on_ice().fx()) fx += v;
      for (double v : state_.fluid.forces_on_ice().fy()) fy += v;
      row.push_back(fx);
      row.push_back(fy);
    }
    for (const auto& d : ice_diag_) row.push_back(scalar(state_.ice.diagnostics(), d));
  }
  for (const auto& d : fluid_diag_) row.push_back(scalar(state_.fluid.diagnostics(), d));
  if (!checkpoint_column_source_.empty()) {
    std::vector<double> by_name(checkpoint_column_source_.size(), NAN);
    for (std::size_t k = 0; k < by_name.size(); ++k)
      if (checkpoint_column_source_[k] >= 0) by_name[k] = row[static_cast<std::size_t>(checkpoint_column_source_[k])];
    row = std::move(by_name);
  }
  series_->append(row);
}

void Run::map_checkpoint_columns() {
  const std::vector<std::string> now = make_columns();
  const std::vector<std::string>& columns = series_->columns();
  checkpoint_column_source_.clear();
  if (columns == now) return;
  // Resumed from a checkpoint of an older version, whose time series has other columns: keep
  // its columns, filled by name (NaN for one this version no longer has).
  for (const auto& c : columns) {
    const auto it = std::find(now.begin(), now.end(), c);
    checkpoint_column_source_.push_back(it == now.end() ? -1 : it - now.begin());
  }
}

void Run::snapshot() {
  // Writing files is the services' work, not messaging: bus_seconds leaves it out.
  const TimeInto account(handler_seconds_);
  for (Peer* p : {peers_.fluid, peers_.ice}) {
    if (!p) continue;
    Envelope req;
    req.mutable_header()->set_macro_step(state_.macro_step);
    req.mutable_header()->set_sim_time(state_.time_s);
    req.mutable_snapshot_request()->set_out_dir(fs::absolute(out_).string());
    req.mutable_snapshot_request()->set_index(next_snapshot_);
    Envelope rep = p->request(req);
    if (!rep.has_snapshot_reply())
      throw bus::BusError(p->name() + " service answered " + std::string(bus::body_name(rep)) + " to a snapshot_request");
  }
  ++next_snapshot_;
  last_snapshot_step_ = state_.macro_step;
}

void Run::checkpoint() {
  const TimeInto account(handler_seconds_);
  const fs::path folder = fs::absolute(checkpoint_folder(out_, state_.macro_step));
  fs::create_directories(folder);
  for (Peer* p : {peers_.fluid, peers_.ice}) {
    if (!p) continue;
    Envelope req;
    req.mutable_header()->set_macro_step(state_.macro_step);
    req.mutable_header()->set_sim_time(state_.time_s);
    req.mutable_checkpoint_save()->set_path((folder / (p->name() + ".bin")).string());
    Envelope rep = p->request(req);
    if (!rep.has_checkpoint_saved())
      throw bus::BusError(p->name() + " service answered " + std::string(bus::body_name(rep)) + " to a checkpoint_save");
  }
  CoordinatorCheckpoint c;
  c.state = state_;
  c.events = breakup_.events();
  c.edge_x = breakup_.up_wave_edge_m();
  c.middle_id = breakup_.middle_id();
  c.initial_x = breakup_.initial_x();
  c.middle_y0 = breakup_.middle_y0();
  c.merge_distance = breakup_.merge_distance();
  c.cracks = cracks_.cracks();
  c.crack_merge_distance = cracks_.merge_distance();
  c.columns = series_->columns();
  c.rows = series_->data();
  c.next_snapshot = next_snapshot_;
  c.next_output_s = next_output_s_;
  save_coordinator_checkpoint(folder / "coordinator.bin", c);
  write_file_atomically(folder / "case.yaml", case_.text);
  // A recorded resume keeps the checkpoint it started from: its trace replays from there.
  mark_latest_checkpoint(out_, folder, case_.run.keep_checkpoints_every, opt_.record_trace.empty() ? fs::path() : resumed_from_);
  last_checkpoint_ = folder.string() + " (macro step " + std::to_string(state_.macro_step) + ")";
}

void Run::resume_from(const fs::path& folder) {
  // A checkpoint that cannot be read, or that the case (with its --set values) does not fit, is
  // bad input: the folder stays as it was (execute()).
  const auto refused = [&](const std::string& why) {
    return config::CaseError(folder.string() + ": cannot resume from this checkpoint: " + why +
                             "; expected a checkpoint of this case and these solvers (the same ice model; no --set "
                             "that changes dx, the tank, the water or the floe, which changes the particles it holds)");
  };
  CoordinatorCheckpoint c;
  try {
    c = load_coordinator_checkpoint(folder / "coordinator.bin");
  } catch (const std::runtime_error& e) {
    throw refused(e.what());
  }
  for (Peer* p : {peers_.fluid, peers_.ice}) {
    if (!p) continue;
    Envelope req;
    req.mutable_header()->set_macro_step(c.state.macro_step);
    req.mutable_header()->set_sim_time(c.state.time_s);
    req.mutable_checkpoint_restore()->set_path(fs::absolute(folder / (p->name() + ".bin")).string());
    Envelope rep;
    try {
      rep = p->request(req);
    } catch (const bus::RemoteError& e) {
      if (e.code() == floe::v1::NUMERICAL_FAILURE) throw;
      throw refused(e.what());
    }
    if (!rep.has_checkpoint_restored())
      throw bus::BusError(p->name() + " service answered " + std::string(bus::body_name(rep)) + " to a checkpoint_restore");
  }
  resumed_ = true;  // from here on the folder is rewritten (time series, snapshots)
  resumed_from_ = folder;
  state_ = c.state;
  breakup_.restore(c.events, c.edge_x, c.middle_id, c.middle_y0, c.merge_distance, c.initial_x);
  if (peers_.ice) breakup_.update(state_.ice, state_.time_s);  // the pieces, for a summary before the next step
  const bool cracks_kept = c.crack_merge_distance > 0;  // version 3
  cracks_.restore(c.cracks, cracks_kept ? c.crack_merge_distance : crack_merge_distance(breakup_.dx()),
                  breakup_.floe_length_m());
  // A checkpoint before version 3 kept no cracks, and its replies carry none: the cracks there
  // already are found, and dated, with the first step after the resume.
  series_->restore(c.columns, c.rows);
  next_snapshot_ = c.next_snapshot;
  next_output_s_ = c.next_output_s;
  if (const std::size_t n = sph::SnapshotSeries::remove_from(out_, next_snapshot_))
    std::cerr << "floecoupler: removed " << n << " snapshot files numbered " << next_snapshot_
              << " and on from " << (out_ / "snapshots").string()
              << ": they are of the steps after the checkpoint, which this run computes again\n";
  last_checkpoint_ = folder.string() + " (macro step " + std::to_string(c.state.macro_step) + ")";
}

// The cracks by the paper's strain indicator (CrackTracker), and the pieces and the fracture
// length the through cracks give, beside those of the separation test above.
void Run::write_cracks(Json& j) const {
  if (!reports_cracks()) return;  // this ice service does not report cracks: no keys, not "none"
  const double D = case_.run.depth_m;
  const auto over_d = [&](double m) { return D > 0 ? Json::number(m / D) : Json::number(NAN); };
  Json list = Json::array();
  for (const auto& c : cracks_.cracks())
    list.push(Json::object()
                  .set("along_m", Json::number(c.along_m))
                  .set("along_over_D", over_d(c.along_m))
                  .set("depth_fraction", Json::number(c.depth_fraction))
                  .set("max_plastic_strain", Json::number(c.max_plastic_strain))
                  .set("first_t_s", Json::number(c.first_t_s))
                  .set("through_t_s", Json::number(c.through_t_s))
                  .set("at_edge", Json::boolean(cracks_.at_edge(c))));
  j.set("cracks", std::move(list));
  j.set("through_cracks", Json::integer(static_cast<long>(cracks_.through_count())));
  j.set("pieces_by_cracks", Json::integer(static_cast<long>(cracks_.through_count()) + 1));
  Json lengths = Json::array();
  for (double l : cracks_.piece_lengths_m()) lengths.push(Json::number(l));
  j.set("piece_lengths_by_cracks_m", std::move(lengths));
  j.set("crack_fracture_length_m", Json::number(cracks_.fracture_length_m()));
  j.set("crack_fracture_length_over_D", over_d(cracks_.fracture_length_m()));
}

// e.g. "  cracks (plastic strain >= 0.1): 1.69 D through the thickness at t = 35.2 s; 2.4 D, 75% of the thickness".
void Run::print_cracks() const {
  if (cracks_.cracks().empty()) return;
  const double D = case_.run.depth_m;
  std::ostringstream os;
  os.precision(4);
  os << "  cracks (plastic strain >= 0.1):";
  const char* sep = " ";
  for (const auto& c : cracks_.cracks()) {
    os << sep;
    sep = "; ";
    if (D > 0) os << c.along_m / D << " D";
    else os << c.along_m << " m";
    if (c.through()) os << " through the thickness at t = " << c.through_t_s << " s";
    else os << ", " << std::lround(100.0 * c.depth_fraction) << "% of the thickness";
    if (cracks_.at_edge(c)) os << " (at the floe's end: a chip)";
  }
  std::cout << os.str() << "\n";
}

std::string Run::where() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "at macro step %llu (t = %.6g s)", static_cast<unsigned long long>(state_.macro_step),
                state_.time_s);
  return buf;
}

// Y_m of Fig. 12 for a regular-wave case: over the whole periods of the window, up to the
// first fracture.
Run::HeaveWindow Run::heave_window() const {
  const config::Section root = config::Section::parse_text(case_.text, case_.file);
  const fluid::FluidConfig fc = fluid_service::config_from_case(root);
  if (fc.wavemaker.type != fluid::WavemakerType::regular) return {};
  const ice::IceConfig ic = ice_service::config_from_case(root);
  // The full-height wave leaves the paddle (at x = 0) at the ramp's end and reaches the floe's
  // middle at the linear group velocity; the periods before are still water or the ramp there.
  const double x_mid = ic.floe.left_edge + 0.5 * ic.floe.built_length(ic.dx);
  const double omega = 2.0 * std::numbers::pi / fc.wavemaker.period;
  return {fc.wavemaker.start_time + fc.wavemaker.ramp_periods * fc.wavemaker.period +
              x_mid / fluid::group_velocity(omega, fc.depth, fc.gravity),
          fc.wavemaker.period};
}

double Run::heave_trough_to_peak(const HeaveWindow& w) const {
  if (std::isnan(w.start_s)) return NAN;
  double stop = state_.time_s;
  for (const auto& e : breakup_.events()) stop = std::min(stop, e.t_s);
  const auto& names = series_->columns();
  const auto t_col = std::find(names.begin(), names.end(), "t_s") - names.begin();
  const auto h_col = std::find(names.begin(), names.end(), "heave_m") - names.begin();
  if (h_col >= static_cast<long>(names.size())) return NAN;
  std::vector<double> t, y;
  for (const auto& row : series_->data()) {
    t.push_back(row[static_cast<std::size_t>(t_col)]);
    y.push_back(row[static_cast<std::size_t>(h_col)]);
  }
  return mean_trough_to_peak(t, y, w.start_s, stop, w.period_s);
}

void Run::write_summary(const std::string& status, const std::string& error) {
  Json j = Json::object();
  j.set("status", Json::string(status));
  if (!error.empty()) j.set("error", Json::string(error));
  j.set("case", Json::string(case_.file));
  j.set("case_name", Json::string(case_.run.name));
  j.set("case_hash", Json::string(case_.hash));
  j.set("schedule", Json::string(schedule_name(case_.run.schedule)));
  j.set("mode", Json::string(opt_.in_process ? "in-process" : "services"));
  j.set("t_end_s", Json::number(state_.time_s));
  if (!ended_by_.empty()) j.set("ended", Json::string(ended_by_));
  if (case_.run.depth_m > 0) {
    j.set("depth_m", Json::number(case_.run.depth_m));
    j.set("t_end_nd", Json::number(state_.time_s / case_.run.time_unit_s()));
  }
  j.set("macro_steps", Json::integer(static_cast<long long>(state_.macro_step)));
  j.set("ice_substeps", Json::integer(static_cast<long long>(state_.ice_substeps_total)));
  j.set("particles", Json::object()
                         .set("fluid", Json::integer(static_cast<long long>(state_.fluid.particles())))
                         .set("ice", Json::integer(state_.ice.ice().id_size())));
  // Particles thrown out of the tank and removed (fluid.escaped_particles: remove).
  if (peers_.fluid)
    j.set("escaped_particles", Json::integer(std::llround(scalar(state_.fluid.diagnostics(), "escaped_particles", 0.0))));
  const double wall = seconds_since(start_);
  double round_trip = 0, handler = handler_seconds_;
  for (Peer* p : {peers_.fluid, peers_.ice})
    if (p) {
      round_trip += p->round_trip_seconds();
      handler += p->handler_seconds();
    }
  const double bus_seconds = opt_.in_process ? 0.0 : std::max(0.0, round_trip - handler);
  const double fluid_step = peers_.fluid ? peers_.fluid->handler_seconds() - fluid_handler_at_loop_ : 0.0;
  const double ice_step = peers_.ice ? peers_.ice->handler_seconds() - ice_handler_at_loop_ : 0.0;
  j.set("wall_seconds", Json::number(wall));
  j.set("bus_seconds", Json::number(bus_seconds));
  j.set("loop_seconds", Json::number(loop_seconds_));
  j.set("step_seconds", Json::object().set("fluid", Json::number(fluid_step)).set("ice", Json::number(ice_step)));
  j.set("pieces", Json::integer(peers_.ice ? static_cast<long>(breakup_.pieces_across()) : 0));
  j.set("fragments", Json::integer(peers_.ice ? state_.ice.pieces() : 0));
  Json events = Json::array();
  for (const auto& e : breakup_.events())
    events.push(Json::object().set("t_s", Json::number(e.t_s)).set("x_m", Json::number(e.x_m)).set("along_m", Json::number(e.along_m)));
  j.set("fracture_events", std::move(events));
  const double fl = breakup_.fracture_length_m();
  j.set("fracture_length_m", fl >= 0 ? Json::number(fl) : Json::number(NAN));
  j.set("fracture_length_over_D",
        fl >= 0 && case_.run.depth_m > 0 ? Json::number(fl / case_.run.depth_m) : Json::number(NAN));
  Json lengths = Json::array();
  std::vector<PieceExtent> across;
  for (const auto& p : breakup_.pieces())
    if (p.across) across.push_back(p);
  std::sort(across.begin(), across.end(),
            [](const PieceExtent& a, const PieceExtent& b) { return a.along_min < b.along_min; });
  for (const auto& p : across) lengths.push(Json::number(breakup_.length_along(p)));
  j.set("piece_lengths_m", std::move(lengths));
  j.set("floe_length_m", Json::number(peers_.ice ? breakup_.floe_length_m() : NAN));  // NaN: null
  j.set("max_plastic_strain", Json::number(peers_.ice ? state_.ice.max_plastic_strain() : 0.0));
  j.set("max_plastic_strain_away_from_ends", Json::number(peers_.ice ? max_plastic_strain_away_from_ends() : 0.0));
  // The paper measures the fracture length to the breaking point, where the accumulated plastic
  // strain is large (past 0.1, Section 5.1.2); a crack there may not have separated the pieces.
  // A chip crushed at an end is not it; an ice service without the diagnostic away from the
  // ends is read by its floe-wide largest strain.
  double breaking = NAN;
  if (peers_.ice && max_plastic_strain_away_from_ends() >= floe::ice::kBreakingPlasticStrain) {
    const auto& d = state_.ice.diagnostics();
    breaking = scalar(d, "max_plastic_strain_away_from_ends_along_m", scalar(d, "max_plastic_strain_along_m", NAN));
  }
  j.set("breaking_point_along_m", Json::number(breaking));
  j.set("breaking_point_over_D",
        case_.run.depth_m > 0 ? Json::number(breaking / case_.run.depth_m) : Json::number(NAN));
  if (peers_.ice) write_cracks(j);
  if (peers_.ice && peers_.fluid) {
    const HeaveWindow window = heave_window();
    const double ym = heave_trough_to_peak(window);
    j.set("heave_trough_to_peak_m", Json::number(ym));
    j.set("heave_averaged_from_s", Json::number(window.start_s));
    if (case_.run.depth_m > 0) j.set("heave_trough_to_peak_over_D", Json::number(ym / case_.run.depth_m));
  }
  Json solvers = Json::object();
  for (const auto& [role, h] : hellos_)
    solvers.set(std::string(bus::role_name(role)),
                Json::object().set("name", Json::string(h.solver_name())).set("version", Json::string(h.solver_version())));
  j.set("solvers", std::move(solvers));
  j.set("protocol_version", Json::integer(bus::kProtocolVersion));
  j.set("floecoupler_version", Json::string(floe::build_version()));
  j.set("last_checkpoint", Json::string(last_checkpoint_));
  j.set("output_dir", Json::string(fs::absolute(out_).string()));
  write_file_atomically(out_ / "summary.json", j.dump());
}

// fracture_events.csv: one line per fracture event, written when it is found, so a run that is
// killed outright still has them (summary.json is written at the end).
void Run::write_fracture_events(const std::vector<FractureEvent>& events, bool fresh) const {
  if (events.empty() && !fresh) return;
  std::ofstream f(out_ / "fracture_events.csv", fresh ? std::ios::trunc : std::ios::app);
  if (fresh) f << "t_s,t_nd,x_m,along_m,along_over_D\n";
  const double depth = case_.run.depth_m, unit = case_.run.time_unit_s();
  char line[200];
  for (const auto& e : events) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g\n", e.t_s,
                  depth > 0 ? e.t_s / unit : NAN, e.x_m, e.along_m, depth > 0 ? e.along_m / depth : NAN);
    f << line;
  }
}

void Run::note_floe_lattice() const {
  if (!case_.has_ice) return;
  std::string note;
  try {
    const ice::IceConfig ic = ice_service::config_from_case(config::Section::parse_text(case_.text, case_.file));
    note = ice::floe_lattice_note(ic.floe, ic.dx);
  } catch (const config::CaseError&) {
    return;  // the ice solver reports its own section's errors; this is only a note
  }
  if (!note.empty()) std::cerr << "floecoupler: note: " << note << "\n";
}

// A child that died (kill -9, abort, out of memory) is reported while the coordinator waits for
// it, within 0.1 s, with its status and the last lines of its stderr; heartbeats stay for a
// hang and for services on other hosts. A command that exits 0 may have left its service
// running in the background (a launcher): only a failure counts.
void Run::watch_children() {
  if (!watch_children_) return;
  for (std::size_t k = 0; k < children_.size(); ++k)
    if (children_[k].exit_status() > 0) {
      watch_children_ = false;
      throw bus::PeerLost(child_roles_[k], std::chrono::milliseconds(0), death_report(child_roles_[k]));
    }
}

std::string Run::death_report(bus::Role role) {
  for (std::size_t k = 0; k < children_.size(); ++k) {
    if (child_roles_[k] != role) continue;
    const auto until = Clock::now() + std::chrono::milliseconds(300);
    while (children_[k].exit_status() < 0 && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const int status = children_[k].exit_status();
    if (status < 0) return "";
    const std::string tail = children_[k].last_stderr(5);
    return "the " + std::string(bus::role_name(role)) + " service (" + children_[k].describe() + ") died: " +
           ChildProcess::status_text(status) +
           (tail.empty() ? "; it wrote nothing to stderr" : "; its last stderr lines: " + tail);
  }
  return "";
}

void Run::stop_services(const std::string& reason) {
  watch_children_ = false;
  if (bus_) bus_->shutdown(reason, std::chrono::milliseconds(2000));
  for (auto& c : children_) c.stop(2000);
}

int Run::execute() {
  series_ = std::make_unique<TimeSeries>(out_ / "timeseries.csv", out_ / "timeseries.h5");
  std::optional<Failure> failure;
  bool stopped_early = false;
  int interrupted_by = 0;
  Progress progress(opt_.progress);
  const InterruptWatch interrupts;
  try {
    start_peers();
    if (!opt_.resume_dir.empty()) {
      resume_from(latest_checkpoint(out_));  // run_case made sure there is one
      write_file_atomically(out_ / "case.yaml", case_.text);  // with this resume's --set values
      collect_diagnostic_names();
      map_checkpoint_columns();
      if (peers_.ice) write_fracture_events(breakup_.events(), true);  // the checkpoint's; later ones are found again
    } else {
      note_floe_lattice();
      initialise_state(state_, peers_);
      check_t_end_reaches_a_step(case_.run, case_.file, choice_for(state_, peers_, case_.run).dt_fluid);
      if (peers_.ice) {
        breakup_.start(state_.ice, scalar(state_.ice.diagnostics(), "dx_m", 0.01));
        cracks_.start(crack_merge_distance(breakup_.dx()), breakup_.floe_length_m());
        cracks_.update(state_.ice, state_.time_s);
      }
      collect_diagnostic_names();
      series_->set_columns(make_columns());
      if (peers_.ice) write_fracture_events(breakup_.events(), true);
      record_row();
      snapshot();
      next_output_s_ = case_.run.output_interval_s;
    }
    auto schedule = make_schedule(case_.run.schedule, fs::absolute(out_ / "subiteration"));
    const std::uint64_t first_step = state_.macro_step;
    const double eps = 1e-12 * case_.run.t_end_s;
    const TimeInto loop_time(loop_seconds_);
    fluid_handler_at_loop_ = peers_.fluid ? peers_.fluid->handler_seconds() : 0.0;
    ice_handler_at_loop_ = peers_.ice ? peers_.ice->handler_seconds() : 0.0;
    while (state_.time_s < case_.run.t_end_s - eps) {
      schedule->advance(state_, peers_, case_.run);
      if (peers_.ice) {
        write_fracture_events(breakup_.update(state_.ice, state_.time_s), false);
        cracks_.update(state_.ice, state_.time_s);
      }
      record_row();
      if (state_.time_s >= next_output_s_ - eps) {
        snapshot();
        while (next_output_s_ <= state_.time_s + eps) next_output_s_ += case_.run.output_interval_s;
      }
      if (case_.run.checkpoint_every > 0 && state_.macro_step % static_cast<std::uint64_t>(case_.run.checkpoint_every) == 0)
        checkpoint();
      progress.update({state_.time_s, case_.run.t_end_s, state_.macro_step, state_.n, state_.fluid.particles(),
                       static_cast<std::uint64_t>(state_.ice.ice().id_size()), static_cast<std::uint32_t>(breakup_.pieces_across())});
      if (peers_.ice) {
        const BreakupSoFar so_far{breakup_.events().empty() ? NAN : breakup_.events().front().t_s,
                                  cracks_.first_through_t_s(), max_plastic_strain_away_from_ends()};
        ended_by_ = stop_rule_met(case_.run, state_.time_s, so_far);
        if (!ended_by_.empty()) break;
      }
      const bool step_limit =
          opt_.stop_after_steps > 0 && state_.macro_step - first_step >= static_cast<std::uint64_t>(opt_.stop_after_steps);
      interrupted_by = InterruptWatch::received();
      if (step_limit || interrupted_by) {
        if (latest_checkpoint(out_) != fs::absolute(checkpoint_folder(out_, state_.macro_step))) checkpoint();
        stopped_early = true;
        break;
      }
    }
    progress.finish();
    if (!stopped_early && last_snapshot_step_ != state_.macro_step) snapshot();  // the end is always in one
  } catch (const HandshakeInterrupted& e) {
    stop_services("coordinator interrupted");
    std::cerr << "floecoupler: interrupted by " << (e.signal == SIGINT ? "SIGINT" : "SIGTERM")
              << " while waiting for the services to connect; nothing was computed\n";
    return 128 + e.signal;
  } catch (const config::CaseError& e) {
    failure = Failure{exit_bad_input, e.what()};
  } catch (const bus::RemoteError& e) {
    const int code = e.code() == floe::v1::NUMERICAL_FAILURE ? exit_numerical_failure : exit_service_failed;
    failure = Failure{code, std::string(e.what()) + " " + where()};
  } catch (const bus::PeerLost& e) {
    // A disconnect seen on the bus is most often a child that died: say how, if it did.
    const std::string death = death_report(e.role());
    failure = Failure{exit_service_failed, std::string(bus::role_name(e.role())) + " service lost " + where() + ": " +
                                               (death.empty() ? std::string(e.what()) : death)};
  } catch (const bus::BusError& e) {
    failure = Failure{exit_service_failed, std::string(e.what()) + " " + where()};
  } catch (const std::exception& e) {
    failure = Failure{exit_service_failed, std::string(e.what()) + " " + where()};
  }
  progress.finish();
  if (failure && !opt_.resume_dir.empty() && !resumed_) {
    // Nothing of the folder was touched yet: keep its summary, time series and case as they were.
    stop_services("coordinator stopping after a failure");
    std::cerr << "floecoupler: " << failure->message << "; " << fs::absolute(out_).string()
              << " is as it was (latest checkpoint: " << latest_checkpoint(out_).string() << ")\n";
    return failure->code;
  }
  try {
    series_->write_hdf5();
  } catch (const std::exception& e) {
    std::cerr << "floecoupler: " << e.what() << "\n";
  }
  if (failure) {
    const std::string msg = failure->message + "; last checkpoint: " + last_checkpoint_;
    write_summary("failed", msg);
    stop_services("coordinator stopping after a failure");
    std::cerr << "floecoupler: " << msg << "\n";
    std::cerr << "floecoupler: outputs kept in " << fs::absolute(out_).string() << "\n";
    if (opt_.plots && state_.macro_step > 0) make_plots(out_);  // what led up to the failure
    return failure->code;
  }
  if (interrupted_by) {
    const std::string why = std::string(interrupted_by == SIGINT ? "SIGINT" : "SIGTERM") + " " + where() +
                            "; checkpoint written: " + last_checkpoint_;
    write_summary("interrupted", why);
    stop_services("coordinator interrupted");
    std::cerr << "floecoupler: interrupted by " << why << "\n";
    std::cerr << "floecoupler: continue with: floecoupler run --resume " << fs::absolute(out_).string() << "\n";
    return 128 + interrupted_by;
  }
  write_summary(stopped_early ? "stopped" : "completed", "");
  stop_services("run completed");
  if (opt_.plots) make_plots(out_);
  if (!opt_.quiet_summary) {
    std::cout << "floecoupler: " << (stopped_early ? "stopped" : "completed") << " " << case_.run.name << ": t = "
              << state_.time_s << " s in " << state_.macro_step << " macro steps, " << seconds_since(start_)
              << " s wall" << (ended_by_.empty() ? "" : " (ended by " + ended_by_.substr(0, ended_by_.find(' ')) + ")")
              << "\n";
    if (peers_.ice) {
      std::cout << "  pieces: " << breakup_.pieces_across();
      if (const long chips = static_cast<long>(state_.ice.pieces()) - static_cast<long>(breakup_.pieces_across()); chips > 0)
        std::cout << " (and " << chips << " chip" << (chips > 1 ? "s" : "") << ")";
      const double fl = breakup_.fracture_length_m();
      if (fl >= 0) {
        std::cout << ", fracture length " << fl << " m";
        if (case_.run.depth_m > 0) std::cout << " (" << fl / case_.run.depth_m << " D)";
      }
      std::cout << ", max plastic strain " << state_.ice.max_plastic_strain() << "\n";
      print_cracks();
    }
    const fs::path abs = fs::absolute(out_);
    std::cout << "  outputs: " << abs.string() << " (summary.json, timeseries.csv/.h5"
              << (opt_.plots ? ", plots/" : "") << ")\n";
    // Only the files that exist: a swapped-in solver may write no XDMF series.
    std::string views;
    for (const char* f : {"fluid.xdmf", "ice.xdmf"})
      if (fs::exists(abs / f)) views += " " + (abs / f).string();
    if (!views.empty()) std::cout << "  ParaView: paraview" << views << "\n";
    if (stopped_early) std::cout << "  continue with: floecoupler run --resume " << abs.string() << "\n";
  }
  return exit_done;
}

}  // namespace

int run_case(const RunOptions& opt) {
  std::optional<FolderLock> lock;  // held until the run has ended
  RunFolder folder;
  try {
    folder = prepare_run_folder(opt, lock);
  } catch (const config::CaseError& e) {
    std::cerr << "floecoupler: " << e.what() << "\n";
    return exit_bad_input;
  }
  Run run(opt, std::move(folder.c), folder.out);
  return run.execute();
}

}  // namespace floe::coordinator
