// Case files: bad input is refused with one line naming the file, the key and what was expected.
#include <gtest/gtest.h>

#include <cmath>

#include "floe/coordinator/case_file.hpp"
#include "floe/coordinator/stop_rules.hpp"

using floe::config::CaseError;
using floe::coordinator::load_case;
using floe::coordinator::load_case_text;

namespace {
std::string error_of(const std::string& text) {
  try {
    load_case_text(text, "bad.yaml");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

const std::string kFluid =
    "fluid:\n  dx: 0.02\n  tank: {length: 1.0, height: 0.4}\n  water: {length: 1.0, depth: 0.2}\n";
}  // namespace

TEST(CaseFile, UnknownKeyGetsDidYouMean) {
  const std::string e = error_of("run: {t_end: 1.0, output_intervall: 0.1}\n" + kFluid);
  EXPECT_NE(e.find("bad.yaml: run.output_intervall: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'output_interval'"), std::string::npos) << e;
}

TEST(CaseFile, WrongTypeNamesKeyAndExpectation) {
  const std::string e = error_of("run: {t_end: soon}\n" + kFluid);
  EXPECT_NE(e.find("run.t_end"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(CaseFile, NegativeTimeRefused) {
  const std::string e = error_of("run: {t_end: -1}\n" + kFluid);
  EXPECT_NE(e.find("run.t_end"), std::string::npos) << e;
  EXPECT_NE(e.find("positive"), std::string::npos) << e;
}

TEST(CaseFile, ScheduleChoiceListsTheOptions) {
  const std::string e = error_of("run: {t_end: 1, schedule: concurent}\n" + kFluid);
  EXPECT_NE(e.find("did you mean 'concurrent'"), std::string::npos) << e;
}

TEST(CaseFile, NeedsASolverSection) {
  EXPECT_NE(error_of("run: {t_end: 1}\n").find("neither a fluid: nor an ice: section"), std::string::npos);
}

TEST(CaseFile, UnreadableYamlNamesTheLine) {
  const std::string e = error_of("run:\n  t_end: [1,\n");
  EXPECT_NE(e.find("unreadable YAML"), std::string::npos) << e;
}

TEST(CaseFile, TimeoutMustExceedHeartbeats) {
  const std::string e = error_of("run: {t_end: 1, heartbeat_ms: 500, timeout_ms: 600}\n" + kFluid);
  EXPECT_NE(e.find("run.timeout_ms"), std::string::npos) << e;
}

TEST(CaseFile, KeptCheckpointsMustFallOnCheckpointSteps) {
  const std::string e = error_of("run: {t_end: 1, checkpoint_every: 100, keep_checkpoints_every: 250}\n" + kFluid);
  EXPECT_NE(e.find("run.keep_checkpoints_every"), std::string::npos) << e;
  EXPECT_NE(e.find("multiple of checkpoint_every (100)"), std::string::npos) << e;
  EXPECT_NE(error_of("run: {t_end: 1, keep_checkpoints_every: -1}\n" + kFluid).find("run.keep_checkpoints_every"),
            std::string::npos);
}

TEST(CaseFile, OverridesApplyAndChangeTheHash) {
  const std::string file = std::string(FLOE_SOURCE_DIR) + "/cases/validation/floating_floe.yaml";
  const auto a = load_case(file, {});
  const auto b = load_case(file, {"run.t_end=0.5", "fluid.dx=0.02"});
  EXPECT_DOUBLE_EQ(b.run.t_end_s, 0.5);
  EXPECT_NE(a.hash, b.hash);
  EXPECT_TRUE(a.has_fluid && a.has_ice);
  EXPECT_THROW(load_case(file, {"run.t_end"}), CaseError);
  EXPECT_THROW(load_case("/nonexistent/case.yaml", {}), CaseError);
}

TEST(CaseFile, NondimensionalTimeUsesTheCasesOwnUnits) {
  // The outputs' sqrt(D/g) is the one the case's times were written in: units.D and units.g.
  const auto c = load_case_text("units: {D: 0.4, g: 1.0}\nrun: {t_end: 3 sqrt(D/g)}\n" + kFluid, "c.yaml");
  EXPECT_DOUBLE_EQ(c.run.time_unit_s(), std::sqrt(0.4));
  EXPECT_DOUBLE_EQ(c.run.t_end_s / c.run.time_unit_s(), 3.0);
  const auto earth = load_case_text("units: {D: 0.4}\nrun: {t_end: 1}\n" + kFluid, "e.yaml");
  EXPECT_DOUBLE_EQ(earth.run.time_unit_s(), std::sqrt(0.4 / 9.81));
  EXPECT_EQ(load_case_text("run: {t_end: 1}\n" + kFluid, "none.yaml").run.time_unit_s(), 0.0);
}

// run.stop_after_crack ends a run this long after the first crack through the thickness; the
// separation rule and the plastic-strain rule keep their own triggers, and each names its key.
TEST(StopRules, EachRuleEndsTheRunByItsOwnTrigger) {
  using floe::coordinator::BreakupSoFar;
  using floe::coordinator::stop_rule_met;
  const auto c = load_case_text("units: {D: 0.4}\nrun: {t_end: 60 sqrt(D/g), stop_after_crack: 6 sqrt(D/g), "
                                "stop_after_fracture: 3 sqrt(D/g)}\n" + kFluid, "c.yaml");
  const double unit = std::sqrt(0.4 / 9.81);
  EXPECT_NEAR(c.run.stop_after_crack_s, 6 * unit, 1e-12);
  const BreakupSoFar none{NAN, NAN, 0.0};
  EXPECT_EQ(stop_rule_met(c.run, 59 * unit, none), "");
  const BreakupSoFar cracked{NAN, 34 * unit, 0.8};
  EXPECT_EQ(stop_rule_met(c.run, 39.9 * unit, cracked), "");
  EXPECT_EQ(stop_rule_met(c.run, 40.01 * unit, cracked), "run.stop_after_crack after the first crack through the thickness");
  const BreakupSoFar parted{36 * unit, 34 * unit, 0.8};
  EXPECT_EQ(stop_rule_met(c.run, 39.01 * unit, parted), "run.stop_after_fracture after the first fracture");
  auto sweep = c.run;
  sweep.stop_after_crack_s = sweep.stop_after_fracture_s = 0.0;
  sweep.stop_at_plastic_strain = 0.1;
  EXPECT_EQ(stop_rule_met(sweep, 40.0 * unit, parted), "run.stop_at_plastic_strain when the largest plastic strain away from the floe's ends reached it");
  EXPECT_EQ(stop_rule_met(sweep, 40.0 * unit, BreakupSoFar{NAN, NAN, 0.09}), "");
  EXPECT_THROW(load_case_text("run: {t_end: 1, stop_after_crack: -1}\n" + kFluid, "bad.yaml"), floe::config::CaseError);
}
