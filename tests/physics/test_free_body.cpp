#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_models.hpp"
#include "vibwalk/physics/physics_world.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

TEST(FreeBody, CentreOfMassFallsAtG) {
  const Model m = test::free_capsule();
  SimulationOptions o;
  o.build_platform = false;
  Simulation sim(m, o);
  const double y0 = sim.state().com_W.y();
  ASSERT_TRUE(sim.run_until(0.5));
  const double t = sim.time();
  // Semi-implicit Euler: v_n = -g t_n exactly, y_n = y0 - g h^2 n (n + 1) / 2.
  EXPECT_NEAR(sim.state().com_v_W.y(), -9.81 * t, 1e-9);
  EXPECT_NEAR(sim.state().segments[0].a_W.y(), -9.81, 1e-6);
  const double n = std::round(t / sim.substep());
  EXPECT_NEAR(sim.state().com_W.y(), y0 - 9.81 * sim.substep() * sim.substep() * n * (n + 1) / 2,
              1e-9);
  EXPECT_NEAR(sim.state().com_W.y(), y0 - 0.5 * 9.81 * t * t, 9.81 * t * sim.substep());
  EXPECT_NEAR(sim.state().com_W.x(), 0.0, 1e-12);
}

namespace {

/// Relative drift of |L| about the COM after 1 s of torque-free spin.
double momentum_drift(double h) {
  Model m = test::free_capsule();
  m.simulation.gravity = 0;
  PhysicsOptions o;
  o.build_platform = false;
  o.gravity = 0;
  PhysicsWorld w(m, o);
  const Eigen::Vector3d omega(1, 2, 0.5);
  w.set_root_velocity(Eigen::Vector3d::Zero(), omega);
  BodyState s = BodyState::zeros(m);
  w.read_state(h, s);
  EXPECT_LT((s.segments[0].w_W - omega).norm(), 1e-12);
  const Eigen::Matrix3d I = m.segments[0].inertia.asDiagonal();
  auto L = [&](const BodyState& b) {
    const Eigen::Matrix3d& R = b.segments[0].pose.R_WB;
    return (R * I * R.transpose() * b.segments[0].w_W).norm();
  };
  const double L0 = L(s);
  const int n = static_cast<int>(std::lround(1.0 / h));
  for (int i = 0; i < n; ++i) w.step(h);
  w.read_state(h, s);
  return std::fabs(L(s) - L0) / L0;
}

}  // namespace

TEST(FreeBody, AngularMomentumIsConservedToFirstOrder) {
  const double d1 = momentum_drift(1e-3);
  const double d2 = momentum_drift(5e-4);
  std::printf("|L| drift over 1 s: %.3e at h = 1 ms, %.3e at 0.5 ms (ratio %.3f)\n", d1, d2,
              d1 / d2);
  EXPECT_LT(d1, 2e-3);
  EXPECT_GT(d1, 0.0);
  EXPECT_NEAR(d1 / d2, 2.0, 0.4) << "drift " << d1 << " at 1 ms, " << d2 << " at 0.5 ms";
}

namespace {
class KneePush : public Actuator {
 public:
  void apply(double, double, const BodyState&, BodyCommands& c) override {
    c.add_joint_torque(0, 0, 5.0);
  }
};
}  // namespace

TEST(FixedBase, ANonRootSegmentCanBeHeld) {
  // Hold the knee model's shank (not the root); the thigh, balanced above the knee, is
  // pushed off by a knee torque and falls about the held shank.
  const Model m = test::knee();
  SimulationOptions o;
  o.root_held = true;
  o.held_segment = 1;
  o.build_platform = false;
  o.initial_angles = zero_angles(m);
  o.initial_angles[0][0] = 30 * M_PI / 180;
  Simulation sim(m, o);
  KneePush push;
  sim.add_actuator(&push);
  const SegmentPose held0 = sim.state().segments[1].pose;
  const Eigen::Vector3d thigh0 = sim.state().segments[0].pose.p_W;
  double drift = 0, turn = 0;
  while (sim.time() < 1.0) {
    ASSERT_TRUE(sim.step()) << sim.stop_message();
    const SegmentPose& p = sim.state().segments[1].pose;
    drift = std::max(drift, (p.p_W - held0.p_W).norm());
    turn = std::max(turn, (p.R_WB - held0.R_WB).norm());
  }
  std::printf("held shank: max drift %.3g m, max rotation %.3g\n", drift, turn);
  EXPECT_LT(drift, 1e-3);
  EXPECT_LT(turn, 1e-2);
  EXPECT_GT((sim.state().segments[0].pose.p_W - thigh0).norm(), 0.01);  // the thigh moved
}
