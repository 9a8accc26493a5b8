#include "floe/coordinator/crack_tracker.hpp"

#include <algorithm>

namespace floe::coordinator {

std::size_t CrackTracker::update(const floe::v1::IceStepReply& ice, double t_s) {
  std::size_t went_through = 0;
  for (const auto& site : ice.cracks()) {
    CrackRecord* known = nullptr;
    double best = merge_;
    for (auto& c : cracks_)
      if (const double d = std::abs(c.along_m - site.along_m()); d < best) {
        best = d;
        known = &c;
      }
    if (!known) {
      cracks_.push_back({site.along_m(), 0.0, 0.0, t_s, NAN});
      known = &cracks_.back();
    }
    known->along_m = site.along_m();
    known->depth_fraction = site.depth_fraction();
    known->max_plastic_strain = site.max_plastic_strain();
    if (!known->through() && site.depth_fraction() >= 1.0) {
      known->through_t_s = t_s;
      ++went_through;
    }
  }
  std::sort(cracks_.begin(), cracks_.end(),
            [](const CrackRecord& a, const CrackRecord& b) { return a.along_m < b.along_m; });
  return went_through;
}

std::size_t CrackTracker::through_count() const {
  return static_cast<std::size_t>(std::count_if(cracks_.begin(), cracks_.end(), [](const CrackRecord& c) { return c.through(); }));
}

double CrackTracker::fracture_length_m() const {
  const CrackRecord* first = nullptr;
  for (const auto& c : cracks_)  // in order along the floe: a tie in time keeps the up-wave one
    if (c.through() && (!first || c.through_t_s < first->through_t_s)) first = &c;
  return first ? first->along_m : NAN;
}

std::vector<double> CrackTracker::piece_lengths_m(double floe_length_m) const {
  std::vector<double> lengths;
  double from = 0.0;
  for (const auto& c : cracks_)
    if (c.through()) {
      lengths.push_back(c.along_m - from);
      from = c.along_m;
    }
  lengths.push_back(floe_length_m - from);
  return lengths;
}

}  // namespace floe::coordinator
