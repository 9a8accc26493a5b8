#pragma once
// Cracks by the paper's breakup indicator, followed over a run: the ice reports where its
// accumulated plastic strain has passed 0.1 (Section 5.1.2) and how far through the thickness
// each such site runs; this keeps when each crack appeared and when it first ran through. A
// crack through the thickness breaks the floe by the paper's criterion even while the pieces
// still touch and the separation test (Eq. 40) has not parted them (BreakupTracker).
#include <cmath>
#include <vector>

#include "floe/ice/crack_sites.hpp"
#include "floe/v1/floe.pb.h"

namespace floe::coordinator {

struct CrackRecord {
  double along_m = 0.0;          // from the up-wave edge, in the floe as it lay at t = 0
  double depth_fraction = 0.0;   // latest share of the thickness it runs through
  double max_plastic_strain = 0.0;
  double first_t_s = 0.0;        // when it first passed the strain indicator
  double through_t_s = NAN;      // when it first ran through the thickness away from the floe's
                                 // ends; NaN: not yet (a chip at an end is never dated)
  bool through() const { return !std::isnan(through_t_s); }
};

// Sites nearer than this are one crack: a band of plastic strain widens by about a kernel
// support (2.6 dx for the ice) as it grows, and its centre moves with it. It is also the edge
// margin: a face crushed within it of the floe's ends cuts off a chip, not a piece.
inline double crack_merge_distance(double dx_m) { return floe::ice::kChipMarginSpacings * dx_m; }

class CrackTracker {
 public:
  // floe_length_m: the floe's length as it lay at t = 0 (NaN: unknown, no edge margin).
  void start(double merge_m, double floe_length_m);
  // Updates the known cracks from the reply: each site continues the nearest known crack within
  // the merge distance (one site per crack), or is a new one; a known crack that a site's band
  // has grown over joins that site's. Returns how many ran through with this reply.
  std::size_t update(const floe::v1::IceStepReply& ice, double t_s);

  const std::vector<CrackRecord>& cracks() const { return cracks_; }  // in order along the floe
  // A crack within the merge distance of the floe's ends cuts off a chip: it is listed, but it
  // is not dated through and makes no piece.
  bool at_edge(const CrackRecord& c) const;
  std::size_t through_count() const;  // through the thickness, away from the ends
  // along_m of the first crack through the thickness (the earliest; among simultaneous ones the
  // one nearest the up-wave edge); NaN when none.
  double fracture_length_m() const;
  double first_through_t_s() const;  // when that crack ran through; NaN when none has
  // The lengths along the floe of the pieces the through cracks cut it into, up-wave first;
  // empty when the floe's length is unknown.
  std::vector<double> piece_lengths_m() const;

  void restore(std::vector<CrackRecord> cracks, double merge_m, double floe_length_m);
  double merge_distance() const { return merge_; }

 private:
  bool counts(const CrackRecord& c) const { return c.through() && !at_edge(c); }
  double merge_ = 0.0, floe_length_ = NAN;
  std::vector<CrackRecord> cracks_;
};

}  // namespace floe::coordinator
