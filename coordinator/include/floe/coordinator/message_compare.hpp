#pragma once
// Two protobuf messages of one type compared field by field (reflection), with the first
// difference and the largest per field: how a replay tells a service's replies from the recording.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <google/protobuf/message.h>

namespace floe::coordinator {

// Largest difference seen in one field (path without element indices, e.g.
// "ice_step_reply.ice.x").
struct FieldDifference {
  std::uint64_t differing = 0;  // elements that differed beyond the tolerance
  double max_abs = 0.0;         // largest |recorded - replayed| over all compared elements
  double max_rel = 0.0;         // largest relative difference (see compare_messages)
  bool numeric = false;         // a number differed (not only presence, a size, a flag or a text)
  std::uint64_t nan = 0;        // elements NaN on one side only (no |diff| for those)
};

// The first element that differed beyond the tolerance.
struct FirstDifference {
  bool found = false;
  std::string field;     // full path with indices, e.g. "ice_step_reply.ice.x[12]"
  std::string recorded;  // both values as text (doubles with 17 digits)
  std::string replayed;
};

struct Comparison {
  FirstDifference first;
  std::map<std::string, FieldDifference> fields;  // every field that differed at least once
  bool equal() const { return !first.found; }
};

// Compares two messages of the same type over all fields (set or not): scalars, strings,
// enums, nested messages, repeated fields element-wise (a length difference is a
// difference). Doubles and floats: with tolerance 0 they must be bit-identical; otherwise
// |a - b| <= tolerance * max(|a|, |b|, s) where s is the largest |value| of the recorded
// repeated field the element belongs to (so values near zero in an array of large ones are
// judged on the array's scale). Skipped: Scalars whose name ends in "_wall_s" (wall-clock
// diagnostics), every field named in `ignore` (paths without indices, e.g. "header.seq").
// Differences are accumulated into `result` (call repeatedly over a replay).
// A double as the comparison prints it: 17 significant digits, enough to tell any two apart.
std::string full_precision(double v);

void compare_messages(const google::protobuf::Message& recorded, const google::protobuf::Message& replayed,
                      double tolerance, const std::vector<std::string>& ignore, Comparison& result);

}  // namespace floe::coordinator
