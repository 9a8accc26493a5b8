#include "floe/coordinator/message_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <google/protobuf/descriptor.h>

#include "floe/v1/floe.pb.h"

namespace floe::coordinator {

namespace pb = google::protobuf;
namespace v1 = floe::v1;

std::string full_precision(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

namespace {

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
        difference(key, path, full_precision(x), full_precision(y), 0.0, 0.0);
        out_.fields[key].nan += 1;
      } else {
        difference(key, path, full_precision(x), full_precision(y), abs, rel, true);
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

}  // namespace floe::coordinator
