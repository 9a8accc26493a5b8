#include "floe/coordinator/recorded_session.hpp"

#include <memory>
#include <stdexcept>

#include "floe/bus/trace.hpp"

namespace floe::coordinator {

namespace v1 = floe::v1;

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

}  // namespace floe::coordinator
