// Breakup diagnostics: fracture events, fracture length from the up-wave edge, heave.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "floe/coordinator/breakup.hpp"
#include "floe/coordinator/crack_tracker.hpp"

namespace {
// A row of particles at x = 0, 0.01, ..., 0.99 split into pieces at the given particle indices.
floe::v1::IceStepReply beam(const std::vector<int>& cuts, double lift = 0.0, double drift = 0.0) {
  floe::v1::IceStepReply r;
  int piece = 0;
  std::size_t next = 0;
  for (int k = 0; k < 100; ++k) {
    if (next < cuts.size() && k == cuts[next]) {
      piece = k;
      ++next;
    }
    r.mutable_ice()->add_id(k);
    r.mutable_ice()->add_x(0.005 + 0.01 * k + drift);
    r.mutable_ice()->add_y(1.0 + lift);
    r.add_piece_of(piece);
  }
  r.set_pieces(static_cast<unsigned>(cuts.size() + 1));
  return r;
}

// The lengths along the floe of the pieces across it, by where they lie now.
std::vector<double> lengths_across(const floe::coordinator::BreakupTracker& t) {
  std::vector<double> lengths;
  for (const auto& p : t.pieces())
    if (p.across) lengths.push_back(t.length_along(p));
  return lengths;
}

// Two rows of 100 particles, 0.01 m apart, one piece: ids 0-99 the bottom row, 100-199 the top.
floe::v1::IceStepReply two_row_floe() {
  floe::v1::IceStepReply r;
  for (int k = 0; k < 200; ++k) {
    r.mutable_ice()->add_id(k);
    r.mutable_ice()->add_x(0.005 + 0.01 * (k % 100));
    r.mutable_ice()->add_y(k < 100 ? 1.0 : 1.01);
    r.add_piece_of(0);
  }
  return r;
}
}  // namespace

TEST(Breakup, EventsAndFractureLength) {
  floe::coordinator::BreakupTracker t;
  t.start(beam({}), 0.01);
  EXPECT_TRUE(t.events().empty());
  EXPECT_LT(t.fracture_length_m(), 0.0);
  auto added = t.update(beam({60}), 1.5);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_NEAR(added[0].x_m, 0.60, 1e-12);  // between particle 59 (0.595) and 60 (0.605)
  EXPECT_NEAR(t.fracture_length_m(), 0.60, 1e-12);
  // The same crack seen again adds nothing; a second one later does, and the first stays first.
  EXPECT_TRUE(t.update(beam({60}), 1.6).empty());
  added = t.update(beam({30, 60}), 2.0);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_NEAR(added[0].x_m, 0.30, 1e-12);
  EXPECT_NEAR(t.fracture_length_m(), 0.60, 1e-12);
  ASSERT_EQ(t.pieces().size(), 3u);
  EXPECT_NEAR(t.pieces()[0].x_max - t.pieces()[0].x_min, 0.29, 1e-12);
  EXPECT_NEAR(t.heave_m(beam({}, 0.25)), 0.25, 1e-12);
}

// A floe that drifted 0.25 m before it broke: the event is where the crack is in the tank, the
// fracture length is along the floe from its up-wave edge, as it was before the drift.
TEST(Breakup, FractureLengthIsAlongTheFloeWhenItHasDrifted) {
  floe::coordinator::BreakupTracker t;
  t.start(beam({}), 0.01);
  auto added = t.update(beam({60}, 0.0, 0.25), 1.5);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_NEAR(added[0].x_m, 0.85, 1e-12);
  EXPECT_NEAR(added[0].along_m, 0.60, 1e-12);
  EXPECT_NEAR(t.fracture_length_m(), 0.60, 1e-12);
  // The same crack, after the pieces drifted on, is not a new one.
  EXPECT_TRUE(t.update(beam({60}, 0.0, 0.4), 1.6).empty());
  // A tracker restored from a checkpoint keeps measuring along the initial floe.
  floe::coordinator::BreakupTracker r;
  r.restore(t.events(), t.up_wave_edge_m(), t.middle_id(), t.middle_y0(), t.merge_distance(), t.initial_x());
  added = r.update(beam({30, 60}, 0.0, 0.5), 2.0);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_NEAR(added[0].along_m, 0.30, 1e-12);
  EXPECT_NEAR(r.fracture_length_m(), 0.60, 1e-12);
}

// Particles crushed off the floe's corners are pieces, but no crack across it: the old
// pairing by current x put a "crack" in the middle of an unbroken floe.
TEST(Breakup, ParticlesCrushedOffACornerAreNoCrack) {
  floe::coordinator::BreakupTracker t;
  auto two_rows = two_row_floe();
  t.start(two_rows, 0.01);
  auto chipped = two_rows;
  chipped.set_piece_of(100, 100);  // the top particle over the up-wave edge
  chipped.mutable_ice()->set_x(100, 0.02);  // and it moved a little along the floe
  chipped.set_piece_of(199, 199);  // the top particle at the down-wave end
  EXPECT_TRUE(t.update(chipped, 1.0).empty());
  EXPECT_EQ(t.pieces().size(), 3u);  // fragments
  EXPECT_EQ(t.pieces_across(), 1u);  // one floe, two chips
  EXPECT_LT(t.fracture_length_m(), 0.0);
  // A real crack later is found, at its place along the floe.
  for (int k = 0; k < 200; ++k)
    if (k % 100 >= 60 && k != 199) chipped.set_piece_of(k, 60);
  const auto added = t.update(chipped, 2.0);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_NEAR(added[0].along_m, 0.60, 1e-12);
  EXPECT_EQ(t.pieces_across(), 2u);
  // The two pieces are 0.6 and 0.4 m long along the floe, however they lie now: tilt the
  // down-wave one by 60 degrees about its left end.
  for (int k = 0; k < 200; ++k)
    if (k % 100 >= 60 && k != 199) {
      const double d = chipped.ice().x(k) - 0.605;
      chipped.mutable_ice()->set_x(k, 0.605 + 0.5 * d);
      chipped.mutable_ice()->set_y(k, chipped.ice().y(k) + 0.866 * d);
    }
  t.update(chipped, 2.5);
  const auto lengths = lengths_across(t);
  ASSERT_EQ(lengths.size(), 2u);
  EXPECT_NEAR(lengths[0], 0.60, 1e-12);
  EXPECT_NEAR(lengths[1], 0.40, 1e-12);
}

// A crack that runs slanted through the thickness: the bottom row parts at 0.60 m, the top at
// 0.62 m, so the pieces' ranges overlap. Their lengths still add up to the floe's, the crack
// between them in the middle of the slant.
TEST(Breakup, PieceLengthsAddUpToTheFloeAcrossASlantedCrack) {
  floe::coordinator::BreakupTracker t;
  auto slanted = two_row_floe();
  t.start(slanted, 0.01);
  EXPECT_NEAR(t.floe_length_m(), 1.0, 1e-12);
  for (int k = 0; k < 200; ++k)
    if (k % 100 >= (k < 100 ? 60 : 62)) slanted.set_piece_of(k, 1);
  const auto added = t.update(slanted, 1.0);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_NEAR(added[0].along_m, 0.61, 1e-12);
  const auto lengths = lengths_across(t);
  ASSERT_EQ(lengths.size(), 2u);
  EXPECT_NEAR(lengths[0], 0.61, 1e-12);
  EXPECT_NEAR(lengths[1], 0.39, 1e-12);
  EXPECT_NEAR(lengths[0] + lengths[1], t.floe_length_m(), 1e-12);  // the overlap counted once
}

// The pieces swapped places in the tank (the up-wave one drifted past the other): the crack is
// still where it was in the floe.
TEST(Breakup, ACrackStaysWhereItIsInTheFloeWhenThePiecesSwap) {
  floe::coordinator::BreakupTracker t;
  t.start(beam({}), 0.01);
  auto r = beam({60});
  for (int k = 0; k < 60; ++k) r.mutable_ice()->set_x(k, r.ice().x(k) + 1.0);  // left piece now right
  const auto added = t.update(r, 1.0);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_NEAR(added[0].along_m, 0.60, 1e-12);
}

// Y_m of a pure sinusoid of amplitude a is 2a, whatever the phase of the windows.
TEST(Breakup, TroughToPeakOfASinusoid) {
  std::vector<double> t, y;
  for (int k = 0; k < 20000; ++k) {
    t.push_back(k * 1e-3);
    y.push_back(0.03 * std::sin(2 * 3.141592653589793 * t.back() / 1.3 + 0.4));
  }
  EXPECT_NEAR(floe::coordinator::mean_trough_to_peak(t, y, 2.0, 19.0, 1.3), 0.06, 1e-5);
  EXPECT_TRUE(std::isnan(floe::coordinator::mean_trough_to_peak(t, y, 18.0, 19.0, 1.3)));
}

namespace {
// An ice reply carrying only crack sites: (along_m, depth_fraction, max plastic strain), each
// spanning one spacing either side of its centre unless a span is given.
struct Site {
  double along, depth, eps, begin = NAN, end = NAN;
};
floe::v1::IceStepReply cracked(const std::vector<Site>& sites, double dx = 0.005) {
  floe::v1::IceStepReply r;
  for (const auto& s : sites) {
    auto* c = r.add_cracks();
    c->set_along_m(s.along);
    c->set_depth_fraction(s.depth);
    c->set_max_plastic_strain(s.eps);
    c->set_begin_m(std::isnan(s.begin) ? s.along - dx : s.begin);
    c->set_end_m(std::isnan(s.end) ? s.along + dx : s.end);
  }
  return r;
}
constexpr double kDx = 0.005, kFloe = 1.5;
floe::coordinator::CrackTracker tracker() {
  floe::coordinator::CrackTracker t;
  t.start(floe::coordinator::crack_merge_distance(kDx), kFloe);
  return t;
}
}  // namespace

// A crack that starts at the bottom and grows up through the floe while its centre moves a
// spacing is one crack: dated when it appeared and when it went through. One far from it is
// another. The through cracks cut the floe into pieces along it.
TEST(Cracks, AppearThenRunThroughTheThickness) {
  auto t = tracker();
  EXPECT_EQ(t.update(cracked({}), 1.0), 0u);
  EXPECT_TRUE(t.cracks().empty());
  EXPECT_TRUE(std::isnan(t.fracture_length_m()));
  EXPECT_EQ(t.update(cracked({{0.675, 0.25, 0.11}}), 2.0), 0u);
  EXPECT_EQ(t.update(cracked({{0.677, 0.75, 0.2}}), 2.5), 0u);
  EXPECT_EQ(t.through_count(), 0u);
  EXPECT_EQ(t.update(cracked({{0.6725 + kDx, 1.0, 0.3}, {1.2, 0.25, 0.1}}), 3.0), 1u);
  EXPECT_EQ(t.update(cracked({{0.6725 + kDx, 1.0, 0.35}, {1.2, 1.0, 0.2}}), 4.0), 1u);
  ASSERT_EQ(t.cracks().size(), 2u);
  const auto& first = t.cracks()[0];
  EXPECT_EQ(first.first_t_s, 2.0);
  EXPECT_EQ(first.through_t_s, 3.0);
  EXPECT_EQ(first.max_plastic_strain, 0.35);
  EXPECT_EQ(t.cracks()[1].first_t_s, 3.0);
  EXPECT_EQ(t.through_count(), 2u);
  EXPECT_NEAR(t.fracture_length_m(), 0.6775, 1e-12);
  const auto lengths = t.piece_lengths_m();
  ASSERT_EQ(lengths.size(), 3u);
  EXPECT_NEAR(lengths[0], 0.6775, 1e-12);
  EXPECT_NEAR(lengths[1], 1.2 - 0.6775, 1e-12);
  EXPECT_NEAR(lengths[2], 0.3, 1e-12);
  // The same reply again changes nothing: the tracker is a function of the replies' sites.
  const auto before = t.cracks();
  EXPECT_EQ(t.update(cracked({{0.6725 + kDx, 1.0, 0.35}, {1.2, 1.0, 0.2}}), 4.5), 0u);
  ASSERT_EQ(t.cracks().size(), 2u);
  EXPECT_EQ(t.cracks()[1].through_t_s, before[1].through_t_s);
}

// The fracture length is to the crack that went through first, wherever it lies.
TEST(Cracks, FractureLengthIsToTheFirstThroughInTime) {
  auto t = tracker();
  t.update(cracked({{0.4, 0.5, 0.1}, {1.0, 1.0, 0.2}}), 1.0);
  t.update(cracked({{0.4, 1.0, 0.3}, {1.0, 1.0, 0.2}}), 2.0);
  EXPECT_NEAR(t.fracture_length_m(), 1.0, 1e-12);
}

// Two sites 3 dx apart (two clean columns between them) are two cracks, each keeping its own
// depth, even though both lie within the merge distance of either.
TEST(Cracks, TwoNearSitesStayTwoCracks) {
  auto t = tracker();
  t.update(cracked({{0.715, 0.25, 0.1}}), 0.5);
  t.update(cracked({{0.70, 1.0, 0.3}, {0.715, 0.25, 0.1}}), 1.0);
  t.update(cracked({{0.70, 1.0, 0.3}, {0.715, 0.25, 0.1}}), 2.0);
  ASSERT_EQ(t.cracks().size(), 2u);
  EXPECT_EQ(t.cracks()[0].first_t_s, 1.0);
  EXPECT_EQ(t.cracks()[1].first_t_s, 0.5);
  EXPECT_EQ(t.cracks()[0].depth_fraction, 1.0);
  EXPECT_EQ(t.cracks()[1].depth_fraction, 0.25);
  EXPECT_EQ(t.through_count(), 1u);
  EXPECT_NEAR(t.fracture_length_m(), 0.70, 1e-12);
  // The gap fills in: one band over both, nearer the partial one. One crack: it appeared with
  // the partial one and ran through with the other; no sliver piece.
  t.update(cracked({{0.708, 1.0, 0.4, 0.69, 0.725}}), 3.0);
  ASSERT_EQ(t.cracks().size(), 1u);
  EXPECT_EQ(t.cracks()[0].first_t_s, 0.5);
  EXPECT_EQ(t.cracks()[0].through_t_s, 1.0);
  EXPECT_EQ(t.piece_lengths_m().size(), 2u);
}

// A face crushed through at the floe's end cuts off a chip, not a piece.
TEST(Cracks, ACrushedEndIsNoPiece) {
  auto t = tracker();
  EXPECT_EQ(t.update(cracked({{0.0075, 1.0, 0.5}, {kFloe - 0.005, 1.0, 0.5}}), 1.0), 0u);
  ASSERT_EQ(t.cracks().size(), 2u);
  EXPECT_TRUE(t.at_edge(t.cracks()[0]));
  EXPECT_TRUE(t.at_edge(t.cracks()[1]));
  EXPECT_EQ(t.through_count(), 0u);
  EXPECT_TRUE(std::isnan(t.fracture_length_m()));
  ASSERT_EQ(t.piece_lengths_m().size(), 1u);
  EXPECT_EQ(t.piece_lengths_m()[0], kFloe);
  // A band grown inward from the crushed end over the old chip is dated when it is through away
  // from the end, not when the chip was.
  EXPECT_EQ(t.update(cracked({{0.025, 1.0, 0.6, 0.0, 0.04}}), 2.0), 1u);
  ASSERT_EQ(t.cracks().size(), 2u);
  EXPECT_EQ(t.cracks()[0].through_t_s, 2.0);
  EXPECT_EQ(t.cracks()[0].first_t_s, 1.0);
  EXPECT_NEAR(t.fracture_length_m(), 0.025, 1e-12);
}
