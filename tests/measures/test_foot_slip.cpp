// Slip and lift-off per foot (issue 18) on samples worked by hand: FootSlip alone, then
// through StandingMeasures on the default model's standing pose with one foot moved.
#include <gtest/gtest.h>

#include "model_files.hpp"
#include "standing_state.hpp"
#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/sim/measures/foot_slip.hpp"
#include "vibwalk/sim/measures/standing_measures.hpp"

namespace vibwalk::measures {
namespace {

TEST(FootSlip, LoadedSlidingAndUnloadedTimeByHand) {
  FootSlip f(100.0);  // loaded above 100 N
  // Loaded stretch 1 from (0, 0): 5 mm at t = 0.01 (3-4-5 triangle).
  f.add(0.00, {0.000, 0.000}, 500);
  f.add(0.01, {0.003, 0.004}, 500);
  // Unloaded for (0.01, 0.03]: 0.02 s, moving 14 mm (not slip: the foot is not loaded).
  f.add(0.02, {0.006, 0.000}, 50);
  f.add(0.03, {0.020, 0.000}, 0);
  // Loaded stretch 2 from (0.020, 0.001): 3 mm, then (6, 8) mm = 10 mm from its start.
  f.add(0.04, {0.020, 0.001}, 150);
  f.add(0.05, {0.020, 0.004}, 150);
  f.add(0.06, {0.026, 0.009}, 101);
  // Exactly the threshold is unloaded: (0.06, 0.08] adds 0.02 s.
  f.add(0.08, {0.026, 0.009}, 100);
  EXPECT_NEAR(f.slip_max(), 0.010, 1e-15);
  EXPECT_NEAR(f.unloaded_time(), 0.04, 1e-15);
}

TEST(FootSlip, NeverLoadedHasNoSlipAndEveryIntervalUnloaded) {
  FootSlip f(10.0);
  f.add(1.0, {0, 0}, 0);
  f.add(1.5, {0.3, 0}, 5);
  f.add(1.75, {0.6, 0}, 10);
  EXPECT_EQ(f.slip_max(), 0.0);
  EXPECT_DOUBLE_EQ(f.unloaded_time(), 0.75);
}

TEST(StandingMeasuresSlip, RightFootSlidesSixMillimetresUnderLoad) {
  const Model& m = test::deleva();
  const double weight = m.total_mass() * 9.81;
  const int foot_r = m.segment_index("foot_r");
  ASSERT_GE(foot_r, 0);
  StandingMeasures sm(m);
  const BodyState s0 = test::standing_state(m);
  // 11 samples 0.01 s apart on a platform moved 2 mm: the left foot carries 60% of the
  // weight and moves with the platform; the right foot carries 40% and slides 0.6 mm per
  // sample relative to the platform along z, for 6 mm; then two samples at 5% (unloaded)
  // where it slides 20 mm more.
  for (int i = 0; i <= 12; ++i) {
    BodyState s = s0;
    s.time = 0.01 * i;
    s.platform.z = 0.002;
    for (auto& g : s.segments) g.pose.p_W.z() += 0.002;
    s.com_W.z() += 0.002;
    const double slide = i <= 10 ? 0.0006 * i : 0.006 + 0.01 * (i - 10);
    s.segments[static_cast<size_t>(foot_r)].pose.p_W.z() += slide;
    s.feet[kLeft].force_W.y() = 0.6 * weight;
    s.feet[kRight].force_W.y() = (i <= 10 ? 0.4 : 0.05) * weight;
    sm.add(s);
  }
  const StandingSummary o = sm.summary();
  EXPECT_EQ(o.feet[kLeft].slip_max, 0.0);
  EXPECT_EQ(o.feet[kLeft].unloaded_time, 0.0);
  EXPECT_NEAR(o.feet[kRight].slip_max, 0.006, 1e-12);
  EXPECT_NEAR(o.feet[kRight].unloaded_time, 0.02, 1e-12);
  EXPECT_TRUE(o.slipped);  // 6 mm > 5 mm
}

TEST(StandingMeasuresSlip, FourMillimetresIsNotSlipped) {
  const Model& m = test::deleva();
  const int foot_l = m.segment_index("foot_l");
  StandingMeasures sm(m);
  const BodyState s0 = test::standing_state(m);
  for (int i = 0; i <= 4; ++i) {
    BodyState s = s0;
    s.time = 0.01 * i;
    s.segments[static_cast<size_t>(foot_l)].pose.p_W.x() += 0.001 * i;
    s.feet[kLeft].force_W.y() = s.feet[kRight].force_W.y() = 0.5 * m.total_mass() * 9.81;
    sm.add(s);
  }
  const StandingSummary o = sm.summary();
  EXPECT_NEAR(o.feet[kLeft].slip_max, 0.004, 1e-12);
  EXPECT_FALSE(o.slipped);
}

// slide_max integrates the contacts' velocity relative to the platform every substep:
// the left foot rolls (its segment moves 20 mm while the material under it moves with the
// platform), the right slides 0.1 m/s along z relative to a platform moving at 0.05 m/s for
// 0.1 s (10 mm). 1 ms substeps, a sample every 10.
TEST(StandingMeasuresSlip, SlideLeavesOutAFootRollingOverItsContact) {
  const Model& m = test::deleva();
  const int foot_l = m.segment_index("foot_l");
  MeasureOptions opt;
  opt.substep = 0.001;
  StandingMeasures sm(m, opt);
  const BodyState s0 = test::standing_state(m);
  for (int i = 0; i <= 100; ++i) {
    BodyState s = s0;
    s.time = 0.001 * i;
    s.platform.vz = 0.05;
    s.segments[static_cast<size_t>(foot_l)].pose.p_W.x() += 0.0002 * i;
    for (int side = 0; side < 2; ++side) {
      FootContact& c = s.feet[static_cast<size_t>(side)];
      c.force_W.y() = 0.5 * m.total_mass() * 9.81;
      c.points = 3;
      c.contact_v_W = Eigen::Vector3d(0, 0, side == kLeft ? 0.05 : 0.15);
    }
    sm.add_substep(s);
    if (i % 10 == 0) sm.add(s);
  }
  const StandingSummary o = sm.summary();
  EXPECT_NEAR(o.feet[kLeft].slip_max, 0.020, 1e-12);
  EXPECT_NEAR(o.feet[kLeft].slide_max, 0.0, 1e-15);
  // 100 substeps of 1 ms at 0.1 m/s after the first (which anchors the loaded stretch).
  EXPECT_NEAR(o.feet[kRight].slide_max, 0.010, 1e-12);
  EXPECT_EQ(o.feet[kRight].slip_max, 0.0);
  EXPECT_TRUE(o.slipped);
  EXPECT_TRUE(o.slid);
}

}  // namespace
}  // namespace vibwalk::measures
