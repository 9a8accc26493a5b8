#include "floe/coordinator/crack_tracker.hpp"

#include <algorithm>
#include <tuple>

namespace floe::coordinator {

namespace {
double earliest(double a, double b) {  // NaN: never
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return std::min(a, b);
}
}  // namespace

void CrackTracker::start(double merge_m, double floe_length_m) {
  merge_ = merge_m;
  floe_length_ = floe_length_m;
  cracks_.clear();
}

void CrackTracker::restore(std::vector<CrackRecord> cracks, double merge_m, double floe_length_m) {
  cracks_ = std::move(cracks);
  merge_ = merge_m;
  floe_length_ = floe_length_m;
}

std::size_t CrackTracker::update(const floe::v1::IceStepReply& ice, double t_s) {
  const auto& sites = ice.cracks();
  const std::size_t ns = static_cast<std::size_t>(sites.size()), nr = cracks_.size();
  // Nearest pairs first, each site and each known crack taken once.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t s = 0; s < ns; ++s)
    for (std::size_t r = 0; r < nr; ++r)
      if (const double d = std::abs(cracks_[r].along_m - sites[static_cast<int>(s)].along_m()); d < merge_)
        pairs.emplace_back(d, s, r);
  std::sort(pairs.begin(), pairs.end());
  std::vector<long> record_of(ns, -1);
  std::vector<char> claimed(nr, 0);
  for (const auto& [d, s, r] : pairs)
    if (record_of[s] < 0 && !claimed[r]) {
      record_of[s] = static_cast<long>(r);
      claimed[r] = 1;
    }
  std::vector<char> drop(nr, 0);
  for (std::size_t s = 0; s < ns; ++s) {
    const auto& site = sites[static_cast<int>(s)];
    if (record_of[s] < 0) {
      record_of[s] = static_cast<long>(cracks_.size());
      cracks_.push_back({site.along_m(), 0.0, 0.0, t_s, NAN});
      drop.push_back(0);
    }
    CrackRecord& c = cracks_[static_cast<std::size_t>(record_of[s])];
    for (std::size_t r = 0; r < nr; ++r)  // known cracks the band has grown over join it
      if (!claimed[r] && !drop[r] && cracks_[r].along_m >= site.begin_m() && cracks_[r].along_m <= site.end_m()) {
        c.first_t_s = std::min(c.first_t_s, cracks_[r].first_t_s);
        c.through_t_s = earliest(c.through_t_s, cracks_[r].through_t_s);  // NaN for a chip: never dated
        drop[r] = 1;
      }
  }
  std::size_t went_through = 0;
  for (std::size_t s = 0; s < ns; ++s) {
    const auto& site = sites[static_cast<int>(s)];
    CrackRecord& c = cracks_[static_cast<std::size_t>(record_of[s])];
    c.along_m = site.along_m();
    c.depth_fraction = site.depth_fraction();
    c.max_plastic_strain = site.max_plastic_strain();
    // Dated only away from the ends: a chip that the band later reaches inward is dated then.
    if (!c.through() && site.depth_fraction() >= 1.0 && !at_edge(c)) {
      c.through_t_s = t_s;
      ++went_through;
    }
  }
  std::vector<CrackRecord> kept;
  for (std::size_t r = 0; r < cracks_.size(); ++r)
    if (!drop[r]) kept.push_back(cracks_[r]);
  std::sort(kept.begin(), kept.end(), [](const CrackRecord& a, const CrackRecord& b) { return a.along_m < b.along_m; });
  cracks_ = std::move(kept);
  return went_through;
}

bool CrackTracker::at_edge(const CrackRecord& c) const {
  return c.along_m < merge_ || (!std::isnan(floe_length_) && c.along_m > floe_length_ - merge_);
}

std::size_t CrackTracker::through_count() const {
  return static_cast<std::size_t>(std::count_if(cracks_.begin(), cracks_.end(), [&](const CrackRecord& c) { return counts(c); }));
}

double CrackTracker::fracture_length_m() const {
  const CrackRecord* first = nullptr;
  for (const auto& c : cracks_)  // in order along the floe: a tie in time keeps the up-wave one
    if (counts(c) && (!first || c.through_t_s < first->through_t_s)) first = &c;
  return first ? first->along_m : NAN;
}

double CrackTracker::first_through_t_s() const {
  double t = NAN;
  for (const auto& c : cracks_)
    if (counts(c)) t = earliest(t, c.through_t_s);
  return t;
}

std::vector<double> CrackTracker::piece_lengths_m() const {
  std::vector<double> lengths;
  if (std::isnan(floe_length_)) return lengths;
  double from = 0.0;
  for (const auto& c : cracks_)
    if (counts(c)) {
      lengths.push_back(c.along_m - from);
      from = c.along_m;
    }
  lengths.push_back(floe_length_ - from);
  return lengths;
}

}  // namespace floe::coordinator
