#pragma once
// A solver's named diagnostic from its step reply (Scalar{name, value}), or FALLBACK when the
// solver does not send it: not every program that speaks the protocol reports the same ones.
#include <cmath>
#include <string_view>

#include "floe/v1/floe.pb.h"

namespace floe::coordinator {

inline double diagnostic(const google::protobuf::RepeatedPtrField<floe::v1::Scalar>& list, std::string_view name,
                         double fallback = NAN) {
  for (const auto& s : list)
    if (s.name() == name) return s.value();
  return fallback;
}

}  // namespace floe::coordinator
