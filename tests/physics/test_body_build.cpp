#include <gtest/gtest.h>

#include "test_models.hpp"
#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/physics/physics_world.hpp"

using namespace vibwalk;

namespace {

/// trunk -> (ball) upper -> (double hinge) middle -> (hinge) lower, plus a locked sphere.
Model chain() {
  Model m = test::base_model("chain");
  m.segments.push_back(test::capsule("trunk", 0.5, 0.1, 20));
  m.segments.push_back(test::capsule("upper", 0.3, 0.04, 2));
  m.segments.push_back(test::capsule("middle", 0.3, 0.04, 1.5));
  m.segments.push_back(test::capsule("lower", 0.2, 0.03, 1));
  m.segments.push_back(test::sphere("tip", 0.02, 0));
  m.joints.push_back(test::joint(m, "ball", JointType::ball, 0, 1, m.segments[0].distal()));
  m.joints.push_back(
      test::joint(m, "double", JointType::double_hinge, 1, 2, m.segments[1].distal()));
  m.joints.push_back(test::joint(m, "hinge", JointType::hinge, 2, 3, m.segments[2].distal()));
  Joint tip = test::joint(m, "tip", JointType::fixed, 3, 4, m.segments[3].distal());
  tip.locked = true;
  tip.child_position = Eigen::Vector3d::Zero();
  m.joints.push_back(tip);
  return m;
}

}  // namespace

TEST(BodyBuild, LinksAndDegreesOfFreedom) {
  const Model m = chain();
  PhysicsOptions o;
  o.build_platform = false;
  PhysicsWorld w(m, o);
  // ball 1 link, double hinge 2 (one massless), hinge 1, the locked zero-mass tip merged.
  EXPECT_EQ(w.bullet_link_count(), 4);
  EXPECT_EQ(w.bullet_dof_count(), 3 + 2 + 1);
  EXPECT_EQ(w.host_segment(4), 3);
}

TEST(BodyBuild, PoseAndAnglesReadBackEqualForwardKinematics) {
  const Model m = chain();
  PhysicsOptions o;
  o.build_platform = false;
  PhysicsWorld w(m, o);
  JointAngles q = zero_angles(m);
  q[0] = {0.3, -0.2, 0.5};
  q[1] = {0.6, 0.25};
  q[2] = {-0.8};
  const Eigen::Matrix3d R0 =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const std::vector<SegmentPose> pose = forward_kinematics(m, q, Eigen::Vector3d(0.1, 1, 0.2), R0);
  w.set_pose(pose, q);
  BodyState s = BodyState::zeros(m);
  w.read_state(1e-3, s);
  for (size_t i = 0; i < m.segments.size(); ++i) {
    EXPECT_LT((s.segments[i].pose.p_W - pose[i].p_W).norm(), 1e-12) << m.segments[i].name;
    EXPECT_LT((s.segments[i].pose.R_WB - pose[i].R_WB).norm(), 1e-12) << m.segments[i].name;
  }
  for (size_t j = 0; j < 3; ++j)
    for (size_t i = 0; i < q[j].size(); ++i)
      EXPECT_NEAR(s.joints[j][i].angle, q[j][i], 1e-12) << m.joints[j].name << i;
}

TEST(BodyBuild, RejectsANonOrthogonalBall) {
  Model m = chain();
  m.joints[0].coords[1].axis = Eigen::Vector3d(1, 1, 0).normalized();
  PhysicsOptions o;
  o.build_platform = false;
  try {
    PhysicsWorld w(m, o);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "joint ball: ball joint axes must be orthonormal");
  }
}
