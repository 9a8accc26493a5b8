// `floecoupler replay` and the driver shared with `floecoupler serve` (replay.hpp, docs/replay.md).
#include "floe/coordinator/replay.hpp"
#include "floe/coordinator/handshake.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>
#include <zmq.hpp>

#include "floe/bus/coordinator_bus.hpp"
#include "floe/bus/trace.hpp"
#include "floe/config/section.hpp"
#include "floe/coordinator/case_file.hpp"
#include "floe/coordinator/launcher.hpp"
#include "floe/coordinator/run.hpp"

namespace floe::coordinator {

namespace fs = std::filesystem;
namespace pb = google::protobuf;
namespace v1 = floe::v1;
using Clock = std::chrono::steady_clock;

// ---- comparison --------------------------------------------------------------------------

namespace {

std::string fmt_double(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

class Comparer {
 public:
  Comparer(double tolerance, const std::vector<std::string>& ignore, Comparison& out)
      : tol_(tolerance), ignore_(ignore), out_(out) {}

  void message(const pb::Message& a, const pb::Message& b, const std::string& path, const std::string& key) {
    const pb::Descriptor* d = a.GetDescriptor();
    const pb::Reflection* ra = a.GetReflection();
    const pb::Reflection* rb = b.GetReflection();
    for (int k = 0; k < d->field_count(); ++k) {
      const pb::FieldDescriptor* f = d->field(k);
      const std::string fpath = path.empty() ? f->name() : path + "." + f->name();
      const std::string fkey = key.empty() ? f->name() : key + "." + f->name();
      if (std::find(ignore_.begin(), ignore_.end(), fkey) != ignore_.end()) continue;
      if (f->is_repeated()) {
        repeated(a, b, f, fpath, fkey);
        continue;
      }
      if (f->containing_oneof()) {
        const bool ha = ra->HasField(a, f), hb = rb->HasField(b, f);
        if (!ha && !hb) continue;
        if (ha != hb) {
          difference(fkey, fpath, ha ? "set" : "not set", hb ? "set" : "not set", 0.0, 0.0);
          continue;
        }
      }
      if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
        message(ra->GetMessage(a, f), rb->GetMessage(b, f), fpath, fkey);
        continue;
      }
      single(a, b, f, -1, fpath, fkey, 0.0);
    }
  }

 private:
  static bool is_wall_scalar(const pb::Message& m) {
    if (m.GetDescriptor() != v1::Scalar::descriptor()) return false;
    return ends_with(static_cast<const v1::Scalar&>(m).name(), "_wall_s");
  }

  void repeated(const pb::Message& a, const pb::Message& b, const pb::FieldDescriptor* f, const std::string& fpath,
                const std::string& fkey) {
    const pb::Reflection* ra = a.GetReflection();
    const pb::Reflection* rb = b.GetReflection();
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      // Elements aligned by position after dropping the wall-clock Scalars; Scalars are
      // named by their name in the path.
      std::vector<int> ia, ib;
      for (int i = 0; i < ra->FieldSize(a, f); ++i)
        if (!is_wall_scalar(ra->GetRepeatedMessage(a, f, i))) ia.push_back(i);
      for (int i = 0; i < rb->FieldSize(b, f); ++i)
        if (!is_wall_scalar(rb->GetRepeatedMessage(b, f, i))) ib.push_back(i);
      if (ia.size() != ib.size())
        difference(fkey + ".size", fpath + ".size", std::to_string(ia.size()), std::to_string(ib.size()), 0, 0);
      const std::size_t n = std::min(ia.size(), ib.size());
      for (std::size_t i = 0; i < n; ++i) {
        const pb::Message& ea = ra->GetRepeatedMessage(a, f, ia[i]);
        const pb::Message& eb = rb->GetRepeatedMessage(b, f, ib[i]);
        std::string label = std::to_string(i);
        if (ea.GetDescriptor() == v1::Scalar::descriptor()) label = static_cast<const v1::Scalar&>(ea).name();
        message(ea, eb, fpath + "[" + label + "]", fkey + "[" + label + "]");
      }
      return;
    }
    const int na = ra->FieldSize(a, f), nb = rb->FieldSize(b, f);
    if (na != nb) difference(fkey + ".size", fpath + ".size", std::to_string(na), std::to_string(nb), 0, 0);
    double scale = 0.0;
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_DOUBLE)
      for (int i = 0; i < na; ++i) scale = std::max(scale, std::fabs(ra->GetRepeatedDouble(a, f, i)));
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_FLOAT)
      for (int i = 0; i < na; ++i) scale = std::max(scale, std::fabs(double(ra->GetRepeatedFloat(a, f, i))));
    const int n = std::min(na, nb);
    for (int i = 0; i < n; ++i) single(a, b, f, i, fpath + "[" + std::to_string(i) + "]", fkey, scale);
  }

  void real(double x, double y, const std::string& key, const std::string& path, double scale) {
    const double abs = std::fabs(x - y);
    const double ref = std::max({std::fabs(x), std::fabs(y), scale});
    const double rel = ref > 0 ? abs / ref : (abs > 0 ? INFINITY : 0.0);
    bool same;
    if (tol_ > 0) same = abs <= tol_ * ref || (std::isnan(x) && std::isnan(y));
    else same = std::memcmp(&x, &y, sizeof x) == 0;
    if (!same) {
      if (std::isnan(abs)) {  // NaN on one side (or both, bit patterns apart): no |diff| to report
        difference(key, path, fmt_double(x), fmt_double(y), 0.0, 0.0);
        out_.fields[key].nan += 1;
      } else {
        difference(key, path, fmt_double(x), fmt_double(y), abs, rel, true);
      }
    } else if (abs > 0 || rel > 0) {
      // Within tolerance, but still tracked as the largest difference of that field.
      FieldDifference& d = out_.fields[key];
      d.max_abs = std::max(d.max_abs, abs);
      d.max_rel = std::max(d.max_rel, rel);
    }
  }

  void single(const pb::Message& a, const pb::Message& b, const pb::FieldDescriptor* f, int index,
              const std::string& path, const std::string& key, double scale) {
    const pb::Reflection* ra = a.GetReflection();
    const pb::Reflection* rb = b.GetReflection();
    const bool rep = index >= 0;
    using F = pb::FieldDescriptor;
    switch (f->cpp_type()) {
      case F::CPPTYPE_DOUBLE:
        real(rep ? ra->GetRepeatedDouble(a, f, index) : ra->GetDouble(a, f),
             rep ? rb->GetRepeatedDouble(b, f, index) : rb->GetDouble(b, f), key, path, scale);
        return;
      case F::CPPTYPE_FLOAT:
        real(rep ? ra->GetRepeatedFloat(a, f, index) : ra->GetFloat(a, f),
             rep ? rb->GetRepeatedFloat(b, f, index) : rb->GetFloat(b, f), key, path, scale);
        return;
      case F::CPPTYPE_INT32:
      case F::CPPTYPE_INT64: {
        const std::int64_t x = f->cpp_type() == F::CPPTYPE_INT32
                                   ? (rep ? ra->GetRepeatedInt32(a, f, index) : ra->GetInt32(a, f))
                                   : (rep ? ra->GetRepeatedInt64(a, f, index) : ra->GetInt64(a, f));
        const std::int64_t y = f->cpp_type() == F::CPPTYPE_INT32
                                   ? (rep ? rb->GetRepeatedInt32(b, f, index) : rb->GetInt32(b, f))
                                   : (rep ? rb->GetRepeatedInt64(b, f, index) : rb->GetInt64(b, f));
        if (x != y) integer(key, path, std::to_string(x), std::to_string(y), double(x) - double(y), double(x));
        return;
      }
      case F::CPPTYPE_UINT32:
      case F::CPPTYPE_UINT64: {
        const std::uint64_t x = f->cpp_type() == F::CPPTYPE_UINT32
                                    ? (rep ? ra->GetRepeatedUInt32(a, f, index) : ra->GetUInt32(a, f))
                                    : (rep ? ra->GetRepeatedUInt64(a, f, index) : ra->GetUInt64(a, f));
        const std::uint64_t y = f->cpp_type() == F::CPPTYPE_UINT32
                                    ? (rep ? rb->GetRepeatedUInt32(b, f, index) : rb->GetUInt32(b, f))
                                    : (rep ? rb->GetRepeatedUInt64(b, f, index) : rb->GetUInt64(b, f));
        if (x != y) integer(key, path, std::to_string(x), std::to_string(y), double(x) - double(y), double(x));
        return;
      }
      case F::CPPTYPE_BOOL: {
        const bool x = rep ? ra->GetRepeatedBool(a, f, index) : ra->GetBool(a, f);
        const bool y = rep ? rb->GetRepeatedBool(b, f, index) : rb->GetBool(b, f);
        if (x != y) difference(key, path, x ? "true" : "false", y ? "true" : "false", 1, 1);
        return;
      }
      case F::CPPTYPE_ENUM: {
        const int x = rep ? ra->GetRepeatedEnumValue(a, f, index) : ra->GetEnumValue(a, f);
        const int y = rep ? rb->GetRepeatedEnumValue(b, f, index) : rb->GetEnumValue(b, f);
        auto name = [&](int v) {
          const pb::EnumValueDescriptor* e = f->enum_type()->FindValueByNumber(v);
          return e ? e->name() : std::to_string(v);
        };
        if (x != y) difference(key, path, name(x), name(y), 1, 1);
        return;
      }
      case F::CPPTYPE_STRING: {
        const std::string x = rep ? ra->GetRepeatedString(a, f, index) : ra->GetString(a, f);
        const std::string y = rep ? rb->GetRepeatedString(b, f, index) : rb->GetString(b, f);
        if (x != y) difference(key, path, "\"" + x + "\"", "\"" + y + "\"", 1, 1);
        return;
      }
      case F::CPPTYPE_MESSAGE: return;  // handled by the callers
    }
  }

  void integer(const std::string& key, const std::string& path, const std::string& x, const std::string& y,
               double diff, double ref) {
    const double abs = std::fabs(diff);
    difference(key, path, x, y, abs, ref != 0 ? abs / std::fabs(ref) : 0.0, true);
  }

  void difference(const std::string& key, const std::string& path, const std::string& x, const std::string& y,
                  double abs, double rel, bool numeric = false) {
    FieldDifference& d = out_.fields[key];
    d.differing += 1;
    d.numeric = d.numeric || numeric;
    d.max_abs = std::max(d.max_abs, abs);
    d.max_rel = std::max(d.max_rel, rel);
    if (!out_.first.found) {
      out_.first.found = true;
      out_.first.field = path;
      out_.first.recorded = x;
      out_.first.replayed = y;
    }
  }

  double tol_;
  const std::vector<std::string>& ignore_;
  Comparison& out_;
};

}  // namespace

void compare_messages(const pb::Message& recorded, const pb::Message& replayed, double tolerance,
                      const std::vector<std::string>& ignore, Comparison& result) {
  if (recorded.GetDescriptor() != replayed.GetDescriptor())
    throw std::invalid_argument("compare_messages: " + recorded.GetTypeName() + " vs " + replayed.GetTypeName());
  Comparer(tolerance, ignore, result).message(recorded, replayed, "", "");
}

// ---- trace -------------------------------------------------------------------------------

RecordedSession read_session(const std::string& trace_path, bus::Role role) {
  RecordedSession s;
  s.role = role;
  std::unique_ptr<bus::TraceReader> reader;
  try {
    reader = std::make_unique<bus::TraceReader>(trace_path);
  } catch (const bus::BusError& e) {
    throw std::runtime_error(e.what());
  }
  bus::TraceRecord rec;
  bool accepted = false;
  std::size_t pending = 0;  // first exchange without a reply
  while (reader->next(rec)) {
    if (rec.peer != role) continue;
    v1::Envelope e;
    if (!e.ParseFromString(rec.frame)) continue;  // a frame that failed to parse: not replayable
    if (rec.direction == bus::Direction::in) {
      switch (e.body_case()) {
        case v1::Envelope::kHello:
          if (!accepted) s.hello = e.hello();
          break;
        case v1::Envelope::kHeartbeat:
        case v1::Envelope::kShutdownAck:
        case v1::Envelope::BODY_NOT_SET: break;
        default:
          if (!accepted || pending >= s.exchanges.size()) break;  // unsolicited
          s.exchanges[pending].reply = std::move(e);
          s.exchanges[pending].has_reply = true;
          s.exchanges[pending].reply_wall_ns = rec.wall_time_ns;
          ++pending;
      }
    } else {
      switch (e.body_case()) {
        case v1::Envelope::kAccept:
          if (!accepted) {
            s.accept = e.accept();
            accepted = true;
          }
          break;
        case v1::Envelope::kHeartbeat:
        case v1::Envelope::kRefuse:
        case v1::Envelope::kShutdown:
        case v1::Envelope::kError:
        case v1::Envelope::BODY_NOT_SET: break;
        default:
          if (!accepted) break;
          RecordedExchange x;
          x.request = std::move(e);
          x.request_wall_ns = rec.wall_time_ns;
          s.exchanges.push_back(std::move(x));
      }
    }
  }
  s.records = reader->complete_records();
  s.clean = reader->clean();
  s.stop_message = reader->stop_message();
  if (reader->corrupt())
    throw std::runtime_error(trace_path + ": " + s.stop_message +
                             "; expected an intact trace (one cut short by a run that died replays up to its cut, "
                             "a damaged one does not)");
  if (!accepted)
    throw std::runtime_error(trace_path + ": no accepted " + std::string(bus::role_name(role)) +
                             " service in this trace (" + std::to_string(s.records) +
                             " records); expected a trace written by `floecoupler run CASE --record TRACE` of a case "
                             "with that solver");
  return s;
}

// ---- driver ------------------------------------------------------------------------------

namespace {

std::string step_text(const v1::Envelope& e) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "macro step %llu (t = %.9g s)",
                static_cast<unsigned long long>(e.header().macro_step()), e.header().sim_time());
  return buf;
}

std::string apply_overrides(const std::string& text, const std::vector<std::string>& overrides) {
  if (overrides.empty()) return text;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw config::CaseError(std::string("recorded case text is not readable YAML: ") + e.what());
  }
  for (const auto& o : overrides) config::apply_override(root, o);
  YAML::Emitter em;
  em << root;
  return std::string(em.c_str()) + "\n";
}

// Snapshot and checkpoint requests carry the original run's paths: writes go to a scratch
// folder instead, restores of a checkpoint written during this replay follow it there.
class PathRedirect {
 public:
  explicit PathRedirect(fs::path scratch) : scratch_(std::move(scratch)) {}
  const fs::path& folder() const { return scratch_; }
  int snapshots = 0, saves = 0, restores = 0;

  void apply(v1::Envelope& e) {
    if (e.has_snapshot_request()) {
      const fs::path out = scratch_ / "snapshots_out";
      fs::create_directories(out);
      e.mutable_snapshot_request()->set_out_dir(out.string());
      ++snapshots;
    } else if (e.has_checkpoint_save()) {
      const fs::path original = e.checkpoint_save().path();
      const fs::path target = scratch_ / "checkpoint" / original.parent_path().filename() / original.filename();
      fs::create_directories(target.parent_path());
      saved_[original.string()] = target.string();
      e.mutable_checkpoint_save()->set_path(target.string());
      ++saves;
    } else if (e.has_checkpoint_restore()) {
      auto it = saved_.find(e.checkpoint_restore().path());
      if (it != saved_.end()) e.mutable_checkpoint_restore()->set_path(it->second);
      ++restores;
    }
  }

 private:
  fs::path scratch_;
  std::map<std::string, std::string> saved_;
};

}  // namespace

int drive_session(const ReplayOptions& opt, const ReplayDriverSetup& setup, std::ostream& out, std::ostream& err) {
  const std::string me = "floecoupler " + setup.command_name;
  const std::string role = std::string(bus::role_name(opt.role));

  // 1. The recording and the case it carries.
  RecordedSession session;
  Case recorded_case;
  std::string case_text;
  try {
    session = read_session(opt.trace, opt.role);
    case_text = apply_overrides(session.accept.case_yaml(), opt.overrides);
    recorded_case = load_case_text(case_text, opt.trace + " (recorded case)");
  } catch (const config::CaseError& e) {
    err << me << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    err << me << ": " << e.what() << "\n";
    return exit_bad_input;
  }
  std::size_t replayable = 0;
  for (const auto& x : session.exchanges)
    if (x.has_reply) ++replayable;
  if (replayable == 0) {
    err << me << ": " << opt.trace << ": the trace holds no complete " << role
        << " request/reply pair to replay (" << session.records << " records"
        << (session.clean ? "" : "; " + session.stop_message) << ")\n";
    return exit_bad_input;
  }
  out << me << ": " << opt.trace << ": " << replayable << " recorded " << role << " exchanges ("
      << step_text(session.exchanges.front().request) << " to "
      << step_text(session.exchanges[replayable - 1].request) << "), case '" << recorded_case.run.name
      << "', recorded solver " << session.hello.solver_name() << " " << session.hello.solver_version() << "\n";
  if (!opt.overrides.empty()) out << me << ": case changed by " << opt.overrides.size() << " --set before the handshake\n";
  if (!session.clean)
    out << me << ": the trace is cut: " << session.stop_message << "; replaying up to the last complete record\n";

  // 2. A coordinator bus, the service, the handshake.
  bus::BusOptions bo;
  bo.heartbeat_ms = session.accept.heartbeat_ms() ? session.accept.heartbeat_ms() : 500;
  bo.timeout_ms = opt.timeout_ms ? opt.timeout_ms : (session.accept.timeout_ms() ? session.accept.timeout_ms() : 5000);
  if (bo.timeout_ms < 2 * bo.heartbeat_ms) bo.timeout_ms = 2 * bo.heartbeat_ms;
  // Replay's private ipc socket file goes when we do, whatever the outcome.
  struct RemoveSocket {
    std::string path;
    ~RemoveSocket() {
      std::error_code ignored;
      if (!path.empty()) fs::remove(path, ignored);
    }
  } remove_socket{!setup.launch_argv.empty() && opt.endpoint.rfind("ipc://", 0) == 0 ? opt.endpoint.substr(6) : ""};
  zmq::context_t context(1);
  std::unique_ptr<bus::CoordinatorBus> link;
  try {
    link = std::make_unique<bus::CoordinatorBus>(context, opt.endpoint, bo);
  } catch (const bus::BusError& e) {
    err << me << ": " << e.what() << "\n";
    return setup.launch_argv.empty() ? exit_bad_input : exit_service_failed;
  }
  std::optional<ChildProcess> child;
  if (!setup.launch_argv.empty()) {
    std::vector<std::string> argv = setup.launch_argv;
    const std::string& recorded = session.hello.solver_name();
    if (const auto slash = recorded.find('/'); setup.recorded_model && slash != std::string::npos)
      argv.insert(argv.end(), {"--model", recorded.substr(slash + 1)});
    argv.push_back("--connect");
    argv.push_back(link->endpoint());
    try {
      child.emplace(argv);
    } catch (const std::exception& e) {
      err << me << ": cannot start the " << role << " service: " << e.what() << "\n";
      return exit_service_failed;
    }
    out << me << ": started " << child->describe() << "\n";
  } else {
    out << me << ": waiting up to " << opt.wait_for_service_s << " s for the live " << role << " service at "
        << link->endpoint() << "; start it with e.g.\n  " << role << "_service --connect " << link->endpoint()
        << "\n"
        << std::flush;
  }
  std::map<bus::Role, v1::Hello> hellos;
  const auto deadline = Clock::now() + std::chrono::seconds(opt.wait_for_service_s);
  struct ServiceEnded {};
  auto service_ended = [&] {
    err << me << ": the " << role << " service (" << child->describe() << ") exited with status "
        << child->exit_status() << " before it was accepted; see its message above\n";
    return exit_service_failed;
  };
  try {
    hellos = accept_in_slices(*link, {opt.role}, case_hash(case_text), case_text, session.accept.run_id(), deadline,
                              [&] {
                                if (child && !child->running()) throw ServiceEnded{};
                              });
  } catch (const ServiceEnded&) {
    return service_ended();
  } catch (const bus::Timeout&) {
    if (child && !child->running()) return service_ended();
    err << me << ": no " << role << " service connected to " << link->endpoint() << " within "
        << opt.wait_for_service_s << " s; start it with --connect " << link->endpoint() << "\n";
    return exit_service_failed;
  } catch (const bus::BusError& e) {
    err << me << ": handshake failed: " << e.what() << "\n";
    return exit_service_failed;
  }
  const v1::Hello& hello = hellos.at(opt.role);
  out << me << ": " << role << " service " << hello.solver_name() << " " << hello.solver_version()
      << " accepted\n";
  if (hello.solver_name() != session.hello.solver_name())
    out << me << ": note: the trace was recorded with " << session.hello.solver_name()
        << "; a difference may be the other solver's, not a change of the same one\n";

  // 3. The recorded requests, in order; every reply compared with the recorded one.
  std::error_code ec;
  const fs::path scratch =
      fs::temp_directory_path() / ("floecoupler-" + setup.command_name + "-" + std::to_string(getpid()));
  fs::create_directories(scratch, ec);
  PathRedirect redirect(scratch);
  const std::vector<std::string> ignore = {"header.seq", "snapshot_reply.path", "checkpoint_saved.path",
                                           "error.message"};
  Comparison total;
  std::size_t first_bad = 0, exchanges_differing = 0, done = 0;
  std::string first_what, first_step;
  const auto reply_timeout = std::chrono::milliseconds(recorded_case.run.reply_timeout_ms);
  const auto t_replay = Clock::now();
  int code = exit_done;
  std::string failure;
  for (std::size_t k = 0; k < session.exchanges.size(); ++k) {
    const RecordedExchange& x = session.exchanges[k];
    if (!x.has_reply) break;
    v1::Envelope request = x.request;
    redirect.apply(request);
    v1::Envelope reply;
    try {
      reply = link->request(opt.role, request, reply_timeout);
    } catch (const bus::RemoteError& e) {
      reply.Clear();
      *reply.mutable_header() = request.header();
      reply.mutable_error()->set_code(e.code());
      reply.mutable_error()->set_message(e.what());
    } catch (const bus::BusError& e) {
      failure = "the " + role + " service failed at " + step_text(x.request) + " (" +
                std::string(bus::body_name(x.request)) + "): " + e.what();
      code = exit_service_failed;
      break;
    }
    ++done;
    Comparison c;
    compare_messages(x.reply, reply, opt.tolerance, ignore, c);
    for (const auto& [field, d] : c.fields) {
      FieldDifference& t = total.fields[field];
      t.differing += d.differing;
      t.max_abs = std::max(t.max_abs, d.max_abs);
      t.max_rel = std::max(t.max_rel, d.max_rel);
      t.numeric = t.numeric || d.numeric;
      t.nan += d.nan;
    }
    if (c.equal()) continue;
    ++exchanges_differing;
    if (!total.first.found) {
      total.first = c.first;
      first_bad = k;
      first_step = step_text(x.request);
      first_what = std::string(bus::body_name(x.request)) + " -> " + std::string(bus::body_name(x.reply));
      if (reply.has_error())
        first_what += " (the service answered Error " + v1::ErrorCode_Name(reply.error().code()) + ": " +
                      reply.error().message() + ")";
    }
    if (opt.stop_at_first) break;
  }
  const double replay_s = std::chrono::duration<double>(Clock::now() - t_replay).count();

  // 4. Stop the service, report.
  std::string reason = "replay finished";
  if (code == exit_done && total.first.found) {
    code = exit_replay_mismatch;
    reason = me + " stopped: the " + role + " reply at " + first_step + " differs from the recording in " +
             total.first.field + " (recorded " + total.first.recorded + ", live " + total.first.replayed + ")";
  }
  if (code == exit_service_failed) reason = me + " stopped: " + failure;
  link->shutdown(reason, std::chrono::milliseconds(2000));
  link.reset();
  if (child) child->stop(2000);

  if (redirect.snapshots + redirect.saves + redirect.restores > 0) {
    out << me << ": " << redirect.snapshots << " snapshot and " << redirect.saves
        << " checkpoint requests were redirected from the original run's folder to " << scratch.string()
        << (opt.keep_scratch ? "" : " (removed afterwards)") << "; their reply paths are not compared";
    if (redirect.restores) out << "; " << redirect.restores << " checkpoint restores read the recorded paths";
    out << "\n";
  }
  if (!opt.keep_scratch) fs::remove_all(scratch, ec);

  const RecordedExchange& last = session.exchanges[done > 0 ? done - 1 : 0];
  const double recorded_s =
      done > 0 ? 1e-9 * double(last.reply_wall_ns - session.exchanges.front().request_wall_ns) : 0.0;
  char timing[200];
  std::snprintf(timing, sizeof timing, "%.3f s (recorded run: %.3f s for the same exchanges, %.1fx)", replay_s,
                recorded_s, replay_s > 0 ? recorded_s / replay_s : 0.0);

  if (code == exit_service_failed) {
    err << me << ": " << failure << "; " << done << " of " << replayable << " exchanges replayed\n";
    return code;
  }
  if (replayable < session.exchanges.size() || !session.clean) {
    out << me << ": the trace stops after " << step_text(session.exchanges[replayable - 1].request)
        << ": replayed " << replayable << " complete exchanges"
        << (replayable < session.exchanges.size()
                ? "; the " + std::string(bus::body_name(session.exchanges[replayable].request)) + " of " +
                      step_text(session.exchanges[replayable].request) + " has no recorded reply and was not sent"
                : std::string())
        << (session.clean ? "" : " (" + session.stop_message + ")") << "\n";
  }
  const std::string tol = opt.tolerance > 0 ? "within relative tolerance " + fmt_double(opt.tolerance) : "bit-identical";
  if (code == exit_done) {
    out << me << ": MATCH: all " << done << " " << role << " replies " << tol << " to the recording (wall-clock "
        << "diagnostics *_wall_s ignored) in " << timing << "\n";
    if (!total.fields.empty()) {
      out << "  largest differences within the tolerance:\n";
      for (const auto& [field, d] : total.fields)
        out << "    " << field << ": max |diff| " << fmt_double(d.max_abs) << ", max rel " << fmt_double(d.max_rel)
            << "\n";
    }
    return code;
  }
  out << me << ": MISMATCH: first difference at " << first_step << ", exchange " << first_bad + 1 << " of "
      << replayable << " (" << first_what << ")\n"
      << "  field " << total.first.field << ": recorded " << total.first.recorded << ", replayed "
      << total.first.replayed << "\n";
  out << "  " << exchanges_differing << " of " << done << " replies differ (" << tol << " required); "
      << "largest difference per field:\n";
  for (const auto& [field, d] : total.fields) {
    if (d.differing == 0) continue;
    out << "    " << field << ": " << d.differing << " values differ";
    if (d.numeric) out << ", max |diff| " << fmt_double(d.max_abs) << ", max rel " << fmt_double(d.max_rel);
    if (d.nan > 0) out << ", " << d.nan << " of them NaN on one side";
    if (!d.numeric && d.nan == 0) out << " (presence, size, flag or text)";
    out << "\n";
  }
  out << "  replay took " << timing << "\n";
  err << reason << "\n";
  return code;
}

int replay_trace(const ReplayOptions& opt, std::ostream& out, std::ostream& err) {
  ReplayOptions o = opt;
  ReplayDriverSetup setup;
  setup.command_name = "replay";
  setup.launch_argv = o.service_command;
  // A bare name (`--service "ice_service --model rigid"`) finds the one next to us: ChildProcess
  // puts this program's folder first on the service's PATH.
  if (setup.launch_argv.empty()) {
    setup.launch_argv.push_back(find_service_executable(o.role == v1::FLUID ? "fluid_service" : "ice_service"));
    setup.recorded_model = true;
  }
  if (o.endpoint.empty())
    o.endpoint = "ipc:///tmp/floecoupler-replay-" + std::to_string(getpid()) + ".sock";
  return drive_session(o, setup, out, err);
}

}  // namespace floe::coordinator
