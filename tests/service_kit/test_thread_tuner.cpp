// ThreadTuner against a machine model: each count has a step time, which can change mid-run.
#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "floe/service_kit/thread_tuner.hpp"

using floe::service_kit::ThreadTuner;

namespace {

struct Outcome {
  double seconds = 0.0;         // the steps' total wall time
  std::map<int, int> steps_at;  // steps taken at each count
};

// Runs `steps` steps; cost(count, step) is the step's wall time.
Outcome drive(ThreadTuner& tuner, int steps, const std::function<double(int, int)>& cost) {
  Outcome o;
  for (int k = 0; k < steps; ++k) {
    const int c = tuner.threads();
    const double t = cost(c, k);
    tuner.record(t);
    o.seconds += t;
    ++o.steps_at[c];
  }
  return o;
}

}  // namespace

// An idle two-core machine: two threads 1.6 times faster than one. The tuner stays at two and its
// trials at one cost under 2% over 5000 steps.
TEST(ThreadTuner, KeepsEveryCoreOnAnIdleMachine) {
  ThreadTuner tuner(2);
  Outcome o = drive(tuner, 5000, [](int c, int) { return c == 2 ? 1.0 : 1.6; });
  EXPECT_EQ(tuner.current(), 2);
  EXPECT_LT(o.seconds, 1.02 * 5000.0);
  EXPECT_LT(o.steps_at[1], 125);  // 105: trials of 5 steps, the interval doubling to 256
}

// Beside another multi-threaded job one thread is five times faster: the tuner moves to one
// within its first interval and the run costs within 1.3 times the best setting.
TEST(ThreadTuner, DropsToOneThreadWhenTheTeamWaitsForDescheduledCores) {
  ThreadTuner tuner(2);
  Outcome o = drive(tuner, 5000, [](int c, int) { return c == 2 ? 5.0 : 1.0; });
  EXPECT_EQ(tuner.current(), 1);
  EXPECT_LT(o.seconds, 1.3 * 5000.0);
}

// The load changes mid-run both ways; the tuner follows within its longest interval.
TEST(ThreadTuner, FollowsAChangeOfLoad) {
  ThreadTuner tuner(2);
  auto busy = [](int k) { return k >= 3000 && k < 6000; };
  Outcome o = drive(tuner, 9000, [&](int c, int k) { return busy(k) ? (c == 2 ? 4.0 : 1.2) : (c == 2 ? 1.0 : 1.7); });
  const double best = 3000 * 1.0 + 3000 * 1.2 + 3000 * 1.0;
  EXPECT_EQ(tuner.current(), 2);
  EXPECT_LT(o.seconds, 1.3 * best);
  ThreadTuner probe(2);
  drive(probe, 3000 + 2 * ThreadTuner::kMaxInterval + 4 * ThreadTuner::kTrialSteps,
        [&](int c, int k) { return busy(k) ? (c == 2 ? 4.0 : 1.2) : (c == 2 ? 1.0 : 1.7); });
  EXPECT_EQ(probe.current(), 1) << "still at two threads a longest interval after the load came";
}

// Step times that jitter by +-3% around equal means do not make it switch back and forth.
TEST(ThreadTuner, DoesNotChaseNoise) {
  ThreadTuner tuner(2);
  Outcome o = drive(tuner, 5000, [](int c, int k) { return (c == 2 ? 1.0 : 1.02) * (1.0 + 0.03 * ((k * 7919) % 3 - 1)); });
  EXPECT_LT(o.steps_at[1], 200);
}

// Eight cores: counts 8, 4, 2, 1; where four is best it settles there.
TEST(ThreadTuner, WalksTheHalvingsToTheBestCount) {
  ThreadTuner tuner(8);
  const std::map<int, double> cost{{8, 3.0}, {4, 1.0}, {2, 1.5}, {1, 2.5}};
  drive(tuner, 4000, [&](int c, int) { return cost.at(c); });
  EXPECT_EQ(tuner.current(), 4);
}

// One core: nothing to choose.
TEST(ThreadTuner, OneCoreStaysAtOne) {
  ThreadTuner tuner(1);
  Outcome o = drive(tuner, 100, [](int, int) { return 1.0; });
  EXPECT_EQ(o.steps_at[1], 100);
}
