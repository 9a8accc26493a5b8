#pragma once
// What a trace (`floecoupler run --record`) holds of one service: its Hello, the Accept it got
// and every request and reply, in order, for a replay to send again and compare.
#include <cstdint>
#include <string>
#include <vector>

#include "floe/bus/common.hpp"
#include "floe/v1/floe.pb.h"

namespace floe::coordinator {

// One recorded exchange with the service of one role: the request the coordinator sent and
// the reply it got (has_reply false when the trace ends before it).
struct RecordedExchange {
  floe::v1::Envelope request;
  floe::v1::Envelope reply;
  bool has_reply = false;
  std::int64_t request_wall_ns = 0;  // when the coordinator sent / received them
  std::int64_t reply_wall_ns = 0;
};

struct RecordedSession {
  bus::Role role = floe::v1::ROLE_UNSPECIFIED;
  floe::v1::Hello hello;    // the recorded service's Hello
  floe::v1::Accept accept;  // the Accept it got: run id, case text, heartbeat and timeout
  std::vector<RecordedExchange> exchanges;  // in order; heartbeats and handshake excluded
  std::uint64_t records = 0;                // complete records in the trace
  bool clean = true;                        // false: the trace is cut or corrupt ...
  std::string stop_message;                 // ... and this says where
};

// Reads the exchanges with the service of `role`. Throws std::runtime_error (bad input)
// when the trace cannot be read or has no accepted service of that role.
RecordedSession read_session(const std::string& trace_path, bus::Role role);

}  // namespace floe::coordinator
