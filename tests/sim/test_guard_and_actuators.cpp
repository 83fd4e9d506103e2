#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_models.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

namespace {

class PointPush : public Actuator {
 public:
  PointPush(int segment, Eigen::Vector3d r_B, Eigen::Vector3d f_W)
      : segment_(segment), r_B_(std::move(r_B)), f_W_(std::move(f_W)) {}
  void apply(double, double, const BodyState& s, BodyCommands& c) override {
    c.add_force(segment_, s.segments[static_cast<size_t>(segment_)].pose.point_W(r_B_), f_W_);
    ++calls;
  }
  void reset() override { calls = 0; }
  int calls = 0;

 private:
  int segment_;
  Eigen::Vector3d r_B_, f_W_;
};

SimulationOptions floating_without_platform() {
  SimulationOptions o;
  o.build_platform = false;
  return o;
}

}  // namespace

TEST(Actuators, PointForceGivesForceAndMomentAboutTheCom) {
  Model m = test::free_capsule();
  m.simulation.gravity = 0;
  Simulation sim(m, floating_without_platform());
  const Eigen::Vector3d r(0, 0.15, 0), F(2.0, 0, 1.0);
  PointPush push(0, r, F);
  sim.add_actuator(&push);
  ASSERT_TRUE(sim.step());
  const Segment& s = m.segments[0];
  const SegmentState& st = sim.state().segments[0];
  EXPECT_LT((st.a_W - F / s.mass).norm(), 1e-9);
  const Eigen::Vector3d alpha = s.inertia.cwiseInverse().cwiseProduct(r.cross(F));
  EXPECT_LT((st.alpha_W - alpha).norm(), 1e-9 * alpha.norm() + 1e-9);
  EXPECT_EQ(push.calls, 1);
  sim.reset();
  EXPECT_EQ(push.calls, 0);
}

TEST(Actuators, ForceOnAMergedSphereActsOnItsHost) {
  Model m = test::foot_block();
  m.simulation.gravity = 0;
  Simulation sim(m, floating_without_platform());
  const Eigen::Vector3d F(0, 0, 3.0);
  PointPush push(1, Eigen::Vector3d::Zero(), F);  // at the heel sphere's centre
  sim.add_actuator(&push);
  ASSERT_TRUE(sim.step());
  const Segment& foot = m.segments[0];
  const Eigen::Vector3d r = m.joints[0].position;  // heel centre from the foot's COM
  const SegmentState& st = sim.state().segments[0];
  EXPECT_LT((st.a_W - F / foot.mass).norm(), 1e-9);
  const Eigen::Vector3d alpha = foot.inertia.cwiseInverse().cwiseProduct(r.cross(F));
  EXPECT_LT((st.alpha_W - alpha).norm(), 1e-9 * alpha.norm());
}

TEST(Guard, StopsOnASpeedBoundAndKeepsTheLastGoodState) {
  const Model m = test::free_capsule();
  SimulationOptions o = floating_without_platform();
  o.guard.max_speed = 0.5;
  Simulation sim(m, o);
  EXPECT_FALSE(sim.run_until(1.0));
  EXPECT_TRUE(sim.stopped());
  // v = g t passes 0.5 m/s in the step to t = 0.051 s (9.81 * 0.051 = 0.50031)
  EXPECT_EQ(sim.stop_message(),
            "t = 0.051 s: segment capsule: speed 0.50031 m/s exceeds the bound 0.5 m/s");
  EXPECT_NEAR(sim.time(), 0.050, 1e-12);
  EXPECT_LE(sim.state().segments[0].v_W.norm(), 0.5);
  EXPECT_FALSE(sim.step());
  sim.reset();
  EXPECT_FALSE(sim.stopped());
  EXPECT_TRUE(sim.step());
}

TEST(Guard, NaNNeverReachesTheState) {
  const Model m = test::free_capsule();
  Simulation sim(m, floating_without_platform());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PointPush push(0, Eigen::Vector3d::Zero(), Eigen::Vector3d(nan, 0, 0));
  sim.add_actuator(&push);
  EXPECT_FALSE(sim.step());
  EXPECT_EQ(sim.stop_message(), "t = 0.001 s: segment capsule: state is not finite (NaN or inf)");
  EXPECT_TRUE(sim.state().segments[0].pose.p_W.allFinite());
  EXPECT_TRUE(sim.state().com_W.allFinite());
}

TEST(Guard, NamesAJointPastItsLimit) {
  const Model m = test::knee();
  SimulationOptions o;
  o.root_held = true;
  o.build_platform = false;
  o.initial_angles = zero_angles(m);
  o.initial_angles[0][0] = 120 * M_PI / 180;  // 30 deg past hi = 90
  Simulation sim(m, o);
  EXPECT_FALSE(sim.step());
  EXPECT_EQ(sim.stop_message().rfind("t = 0.001 s: joint knee.flex: angle 1", 0), 0u)
      << sim.stop_message();
  EXPECT_NE(sim.stop_message().find("deg is more than 20 deg outside its limits [0, 90] deg"),
            std::string::npos)
      << sim.stop_message();
}

namespace {

/// Equal and opposite forces between a point on the parent (thigh) and one on the child.
class MusclePair : public Actuator {
 public:
  void apply(double t, double, const BodyState& s, BodyCommands& c) override {
    const Eigen::Vector3d a = s.segments[0].pose.point_W({0.05, 0.1, 0.02});
    const Eigen::Vector3d b = s.segments[1].pose.point_W({0.04, 0.05, -0.03});
    const Eigen::Vector3d F = (a - b).normalized() * (200.0 + 100.0 * std::sin(10 * t));
    c.add_force(1, b, F);
    c.add_force(0, a, -F);
  }
};

/// Replays recorded generalized forces as joint torques.
class Replay : public Actuator {
 public:
  explicit Replay(const std::vector<std::vector<double>>* q) : q_(q) {}
  void apply(double, double, const BodyState&, BodyCommands& c) override {
    const std::vector<double>& q = (*q_)[step_++];
    for (size_t i = 0; i < q.size(); ++i) c.add_joint_torque(0, static_cast<int>(i), q[i]);
  }

 private:
  const std::vector<std::vector<double>>* q_;
  size_t step_ = 0;
};

void expect_same_motion(const Model& m) {
  SimulationOptions o;
  o.root_held = true;
  o.build_platform = false;
  o.initial_angles = zero_angles(m);
  o.initial_angles[0][0] = 0.5;
  Simulation a(m, o), b(m, o);
  MusclePair pair;
  a.add_actuator(&pair);
  std::vector<std::vector<double>> recorded;
  for (int i = 0; i < 300; ++i) {
    ASSERT_TRUE(a.step()) << a.stop_message();
    std::vector<double> q;
    for (const CoordinateState& c : a.state().joints[0]) q.push_back(c.torque_actuator);
    recorded.push_back(q);
  }
  EXPECT_GT(std::fabs(recorded[0][0]), 1.0);
  Replay replay(&recorded);
  b.add_actuator(&replay);
  for (int i = 0; i < 300; ++i) ASSERT_TRUE(b.step()) << b.stop_message();
  for (size_t i = 0; i < m.joints[0].coords.size(); ++i)
    EXPECT_NEAR(a.state().joints[0][i].angle, b.state().joints[0][i].angle, 1e-9) << i;
}

}  // namespace

TEST(Actuators, MuscleTorqueChannelIsTheGeneralizedForceOfPointForces) {
  // The point-force pair and its recorded joint torques drive the same motion (fixed base:
  // the parent's force does nothing), for a hinge and for a ball joint.
  const Model knee = test::knee();
  expect_same_motion(knee);
  Model ankle = test::knee();
  ankle.joints[0] = test::joint(ankle, "ankle", JointType::ball, 0, 1, ankle.segments[0].distal());
  ankle.joints[0].coords[1].axis = -Eigen::Vector3d::UnitX();
  expect_same_motion(ankle);
}
