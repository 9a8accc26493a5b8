#pragma once
// Breakup diagnostics computed from the ice replies: pieces and their lengths, fracture
// events (time and x of each new piece boundary), the fracture length measured from the
// floe's up-wave (left) edge to the first break, and the heave of the floe's middle.
// Positions along the floe are taken in its initial configuration (by particle id), so a floe
// that drifts or pitches before it breaks still gets its fracture length along itself.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "floe/v1/floe.pb.h"

namespace floe::coordinator {

struct PieceExtent {
  std::int64_t piece = 0;
  double x_min = 0.0, x_max = 0.0;          // where its particles are now (tank x)
  double along_min = 0.0, along_max = 0.0;  // where they were at t = 0, from the up-wave edge
  std::size_t particles = 0;
  // Its length along the floe as it lay at t = 0, for a piece across it: from the crack (or edge)
  // before it to the crack (or edge) after it, each crack at the middle of the gap between the
  // neighbours' ranges. So the pieces' lengths add up to the floe's even where a crack runs
  // slanted through the thickness and the neighbours' ranges overlap.
  double length_along_m = 0.0;
  // A piece across the floe: one whose range at t = 0 is not inside another's. A particle
  // crushed off a corner or a chip off a face is a fragment, not a piece.
  bool across = false;
};

struct FractureEvent {
  double t_s = 0.0;
  double x_m = 0.0;      // where the boundary is at t_s (tank coordinates)
  double along_m = 0.0;  // its distance from the up-wave edge along the floe as it was at t = 0
};

class BreakupTracker {
 public:
  // Takes the initial ice state and its particle spacing: the up-wave edge is half a spacing
  // beyond the leftmost particle centre; boundaries closer than two spacings are one crack.
  void start(const floe::v1::IceStepReply& ice, double dx_m);
  // Updates pieces; returns the fracture events this reply adds.
  std::vector<FractureEvent> update(const floe::v1::IceStepReply& ice, double t_s);

  const std::vector<PieceExtent>& pieces() const { return pieces_; }  // every fragment, by x_min
  std::size_t pieces_across() const;  // the floe's pieces (Fig. 22's N_f), chips left out
  // A piece's length along the floe as it lay at t = 0, so a tilted piece keeps it: a piece
  // across the floe's share of it (PieceExtent::length_along_m); a fragment's span plus one
  // spacing (each outer particle holds half a spacing beyond its centre).
  double length_along(const PieceExtent& p) const {
    return p.across ? p.length_along_m : p.along_max - p.along_min + dx();
  }
  // The whole floe's length as it lay at t = 0; NaN when its initial positions are not known.
  double floe_length_m() const;
  const std::vector<FractureEvent>& events() const { return events_; }
  // along_m of the first break; negative when unbroken.
  double fracture_length_m() const;
  double heave_m(const floe::v1::IceStepReply& ice) const;  // y of the middle particle - y0
  double up_wave_edge_m() const { return edge_x_; }
  bool started() const { return started_; }

  // For checkpoints. initial_x: (id, x at t = 0) of every ice particle; empty for a checkpoint
  // written before it was kept (along_m then falls back to x - the initial edge).
  void restore(std::vector<FractureEvent> events, double edge_x, std::int64_t middle_id,
               double middle_y0, double merge_distance,
               std::vector<std::pair<std::int64_t, double>> initial_x);
  std::vector<std::pair<std::int64_t, double>> initial_x() const;
  std::int64_t middle_id() const { return middle_id_; }
  double middle_y0() const { return middle_y0_; }
  double merge_distance() const { return merge_; }
  double dx() const { return 0.5 * merge_; }  // start() sets the merge distance to two spacings

 private:
  bool started_ = false;
  double edge_x_ = 0.0, merge_ = 0.0;
  std::int64_t middle_id_ = -1;
  double middle_y0_ = 0.0;
  std::vector<PieceExtent> pieces_;
  std::vector<FractureEvent> events_;
  std::unordered_map<std::int64_t, double> x0_;  // id -> x at t = 0
};

// The paper's Y_m (Fig. 12): heave from trough to peak, averaged over the whole wave periods
// in [t_start, t_stop); NaN when not one full period fits.
double mean_trough_to_peak(const std::vector<double>& t, const std::vector<double>& y, double t_start,
                           double t_stop, double period);

}  // namespace floe::coordinator
