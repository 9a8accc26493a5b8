// summary.json writer and the coordinator checkpoint round trip.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include <cmath>
#include <filesystem>

#include "floe/coordinator/checkpoint_state.hpp"
#include "floe/coordinator/outputs.hpp"
#include "floe/coordinator/progress.hpp"
#include "floe/coordinator/run_summary.hpp"

using namespace floe::coordinator;

namespace {
std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
}
}  // namespace

TEST(Json, EscapesAndNests) {
  Json j = Json::object();
  j.set("status", Json::string("failed \"x\"\n"));
  j.set("n", Json::integer(3));
  j.set("bad", Json::number(NAN));
  j.set("list", Json::array().push(Json::number(0.5)));
  const std::string s = j.dump();
  EXPECT_NE(s.find("\"status\": \"failed \\\"x\\\"\\n\""), std::string::npos) << s;
  EXPECT_NE(s.find("\"bad\": null"), std::string::npos) << s;
  EXPECT_NE(s.find("0.5"), std::string::npos) << s;
}

// What a sweep and a refused run read back from a summary.json the run wrote: parsed, so a key
// inside a string (an error message quoting one) or a nested object cannot be taken for it, a
// NaN (written as null) reads as NaN, and a missing or damaged file reads as no summary.
TEST(RunSummary, ReadsBackWhatTheRunWrote) {
  const auto dir = std::filesystem::temp_directory_path() / ("floe_summary_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_FALSE(read_run_summary(dir).present);
  Json j = Json::object();
  j.set("status", Json::string("failed"))
      .set("error", Json::string("fluid: \"case_hash\": \"feed\", \"max_plastic_strain\": 9"))
      .set("case", Json::object().set("case_name", Json::string("nested")))
      .set("case_name", Json::string("case_b"))
      .set("case_hash", Json::string("6a0d683f49c433aa"))
      .set("max_plastic_strain", Json::number(0.125))
      .set("max_plastic_strain_away_from_ends", Json::number(std::nan("")));
  std::ofstream(dir / "summary.json") << j.dump();
  const RunSummary s = read_run_summary(dir);
  EXPECT_TRUE(s.present);
  EXPECT_EQ(s.status, "failed");
  EXPECT_EQ(s.case_name, "case_b");
  EXPECT_EQ(s.case_hash, "6a0d683f49c433aa");
  EXPECT_EQ(s.max_plastic_strain, 0.125);
  EXPECT_TRUE(std::isnan(s.max_plastic_strain_away_from_ends));
  std::ofstream(dir / "summary.json") << "{\"status\": \"compl";  // cut off while written
  EXPECT_FALSE(read_run_summary(dir).present);
  std::filesystem::remove_all(dir);
}

TEST(CoordinatorCheckpoint, RoundTripsBitExactly) {
  CoordinatorCheckpoint c;
  c.state.macro_step = 42;
  c.state.time_s = 0.1 + 0.2;
  c.state.n = 16;
  c.state.fluid.set_dt_bound(1.0 / 3.0);
  c.state.fluid.mutable_forces_on_ice()->add_fx(std::nextafter(1.0, 2.0));
  c.state.ice.mutable_ice()->add_x(-0.0);
  c.events = {{1.25, 3.5, 0.75}};
  c.initial_x = {{0, 2.75}, {7, 2.85}};
  c.columns = {"t_s", "n"};
  c.rows = {{0.0, 1.0}, {0.5, 16.0}};
  c.next_snapshot = 7;
  c.cracks = {{0.675, 0.75, 0.148, 6.33, NAN}, {1.2, 1.0, 0.4, 7.0, 7.5}};
  c.crack_merge_distance = 0.02;
  const auto file = std::filesystem::temp_directory_path() / "floe_ckpt_test.bin";
  save_coordinator_checkpoint(file, c);
  const auto r = load_coordinator_checkpoint(file);
  EXPECT_EQ(r.state.macro_step, 42u);
  EXPECT_EQ(r.state.time_s, c.state.time_s);
  EXPECT_EQ(r.state.fluid.forces_on_ice().fx(0), std::nextafter(1.0, 2.0));
  EXPECT_TRUE(std::signbit(r.state.ice.ice().x(0)));
  EXPECT_EQ(r.rows, c.rows);
  EXPECT_EQ(r.next_snapshot, 7u);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].along_m, 0.75);
  EXPECT_EQ(r.initial_x, c.initial_x);
  ASSERT_EQ(r.cracks.size(), 2u);
  EXPECT_EQ(r.cracks[0].depth_fraction, 0.75);
  EXPECT_FALSE(r.cracks[0].through());
  EXPECT_EQ(r.cracks[1].through_t_s, 7.5);
  EXPECT_EQ(r.crack_merge_distance, 0.02);
  std::filesystem::remove(file);
}

// A checkpoint from before the cracks were kept (version 2) loads with none.
TEST(CoordinatorCheckpoint, VersionTwoLoadsWithoutCracks) {
  CoordinatorCheckpoint c;
  c.state.macro_step = 11;
  c.columns = {"t_s"};
  c.rows = {{0.5}};
  c.next_output_s = 0.75;
  const auto file = std::filesystem::temp_directory_path() / "floe_ckpt_v2_test.bin";
  save_coordinator_checkpoint(file, c);
  std::string bytes = read_bytes(file);
  bytes[7] = '2';
  bytes.resize(bytes.size() - 16);  // the crack merge distance and the crack count (0)
  write_bytes(file, bytes);
  const auto r = load_coordinator_checkpoint(file);
  EXPECT_EQ(r.state.macro_step, 11u);
  EXPECT_EQ(r.next_output_s, 0.75);
  EXPECT_TRUE(r.cracks.empty());
  EXPECT_EQ(r.crack_merge_distance, 0.0);
  std::filesystem::remove(file);
}

// A checkpoint written before the fracture events carried along_m (version 1) still loads: its
// events get along_m = x_m - the initial edge, what version 1 measured, and no initial x.
TEST(CoordinatorCheckpoint, VersionOneStillLoads) {
  CoordinatorCheckpoint c;
  c.state.macro_step = 9;
  c.events = {{1.25, 3.5, 0.0}};
  c.edge_x = 3.0;
  c.columns = {"t_s"};
  c.rows = {{0.5}};
  const auto file = std::filesystem::temp_directory_path() / "floe_ckpt_v1_test.bin";
  save_coordinator_checkpoint(file, c);
  // Rewrite it as version 1: magic ...P1, events without along_m, no initial-x table.
  std::string bytes = read_bytes(file);
  bytes[7] = '1';
  const std::string ice = c.state.ice.SerializeAsString(), fluid = c.state.fluid.SerializeAsString();
  const std::size_t events_at = 8 + 8 + 8 + 8 + 4 + 8 + 8 + (8 + ice.size()) + (8 + fluid.size());
  const std::size_t event_0 = events_at + 8;
  bytes.erase(event_0 + 16, 8 + 8);  // along_m of the one event, and the initial-x count (0)
  write_bytes(file, bytes);
  const auto r = load_coordinator_checkpoint(file);
  EXPECT_EQ(r.state.macro_step, 9u);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].x_m, 3.5);
  EXPECT_EQ(r.events[0].along_m, 0.5);
  EXPECT_TRUE(r.initial_x.empty());
  EXPECT_EQ(r.edge_x, 3.0);
  EXPECT_EQ(r.rows, c.rows);
  std::filesystem::remove(file);
}

// The progress line's ETA is at the rate of this leg: a run resumed at t = 60 of 100 s that took
// 10 s of wall time to reach t = 70 has 30 s of wall time left, not 10 x 30 / 70.
TEST(Progress, RemainingTimeIsAtThisLegsRate) {
  using floe::coordinator::remaining_seconds;
  EXPECT_DOUBLE_EQ(remaining_seconds(10.0, 60.0, 70.0, 100.0), 30.0);
  EXPECT_DOUBLE_EQ(remaining_seconds(10.0, 0.0, 25.0, 100.0), 30.0);
  EXPECT_EQ(remaining_seconds(0.0, 60.0, 60.0, 100.0), 0.0);  // no progress yet
  EXPECT_EQ(remaining_seconds(5.0, 0.0, 100.0, 100.0), 0.0);  // done
}
