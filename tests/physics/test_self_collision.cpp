#include <gtest/gtest.h>

#include "test_models.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

namespace {

/// A pelvis with two thighs on ball joints hip_l and hip_r whose capsules overlap by 2 cm
/// (pivots 8 cm apart, radius 5 cm), hanging in zero gravity from a fixed pelvis.
Model overlapping_legs() {
  Model m = test::base_model("legs");
  m.simulation.gravity = 0;
  m.segments.push_back(test::capsule("pelvis", 0.08, 0.05, 10, Eigen::Vector3d::UnitZ()));
  m.segments.push_back(test::capsule("thigh_l", 0.4, 0.05, 7));
  m.segments.push_back(test::capsule("thigh_r", 0.4, 0.05, 7));
  m.joints.push_back(test::joint(m, "hip_l", JointType::ball, 0, 1, {0, -0.1, -0.04}));
  m.joints.push_back(test::joint(m, "hip_r", JointType::ball, 0, 2, {0, -0.1, 0.04}));
  return m;
}

double gap_after(bool self_collision, int* contacts) {
  const Model m = overlapping_legs();
  SimulationOptions o;
  o.root_held = true;
  o.build_platform = false;
  o.leg_self_collision = self_collision;
  Simulation sim(m, o);
  *contacts = 0;
  for (int i = 0; i < 200; ++i) {
    EXPECT_TRUE(sim.step()) << sim.stop_message();
    *contacts = std::max(*contacts, sim.state().self_contact_points);
  }
  const BodyState& s = sim.state();
  return s.segments[2].pose.p_W.z() - s.segments[1].pose.p_W.z();
}

}  // namespace

TEST(SelfCollision, LegsPassThroughEachOtherUnlessEnabled) {
  int contacts = 0;
  const double gap_off = gap_after(false, &contacts);
  EXPECT_EQ(contacts, 0);
  EXPECT_NEAR(gap_off, 0.08, 1e-9);  // nothing moves: no gravity, no contact
  const double gap_on = gap_after(true, &contacts);
  EXPECT_GT(contacts, 0);
  EXPECT_GT(gap_on, 0.09);  // pushed apart (never into the pelvis: joined by a joint)
}
