#include "floe/coordinator/floe_observer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "floe/coordinator/checkpoint_state.hpp"
#include "floe/coordinator/diagnostic.hpp"
#include "floe/coordinator/outputs.hpp"
#include "floe/ice/crack_sites.hpp"

namespace floe::coordinator {

void FloeObserver::start(const floe::v1::IceStepReply& ice, double t_s) {
  breakup_.start(ice, diagnostic(ice.diagnostics(), "dx_m", 0.01));
  cracks_.start(crack_merge_distance(breakup_.dx()), breakup_.floe_length_m());
  cracks_.update(ice, t_s);
  write_events(breakup_.events(), true);
}

void FloeObserver::update(const floe::v1::IceStepReply& ice, double t_s) {
  write_events(breakup_.update(ice, t_s), false);
  cracks_.update(ice, t_s);
}

void FloeObserver::save_into(CoordinatorCheckpoint& c) const {
  c.events = breakup_.events();
  c.edge_x = breakup_.up_wave_edge_m();
  c.middle_id = breakup_.middle_id();
  c.initial_x = breakup_.initial_x();
  c.middle_y0 = breakup_.middle_y0();
  c.merge_distance = breakup_.merge_distance();
  c.cracks = cracks_.cracks();
  c.crack_merge_distance = cracks_.merge_distance();
}

void FloeObserver::restore(const CoordinatorCheckpoint& c, const floe::v1::IceStepReply& ice, double t_s) {
  breakup_.restore(c.events, c.edge_x, c.middle_id, c.middle_y0, c.merge_distance, c.initial_x);
  breakup_.update(ice, t_s);  // the pieces, for a summary before the next step
  // A checkpoint before version 3 kept no cracks, and its replies carry none: the cracks there
  // already are found, and dated, with the first step after the resume.
  const bool cracks_kept = c.crack_merge_distance > 0;
  cracks_.restore(c.cracks, cracks_kept ? c.crack_merge_distance : crack_merge_distance(breakup_.dx()),
                  breakup_.floe_length_m());
  write_events(breakup_.events(), true);
}

bool FloeObserver::reports_cracks(const floe::v1::IceStepReply& ice) {
  return !std::isnan(diagnostic(ice.diagnostics(), "crack_sites"));
}

double FloeObserver::max_plastic_strain_away_from_ends(const floe::v1::IceStepReply& ice) {
  const double away = diagnostic(ice.diagnostics(), "max_plastic_strain_away_from_ends");
  return std::isnan(away) ? ice.max_plastic_strain() : away;
}

BreakupSoFar FloeObserver::so_far(const floe::v1::IceStepReply& ice) const {
  return {breakup_.events().empty() ? NAN : breakup_.events().front().t_s, cracks_.first_through_t_s(),
          max_plastic_strain_away_from_ends(ice)};
}

Json FloeObserver::over_depth(double m) const { return depth_m_ > 0 ? Json::number(m / depth_m_) : Json::number(NAN); }

void FloeObserver::write_summary(Json& j, const floe::v1::IceStepReply* ice) const {
  j.set("pieces", Json::integer(ice ? static_cast<long>(breakup_.pieces_across()) : 0));
  j.set("fragments", Json::integer(ice ? ice->pieces() : 0));
  Json events = Json::array();
  for (const auto& e : breakup_.events())
    events.push(Json::object().set("t_s", Json::number(e.t_s)).set("x_m", Json::number(e.x_m)).set("along_m", Json::number(e.along_m)));
  j.set("fracture_events", std::move(events));
  const double fl = breakup_.fracture_length_m();
  j.set("fracture_length_m", fl >= 0 ? Json::number(fl) : Json::number(NAN));
  j.set("fracture_length_over_D", fl >= 0 ? over_depth(fl) : Json::number(NAN));
  Json lengths = Json::array();
  std::vector<PieceExtent> across;
  for (const auto& p : breakup_.pieces())
    if (p.across) across.push_back(p);
  std::sort(across.begin(), across.end(),
            [](const PieceExtent& a, const PieceExtent& b) { return a.along_min < b.along_min; });
  for (const auto& p : across) lengths.push(Json::number(breakup_.length_along(p)));
  j.set("piece_lengths_m", std::move(lengths));
  j.set("floe_length_m", Json::number(ice ? breakup_.floe_length_m() : NAN));  // NaN: null
  j.set("max_plastic_strain", Json::number(ice ? ice->max_plastic_strain() : 0.0));
  j.set("max_plastic_strain_away_from_ends", Json::number(ice ? max_plastic_strain_away_from_ends(*ice) : 0.0));
  // The paper measures the fracture length to the breaking point, where the accumulated plastic
  // strain is large (past 0.1, Section 5.1.2); a crack there may not have separated the pieces.
  // A chip crushed at an end is not it; an ice service without the diagnostic away from the
  // ends is read by its floe-wide largest strain.
  double breaking = NAN;
  if (ice && max_plastic_strain_away_from_ends(*ice) >= floe::ice::kBreakingPlasticStrain) {
    const auto& d = ice->diagnostics();
    breaking = diagnostic(d, "max_plastic_strain_away_from_ends_along_m", diagnostic(d, "max_plastic_strain_along_m"));
  }
  j.set("breaking_point_along_m", Json::number(breaking));
  j.set("breaking_point_over_D", over_depth(breaking));
  if (ice) write_cracks(j, *ice);
}

// The cracks by the paper's strain indicator (CrackTracker), and the pieces and the fracture
// length the through cracks give, beside those of the separation test above.
void FloeObserver::write_cracks(Json& j, const floe::v1::IceStepReply& ice) const {
  if (!reports_cracks(ice)) return;  // this ice service does not report cracks: no keys, not "none"
  Json list = Json::array();
  for (const auto& c : cracks_.cracks())
    list.push(Json::object()
                  .set("along_m", Json::number(c.along_m))
                  .set("along_over_D", over_depth(c.along_m))
                  .set("depth_fraction", Json::number(c.depth_fraction))
                  .set("max_plastic_strain", Json::number(c.max_plastic_strain))
                  .set("first_t_s", Json::number(c.first_t_s))
                  .set("through_t_s", Json::number(c.through_t_s))
                  .set("at_edge", Json::boolean(cracks_.at_edge(c))));
  j.set("cracks", std::move(list));
  j.set("through_cracks", Json::integer(static_cast<long>(cracks_.through_count())));
  j.set("pieces_by_cracks", Json::integer(static_cast<long>(cracks_.through_count()) + 1));
  Json lengths = Json::array();
  for (double l : cracks_.piece_lengths_m()) lengths.push(Json::number(l));
  j.set("piece_lengths_by_cracks_m", std::move(lengths));
  j.set("crack_fracture_length_m", Json::number(cracks_.fracture_length_m()));
  j.set("crack_fracture_length_over_D", over_depth(cracks_.fracture_length_m()));
}

void FloeObserver::print(std::ostream& os, const floe::v1::IceStepReply& ice) const {
  os << "  pieces: " << breakup_.pieces_across();
  if (const long chips = static_cast<long>(ice.pieces()) - static_cast<long>(breakup_.pieces_across()); chips > 0)
    os << " (and " << chips << " chip" << (chips > 1 ? "s" : "") << ")";
  const double fl = breakup_.fracture_length_m();
  if (fl >= 0) {
    os << ", fracture length " << fl << " m";
    if (depth_m_ > 0) os << " (" << fl / depth_m_ << " D)";
  }
  os << ", max plastic strain " << ice.max_plastic_strain() << "\n";
  print_cracks(os);
}

// e.g. "  cracks (plastic strain >= 0.1): 1.69 D through the thickness at t = 35.2 s; 2.4 D, 75% of the thickness".
void FloeObserver::print_cracks(std::ostream& out) const {
  if (cracks_.cracks().empty()) return;
  std::ostringstream os;
  os.precision(4);
  os << "  cracks (plastic strain >= 0.1):";
  const char* sep = " ";
  for (const auto& c : cracks_.cracks()) {
    os << sep;
    sep = "; ";
    if (depth_m_ > 0) os << c.along_m / depth_m_ << " D";
    else os << c.along_m << " m";
    if (c.through()) os << " through the thickness at t = " << c.through_t_s << " s";
    else os << ", " << std::lround(100.0 * c.depth_fraction) << "% of the thickness";
    if (cracks_.at_edge(c)) os << " (at the floe's end: a chip)";
  }
  out << os.str() << "\n";
}

// fracture_events.csv: one line per fracture event, written when it is found, so a run that is
// killed outright still has them (summary.json is written at the end).
void FloeObserver::write_events(const std::vector<FractureEvent>& events, bool fresh) const {
  if (events.empty() && !fresh) return;
  std::ofstream f(out_ / "fracture_events.csv", fresh ? std::ios::trunc : std::ios::app);
  if (fresh) f << "t_s,t_nd,x_m,along_m,along_over_D\n";
  char line[200];
  for (const auto& e : events) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g\n", e.t_s, depth_m_ > 0 ? e.t_s / time_unit_s_ : NAN,
                  e.x_m, e.along_m, depth_m_ > 0 ? e.along_m / depth_m_ : NAN);
    f << line;
  }
}

}  // namespace floe::coordinator
