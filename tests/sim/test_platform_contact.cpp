#include <gtest/gtest.h>

#include <cmath>

#include "test_models.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

TEST(PlatformContact, PlatformFollowsItsPrescription) {
  const Model m = test::foot_block();
  SimulationOptions o;
  o.platform_motion = PlatformMotion::sine(0.02, 1.5, 20);
  o.platform_motion.with_roll({{1.0, 0.7, 0}});
  Simulation sim(m, o);
  double worst = 0, worst_roll = 0;
  while (sim.time() < 1.0) {
    ASSERT_TRUE(sim.step()) << sim.stop_message();
    const PlatformState want = o.platform_motion.at(sim.time());
    const PlatformState got = sim.physics().platform_pose();
    worst = std::max(worst, std::fabs(got.z - want.z));
    worst = std::max(worst, std::fabs(sim.state().platform.z - want.z));
    worst_roll = std::max(worst_roll, std::fabs(got.roll - want.roll));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_roll, 1e-9);
}

TEST(PlatformContact, BlockRestsWithItsWeightOnThePlatform) {
  const Model m = test::foot_block();
  Simulation sim(m);
  ASSERT_TRUE(sim.run_until(1.0)) << sim.stop_message();
  const FootContact& f = sim.state().feet[kLeft];
  EXPECT_NEAR(f.force_W.y(), 5.0 * 9.81, 0.01 * 5.0 * 9.81);
  EXPECT_NEAR(f.force_W.x(), 0.0, 0.05);
  EXPECT_NEAR(f.force_W.z(), 0.0, 0.05);
  EXPECT_GE(f.points, 3);
  EXPECT_LT(sim.state().max_penetration, 5e-3);
  // centre of pressure under the COM (tripod: heel at x=-0.1, pads at x=0.1)
  EXPECT_NEAR(f.cop_W.x(), sim.state().com_W.x(), 2e-3);
  EXPECT_NEAR(f.cop_W.z(), sim.state().com_W.z(), 2e-3);
  EXPECT_NEAR(f.cop_W.y(), 0.0, 5e-3);
}

TEST(PlatformContact, BlockFollowsTheMovingPlatformWithoutSlip) {
  Model m = test::foot_block();
  m.platform.friction = 1.0;
  SimulationOptions o;
  // 20 mm at 1.5 Hz, peak acceleration 0.02 (2 pi 1.5)^2 = 1.78 m/s^2; starting at rest
  // (phase -90 deg: z = -A cos wt) so the platform has no velocity jump at t = 0.
  o.platform_motion = PlatformMotion::sine(0.02, 1.5, -90);
  Simulation sim(m, o);
  double slip = 0, force_err = 0;
  int n = 0;
  while (sim.time() < 3.0) {
    ASSERT_TRUE(sim.step()) << sim.stop_message();
    const BodyState& s = sim.state();
    slip += std::fabs(s.segments[0].v_W.z() - s.platform.vz);
    // Friction is the only horizontal force: F_z = m a_z of the block.
    force_err += std::fabs(s.feet[kLeft].force_W.z() - 5.0 * s.segments[0].a_W.z());
    ++n;
  }
  EXPECT_LT(slip / n, 1e-3) << "mean slip [m/s]";
  EXPECT_LT(force_err / n, 0.05 * 5.0 * 1.78) << "mean |F_z - m a_z| [N]";
}

// FootContact::contact_v_W is the velocity of the foot's material at its contacts: with
// friction 1 it moves with the platform; at friction 0.05 (mu g = 0.49 m/s^2 against a peak
// platform acceleration of 1.78 m/s^2) the platform slides under it, and contact_v_W is the
// block's own velocity, not the platform's.
TEST(PlatformContact, ContactVelocityIsTheFootsMaterialAtItsContacts) {
  for (const double friction : {1.0, 0.05}) {
    Model m = test::foot_block();
    m.platform.friction = friction;
    SimulationOptions o;
    o.platform_motion = PlatformMotion::sine(0.02, 1.5, -90);
    Simulation sim(m, o);
    double rel = 0, to_block = 0;
    int n = 0;
    while (sim.time() < 3.0) {
      ASSERT_TRUE(sim.step()) << sim.stop_message();
      const BodyState& s = sim.state();
      const FootContact& f = s.feet[kLeft];
      ASSERT_GT(f.points, 0) << "t = " << s.time;
      rel += std::fabs(f.contact_v_W.z() - s.platform.vz);
      const SegmentState& g = s.segments[0];
      to_block += std::fabs(f.contact_v_W.z() - (g.v_W + g.w_W.cross(f.cop_W - g.pose.p_W)).z());
      ++n;
    }
    if (friction == 1.0) {
      EXPECT_LT(rel / n, 1e-3) << "mean |v_contact - v_platform| [m/s]";
    } else {
      EXPECT_GT(rel / n, 0.05) << "mean |v_contact - v_platform| [m/s]";
    }
    EXPECT_LT(to_block / n, 1e-3) << "friction " << friction;
  }
}
