#pragma once
// The floe's breakup as the coordinator sees it in the ice's step replies: pieces and fracture
// events by the separation test (BreakupTracker), cracks by the paper's strain indicator
// (CrackTracker), fracture_events.csv written as each event is found (a run killed outright
// keeps them), and what summary.json and the console say of them.
#include <filesystem>
#include <iosfwd>

#include "floe/coordinator/breakup.hpp"
#include "floe/coordinator/crack_tracker.hpp"
#include "floe/coordinator/stop_rules.hpp"
#include "floe/v1/floe.pb.h"

namespace floe::coordinator {

class Json;
struct CoordinatorCheckpoint;

class FloeObserver {
 public:
  // OUT: the run folder (fracture_events.csv); DEPTH_M, TIME_UNIT_S: the case's D and sqrt(D/g)
  // (0: lengths and times in m and s only).
  FloeObserver(std::filesystem::path out, double depth_m, double time_unit_s)
      : out_(std::move(out)), depth_m_(depth_m), time_unit_s_(time_unit_s) {}

  // The floe as the ice built it; fracture_events.csv begun afresh.
  void start(const floe::v1::IceStepReply& ice, double t_s);
  // Every step reply: new fracture events appended to fracture_events.csv, cracks followed.
  void update(const floe::v1::IceStepReply& ice, double t_s);
  void save_into(CoordinatorCheckpoint& c) const;
  // The checkpoint's events and cracks; fracture_events.csv rewritten with its events (later ones
  // are found again). ICE: the restored reply, for the pieces a summary before the next step gives.
  void restore(const CoordinatorCheckpoint& c, const floe::v1::IceStepReply& ice, double t_s);

  const BreakupTracker& breakup() const { return breakup_; }
  const CrackTracker& cracks() const { return cracks_; }
  // Whether the ice service reports cracks (the crack_sites diagnostic; not every solver does).
  static bool reports_cracks(const floe::v1::IceStepReply& ice);
  // The sweep's breaking test (Fig. 13): a chip at the floe's ends does not break the floe. An ice
  // service that does not send the diagnostic is judged by its floe-wide largest strain.
  static double max_plastic_strain_away_from_ends(const floe::v1::IceStepReply& ice);
  BreakupSoFar so_far(const floe::v1::IceStepReply& ice) const;

  // The floe's part of summary.json: pieces, fracture events and length, the breaking point,
  // cracks. ICE null: a case without ice (no pieces, NaN lengths).
  void write_summary(Json& j, const floe::v1::IceStepReply* ice) const;
  // "  pieces: 2, fracture length 0.65 m (1.625 D), max plastic strain 0.3" and the cracks.
  void print(std::ostream& os, const floe::v1::IceStepReply& ice) const;

 private:
  void write_events(const std::vector<FractureEvent>& events, bool fresh) const;
  void write_cracks(Json& j, const floe::v1::IceStepReply& ice) const;
  void print_cracks(std::ostream& os) const;
  Json over_depth(double m) const;

  std::filesystem::path out_;
  double depth_m_, time_unit_s_;
  BreakupTracker breakup_;
  CrackTracker cracks_;
};

}  // namespace floe::coordinator
