#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "test_models.hpp"
#include "vibwalk/physics/joint_angles.hpp"
#include "vibwalk/physics/physics_world.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

namespace {

/// A rod on a ball joint at its proximal end, hanging from a fixed anchor, no gravity.
Model ball_rod() {
  Model m = test::pendulum();
  m.simulation.gravity = 0;
  m.joints[0] = test::joint(m, "ball", JointType::ball, 0, 1, Eigen::Vector3d::Zero());
  m.joints[0].coords[1].axis = -Eigen::Vector3d::UnitX();  // a mirrored axis
  return m;
}

}  // namespace

TEST(Passive, MobilityIsTheInverseCoordinateInertia) {
  const Model m = ball_rod();
  PhysicsOptions o;
  o.root_held = true;
  o.build_platform = false;
  o.gravity = 0;
  PhysicsWorld w(m, o);
  JointAngles q = zero_angles(m);
  q[0] = {0.4, 0.3, -0.5};
  w.set_pose(forward_kinematics(m, q, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()), q);
  w.step(1e-3);  // Bullet's articulated inertias exist after a step
  BodyState s = BodyState::zeros(m);
  w.read_state(1e-3, s);
  std::vector<std::vector<double>> mob;
  w.coordinate_mobility(s, mob);
  // Coordinate mass matrix M_q = J^T I_P J, I_P the rod's inertia about the pivot in the
  // parent frame.
  const Segment& rod = m.segments[1];
  const Eigen::Vector3d d = -rod.proximal();
  const Eigen::Matrix3d I_C =
      Eigen::Matrix3d(rod.inertia.asDiagonal()) +
      rod.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  const Eigen::Matrix3d R_PC = s.segments[0].pose.R_WB.transpose() * s.segments[1].pose.R_WB;
  std::vector<double> qs(3);
  for (size_t i = 0; i < 3; ++i) qs[i] = s.joints[0][i].angle;
  const Eigen::Matrix3d J = coordinate_jacobian(m.joints[0], qs);
  const Eigen::Matrix3d Mq = J.transpose() * R_PC * I_C * R_PC.transpose() * J;
  const Eigen::Matrix3d Minv = Mq.inverse();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(mob[0][i], Minv(i, i), 1e-6 * Minv(i, i)) << i;
}

TEST(Passive, StiffSpringOnALightLinkIsStableAndSettles) {
  // Explicit: h sqrt(k / I) = 1e-3 sqrt(2e4 / 0.167) = 0.35 is fine, but with k = 2e6 it is
  // 3.5 (> 2, an explicit spring would blow up). The implicit moments settle it.
  Model m = test::pendulum();
  m.simulation.gravity = 0;
  m.joints[0].stiffness = 2e6;
  m.joints[0].damping = 50;
  m.joints[0].coords[0].rest_deg = 10;
  SimulationOptions o;
  o.root_held = true;
  o.build_platform = false;
  Simulation sim(m, o);
  ASSERT_TRUE(sim.run_until(2.0)) << sim.stop_message();
  const CoordinateState& c = sim.state().joints[0][0];
  EXPECT_NEAR(c.angle * 180 / M_PI, 10.0, 0.05);
  EXPECT_LT(std::fabs(c.rate), 1e-3);
}

TEST(Passive, SpringAndDamperOfAHeavyLinkAreExact) {
  // A 2 kg rod, k = 20 N m/rad: h^2 k m = 1.2e-4, the implicit spring is the explicit one
  // within that; the recorded passive torque is -k (q - q_rest + h qdot) - c qdot over
  // (1 + h (c + h k) m).
  Model m = test::pendulum();
  m.simulation.gravity = 0;
  m.joints[0].stiffness = 20;
  m.joints[0].damping = 0.5;
  SimulationOptions o;
  o.root_held = true;
  o.build_platform = false;
  o.initial_angles = zero_angles(m);
  o.initial_angles[0][0] = 0.2;
  Simulation sim(m, o);
  ASSERT_TRUE(sim.step());
  // First step from rest: tau = -k q / (1 + h (c + h k) / I_pivot).
  const Segment& rod = m.segments[1];
  const double I = rod.inertia.z() + rod.mass * 0.25 * 0.25;
  EXPECT_NEAR(sim.state().joints[0][0].torque_passive,
              -20 * 0.2 / (1 + 1e-3 * (0.5 + 1e-3 * 20) / I), 1e-9);
  // Damped oscillation at omega = sqrt(k / I_pivot): compare the period.
  const double wd = std::sqrt(20 / I - std::pow(0.5 / (2 * I), 2));
  double prev = sim.state().joints[0][0].angle;
  std::vector<double> t0;
  while (sim.time() < 3.0) {
    ASSERT_TRUE(sim.step());
    const double a = sim.state().joints[0][0].angle;
    if (prev > 0 && a <= 0) t0.push_back(sim.time());
    prev = a;
  }
  ASSERT_GE(t0.size(), 3u);
  const double T = (t0.back() - t0.front()) / static_cast<double>(t0.size() - 1);
  EXPECT_NEAR(T, 2 * M_PI / wd, 0.01 * 2 * M_PI / wd);
}
