// The fixed-substep clock: the substep count depends on the simulated time, not on how
// the frames were timed; a slow frame is capped and reported.
#include <gtest/gtest.h>

#include <vector>

#include "step_clock.hpp"

namespace vibwalk::app {
namespace {

long run(const std::vector<double>& frames, double rtf, double h = 1e-3, long cap = 100000) {
  StepClock c(h, cap);
  long n = 0;
  for (double dt : frames) n += c.advance(dt, rtf);
  EXPECT_EQ(n, c.steps());
  return n;
}

TEST(StepClock, SameSimulatedTimeSameSubstepsWhateverTheFrames) {
  std::vector<double> even(60, 1.0 / 60), tiny(10000, 1e-4), uneven;
  for (double dt : {0.013, 0.2, 0.0017, 0.31, 0.07, 0.1653, 0.24}) uneven.push_back(dt);
  EXPECT_EQ(run(even, 1.0), 1000);
  EXPECT_EQ(run(tiny, 1.0), 1000);
  EXPECT_EQ(run(uneven, 1.0), 1000);
  EXPECT_EQ(run({1.0}, 1.0), 1000);
  // Real-time factor 0.5 and a 0.5 ms substep: 1 s of wall time is 0.5 s simulated.
  EXPECT_EQ(run(even, 0.5, 5e-4), 1000);
  EXPECT_EQ(run(uneven, 0.5, 5e-4), 1000);
  EXPECT_EQ(run(tiny, 0.25, 5e-4), 500);
}

TEST(StepClock, PartialSubstepsWaitForTheNextFrame) {
  StepClock c(1e-3);
  EXPECT_EQ(c.advance(0.0004, 1.0), 0);
  EXPECT_EQ(c.advance(0.0004, 1.0), 0);
  EXPECT_EQ(c.advance(0.0004, 1.0), 1);  // 1.2 ms wanted
  EXPECT_EQ(c.advance(0.0009, 1.0), 1);  // 2.1 ms
  EXPECT_NEAR(c.time(), 2e-3, 1e-15);
  EXPECT_EQ(c.advance(0.01, 0.0), 0);  // paused
  EXPECT_EQ(c.advance(-1.0, 1.0), 0);
  EXPECT_EQ(c.steps(), 2);
}

TEST(StepClock, SlowFrameIsCappedAndReported) {
  StepClock c(1e-3, 100);
  EXPECT_EQ(c.advance(1.0, 1.0), 100);
  EXPECT_TRUE(c.behind());
  EXPECT_NEAR(c.dropped(), 0.9, 1e-12);
  // The dropped time is not made up later: the next normal frame takes its own share.
  EXPECT_EQ(c.advance(0.02, 1.0), 20);
  EXPECT_FALSE(c.behind());
  EXPECT_EQ(c.steps(), 120);
  c.reset(5e-4);
  EXPECT_EQ(c.steps(), 0);
  EXPECT_EQ(c.advance(0.01, 1.0), 20);
}

}  // namespace
}  // namespace vibwalk::app
