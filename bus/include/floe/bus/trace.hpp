#pragma once
// Trace files: the frames that crossed the coordinator, in order, as the bytes that crossed.
//
// File   = "FLOETRC1" (8 bytes), then records.
// Record = u32 magic 0x52544C46 ("FLTR" little-endian), u32 length of the rest after the
//          CRC, u32 CRC-32 (zlib) of that rest, then the rest: RecordHeader (32 bytes:
//          u64 seq, u8 direction, u8 peer role, u16 0, f64 sim_time, i64 wall_time_ns since
//          the Unix epoch) followed by the raw frame bytes. All little-endian.
// Each record is written with one write(2) call and no user-space buffering, so a killed
// run leaves a file readable up to its last complete record.

#include <cstdint>
#include <cstdio>
#include <iosfwd>
#include <string>
#include <string_view>

#include "floe/bus/common.hpp"

namespace floe::bus {

enum class Direction : std::uint8_t { in = 0, out = 1 };  // as seen by the coordinator

struct TraceRecord {
  std::uint64_t seq = 0;
  Direction direction = Direction::in;
  Role peer = floe::v1::ROLE_UNSPECIFIED;
  double sim_time = 0.0;
  std::int64_t wall_time_ns = 0;
  std::string frame;  // the raw bytes that crossed (usually a serialized Envelope)
};

class TraceWriter {
 public:
  // Creates or truncates `path`; throws BusError when it cannot be opened.
  explicit TraceWriter(const std::string& path);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  void append(std::uint64_t seq, Direction direction, Role peer, double sim_time, std::string_view frame);
  std::uint64_t records() const { return records_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t records_ = 0;
};

class TraceReader {
 public:
  // Throws BusError when the file cannot be opened or does not start with the file magic.
  explicit TraceReader(const std::string& path);
  ~TraceReader();
  TraceReader(const TraceReader&) = delete;
  TraceReader& operator=(const TraceReader&) = delete;

  // Reads the next complete record; false at the end of the file or at a truncated or
  // corrupt tail (then clean() is false and stop_message() says where and why).
  bool next(TraceRecord& record);
  std::uint64_t complete_records() const { return records_; }
  bool clean() const { return clean_; }
  // The stop was at a record that is all there but wrong (bad magic, bad length, CRC): the
  // file is damaged, where a run that died leaves a cut (truncated) last record.
  bool corrupt() const { return corrupt_; }
  const std::string& stop_message() const { return stop_message_; }

 private:
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::uint64_t records_ = 0;
  bool clean_ = true;
  bool corrupt_ = false;
  bool done_ = false;
  std::string stop_message_;
};

// `floecoupler trace info TRACE`: counts per message type and peer, time span, size.
// Returns 0 on success (a truncated tail is reported, not an error), 2 when unreadable.
int trace_info(const std::string& path, std::ostream& out);
// `floecoupler trace dump TRACE`: one decoded line per frame. Same return codes.
int trace_dump(const std::string& path, std::ostream& out);

}  // namespace floe::bus
