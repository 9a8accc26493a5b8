#include "floe/bus/trace.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>

#include "frame.hpp"

namespace floe::bus {

namespace {

constexpr char kFileMagic[8] = {'F', 'L', 'O', 'E', 'T', 'R', 'C', '1'};
constexpr std::uint32_t kRecordMagic = 0x52544C46;  // "FLTR"
constexpr std::size_t kPrefixBytes = 12;             // magic, length, crc
constexpr std::size_t kHeaderBytes = 32;             // seq, dir, role, pad, sim_time, wall_ns
constexpr std::uint32_t kMaxRecordBytes = 0xFFFFFFFFu;

static_assert(std::endian::native == std::endian::little, "trace files are little-endian; add byte swaps");

template <class T>
void put(unsigned char*& at, T value) {
  std::memcpy(at, &value, sizeof value);
  at += sizeof value;
}

template <class T>
T get(const unsigned char*& at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  at += sizeof value;
  return value;
}

std::uint32_t crc_of(const unsigned char* header, std::string_view frame) {
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, header, kHeaderBytes);
  // zlib's crc32 takes uInt lengths; feed large frames in chunks.
  const auto* data = reinterpret_cast<const Bytef*>(frame.data());
  std::size_t left = frame.size();
  while (left > 0) {
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(left, 1u << 30));
    crc = crc32(crc, data, chunk);
    data += chunk;
    left -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

void write_all(int fd, iovec* iov, int count, const std::string& path) {
  while (count > 0) {
    const ssize_t written = ::writev(fd, iov, count);
    if (written < 0) {
      if (errno == EINTR) continue;
      throw BusError("cannot write trace " + path + ": " + std::strerror(errno) + "; check disk space");
    }
    auto done = static_cast<std::size_t>(written);
    while (count > 0 && done >= iov->iov_len) {
      done -= iov->iov_len;
      ++iov;
      --count;
    }
    if (count > 0) {
      iov->iov_base = static_cast<char*>(iov->iov_base) + done;
      iov->iov_len -= done;
    }
  }
}

}  // namespace

TraceWriter::TraceWriter(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw BusError("cannot create trace " + path + ": " + std::strerror(errno) + "; check the folder exists");
  iovec iov{const_cast<char*>(kFileMagic), sizeof kFileMagic};
  write_all(fd_, &iov, 1, path_);
}

TraceWriter::~TraceWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void TraceWriter::append(std::uint64_t seq, Direction direction, Role peer, double sim_time, std::string_view frame) {
  if (frame.size() > kMaxRecordBytes - kHeaderBytes) throw BusError("frame too large for a trace record");
  unsigned char header[kHeaderBytes] = {};
  unsigned char* at = header;
  put(at, seq);
  put(at, static_cast<std::uint8_t>(direction));
  put(at, static_cast<std::uint8_t>(peer));
  put(at, std::uint16_t{0});
  put(at, sim_time);
  put(at, detail::wall_time_ns());
  unsigned char prefix[kPrefixBytes];
  at = prefix;
  put(at, kRecordMagic);
  put(at, static_cast<std::uint32_t>(kHeaderBytes + frame.size()));
  put(at, crc_of(header, frame));
  iovec iov[3] = {{prefix, kPrefixBytes}, {header, kHeaderBytes}, {const_cast<char*>(frame.data()), frame.size()}};
  write_all(fd_, iov, frame.empty() ? 2 : 3, path_);
  ++records_;
}

TraceReader::TraceReader(const std::string& path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw BusError("cannot open trace " + path + ": " + std::strerror(errno));
  char magic[sizeof kFileMagic];
  if (std::fread(magic, 1, sizeof magic, file_) != sizeof magic || std::memcmp(magic, kFileMagic, sizeof magic) != 0) {
    std::fclose(file_);
    file_ = nullptr;
    throw BusError(path + " is not a floecoupler trace (no FLOETRC1 header); record one with run --record");
  }
  offset_ = sizeof kFileMagic;
}

TraceReader::~TraceReader() {
  if (file_) std::fclose(file_);
}

bool TraceReader::next(TraceRecord& record) {
  if (done_) return false;
  // corrupt: the record is all there but wrong (a damaged file), not cut short.
  auto stop = [this](const std::string& why, bool corrupt = false) {
    done_ = true;
    clean_ = false;
    corrupt_ = corrupt;
    stop_message_ = "stopped at byte " + std::to_string(offset_) + " after " + std::to_string(records_) +
                    " complete records: " + why;
    return false;
  };
  unsigned char prefix[kPrefixBytes];
  const std::size_t got = std::fread(prefix, 1, kPrefixBytes, file_);
  if (got == 0 && std::feof(file_)) {
    done_ = true;
    stop_message_ = "end of file after " + std::to_string(records_) + " records";
    return false;
  }
  if (got != kPrefixBytes) return stop("truncated record prefix (" + std::to_string(got) + " of 12 bytes)");
  const unsigned char* at = prefix;
  const auto magic = get<std::uint32_t>(at);
  const auto length = get<std::uint32_t>(at);
  const auto crc = get<std::uint32_t>(at);
  if (magic != kRecordMagic) return stop("bad record magic (corrupt file)", true);
  if (length < kHeaderBytes) return stop("record length " + std::to_string(length) + " too short (corrupt file)", true);
  unsigned char header[kHeaderBytes];
  if (std::fread(header, 1, kHeaderBytes, file_) != kHeaderBytes) return stop("truncated record header");
  // A corrupt length must not make us allocate (and zero) gigabytes the file does not hold.
  struct stat st {};
  if (::fstat(::fileno(file_), &st) == 0 &&
      static_cast<std::uint64_t>(length) > static_cast<std::uint64_t>(st.st_size) - std::min<std::uint64_t>(st.st_size, offset_ + kPrefixBytes))
    return stop("truncated record (length " + std::to_string(length) + " runs past the end of the file)");
  std::string frame(length - kHeaderBytes, '\0');
  const std::size_t frame_got = std::fread(frame.data(), 1, frame.size(), file_);
  if (frame_got != frame.size())
    return stop("truncated record (" + std::to_string(frame_got) + " of " + std::to_string(frame.size()) +
                " frame bytes)");
  if (crc_of(header, frame) != crc) return stop("CRC mismatch (corrupt record)", true);
  at = header;
  record.seq = get<std::uint64_t>(at);
  record.direction = static_cast<Direction>(get<std::uint8_t>(at));
  record.peer = static_cast<Role>(get<std::uint8_t>(at));
  get<std::uint16_t>(at);
  record.sim_time = get<double>(at);
  record.wall_time_ns = get<std::int64_t>(at);
  record.frame = std::move(frame);
  offset_ += kPrefixBytes + length;
  ++records_;
  return true;
}

}  // namespace floe::bus
