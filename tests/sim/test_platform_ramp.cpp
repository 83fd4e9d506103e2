// platform.ramp: the motion fades in over its first seconds without a step in position,
// velocity or acceleration, and is the plain motion after it (issue 19).
#include <gtest/gtest.h>

#include <cmath>

#include "vibwalk/sim/platform_motion.hpp"

using vibwalk::PlatformMotion;

TEST(PlatformRamp, StartsAtRestAndJoinsTheSine) {
  // Phase 90: the plain sine starts at its full amplitude with an acceleration step.
  const PlatformMotion plain = PlatformMotion::sine(0.005, 2, 90);
  PlatformMotion ramped = PlatformMotion::sine(0.005, 2, 90);
  ramped.with_ramp(1.0);
  EXPECT_EQ(ramped.ramp(), 1.0);
  const auto s0 = ramped.at(0);
  EXPECT_EQ(s0.z, 0.0);
  EXPECT_EQ(s0.vz, 0.0);
  EXPECT_EQ(s0.az, 0.0);
  for (double t : {1.0, 1.3, 4.0}) {
    EXPECT_NEAR(ramped.at(t).z, plain.at(t).z, 1e-15) << t;
    EXPECT_NEAR(ramped.at(t).vz, plain.at(t).vz, 1e-14) << t;
    EXPECT_NEAR(ramped.at(t).az, plain.at(t).az, 1e-12) << t;
  }
  // Continuous through the end of the ramp: just before and after t = 1 agree.
  const double e = 1e-7;
  EXPECT_NEAR(ramped.at(1 - e).az, ramped.at(1 + e).az, 1e-5);
  // Never more than the plain amplitude, and smaller inside the ramp.
  EXPECT_LT(std::abs(ramped.at(0.25).z), 0.005);
}

TEST(PlatformRamp, DerivativesMatchFiniteDifferences) {
  PlatformMotion m = PlatformMotion::sine(0.01, 1.5, 30);
  m.with_roll({{2.0, 1.0, 0}});
  m.with_ramp(0.8);
  const double h = 1e-6;
  for (double t : {0.05, 0.2, 0.4, 0.6, 0.79}) {
    const auto a = m.at(t - h), b = m.at(t + h), c = m.at(t);
    EXPECT_NEAR((b.z - a.z) / (2 * h), c.vz, 1e-7) << t;
    EXPECT_NEAR((b.vz - a.vz) / (2 * h), c.az, 1e-5) << t;
    EXPECT_NEAR((b.roll - a.roll) / (2 * h), c.roll_rate, 1e-7) << t;
    EXPECT_NEAR((b.roll_rate - a.roll_rate) / (2 * h), c.roll_acc, 1e-5) << t;
  }
}

TEST(PlatformRamp, ZeroIsNoRamp) {
  PlatformMotion m = PlatformMotion::sine(0.005, 2, 90);
  m.with_ramp(0);
  EXPECT_EQ(m.at(0).z, 0.005);
}
