// coordinate_mobility (the composite-rigid-body mass matrix and its Cholesky factor) against
// Bullet's own articulated-body solves, one per dof, on the full human body.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/physics/joint_angles.hpp"
#include "vibwalk/physics/physics_world.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

namespace {

Model human(const std::string& file) {
  Diagnostics diag;
  const auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/" + file, diag);
  EXPECT_TRUE(m) << diag.format();
  return *m;
}

/// Every coordinate's mobility from the two methods, relative difference, and how many
/// coordinates have a nonzero value.
void expect_same(PhysicsWorld& w, const BodyState& s, int* nonzero) {
  std::vector<std::vector<double>> fast, slow;
  w.coordinate_mobility(s, fast);
  w.coordinate_mobility_by_solves(s, slow);
  ASSERT_EQ(fast.size(), slow.size());
  *nonzero = 0;
  for (size_t j = 0; j < fast.size(); ++j) {
    ASSERT_EQ(fast[j].size(), slow[j].size()) << j;
    for (size_t i = 0; i < fast[j].size(); ++i) {
      EXPECT_NEAR(fast[j][i], slow[j][i], 1e-9 * std::fabs(slow[j][i])) << j << " " << i;
      if (slow[j][i] > 0) ++*nonzero;
    }
  }
}

/// `check(simulation)` after 0.3 s of the full body standing on the platform moving at
/// 20 mm, 2 Hz.
template <class Check>
void after_standing(const Check& check) {
  const Model m = human("deleva_male.xml");
  SimulationOptions o;
  o.platform_motion = PlatformMotion::sine(0.02, 2.0, 0);
  Simulation sim(m, o);
  ASSERT_TRUE(sim.run_until(0.3)) << sim.stop_message();
  check(sim);
}

/// `check(world, trial)` at three random poses of the HAB/HAD body in the air (angles
/// uniform in +-0.5 rad, a tilted root), from `seed`.
template <class Check>
void at_random_poses(unsigned seed, const Eigen::Vector3d& axis, const Eigen::Vector3d& root,
                     const Check& check) {
  const Model hh = human("deleva_male_hab_had.xml");
  PhysicsOptions po;
  po.build_platform = false;
  PhysicsWorld w(hh, po);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int trial = 0; trial < 3; ++trial) {
    JointAngles q = zero_angles(hh);
    for (auto& joint : q)
      for (double& a : joint) a = u(rng);
    const Eigen::Matrix3d R(Eigen::AngleAxisd(u(rng), axis.normalized()));
    w.set_pose(forward_kinematics(hh, q, root, R), q);
    check(w, trial);
  }
}

}  // namespace

TEST(MassMatrix, MobilityMatchesBulletsSolvesInAStandingRun) {
  // Free root, contacts, the platform moving, muscles and joint PD: after 0.3 s and at
  // every 10th step of the next 0.1 s.
  const Model m = human("deleva_male.xml");
  SimulationOptions o;
  o.platform_motion = PlatformMotion::sine(0.02, 2.0, 0);
  Simulation sim(m, o);
  ASSERT_TRUE(sim.run_until(0.3)) << sim.stop_message();
  for (int k = 0; k < 10; ++k) {
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(sim.step());
    int nonzero = 0;
    expect_same(sim.physics(), sim.state(), &nonzero);
    EXPECT_GE(nonzero, 30);  // every coordinate of the 27 joints that is not locked
  }
}

TEST(MassMatrix, MobilityMatchesAtRandomPosesOfTheHabHadBody) {
  // A floating body in the air at random joint angles within +-0.5 rad, before any step
  // (set_pose's pose) and after one.
  const Model m = human("deleva_male_hab_had.xml");
  PhysicsOptions o;
  o.build_platform = false;
  PhysicsWorld w(m, o);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int trial = 0; trial < 3; ++trial) {
    JointAngles q = zero_angles(m);
    for (auto& joint : q)
      for (double& a : joint) a = u(rng);
    const Eigen::Matrix3d R(Eigen::AngleAxisd(u(rng), Eigen::Vector3d(1, 2, 3).normalized()));
    w.set_pose(forward_kinematics(m, q, Eigen::Vector3d(0, 0, 2), R), q);
    BodyState s = BodyState::zeros(m);
    w.read_state(1e-3, s);
    int nonzero = 0;
    expect_same(w, s, &nonzero);
    EXPECT_GE(nonzero, 30);
    w.step(1e-3);
    w.read_state(1e-3, s);
    expect_same(w, s, &nonzero);
  }
}

TEST(MassMatrix, ContactResponseMatchesBulletsSolvesInAStandingRun) {
  // PhysicsOptions::factored_contacts: M^-1 j from the factor against Bullet's
  // articulated-body pass, for random rows over every dof (the floating base's included),
  // after 0.3 s of standing on the moving platform and at random poses in the air.
  const Model m = human("deleva_male.xml");
  SimulationOptions o;
  o.platform_motion = PlatformMotion::sine(0.02, 2.0, 0);
  Simulation sim(m, o);
  ASSERT_TRUE(sim.run_until(0.3)) << sim.stop_message();
  EXPECT_LT(sim.physics().contact_response_mismatch(1, 20), 1e-10);

  at_random_poses(11, {3, 1, 2}, {0.4, 0.9, -0.3}, [](PhysicsWorld& w, int trial) {
    const double mismatch = w.contact_response_mismatch(static_cast<unsigned>(trial), 10);
    EXPECT_LT(mismatch, 1e-10) << trial;
    EXPECT_GT(mismatch, 0.0) << trial;  // two computations, not one
  });
}

TEST(MassMatrix, ContactJacobianMatchesBulletsInAStandingRunAndAtRandomPoses) {
  // The row-space contact rows' Jacobians (MultibodyInertia::contact_jacobian, from the
  // factor's dof axes) against Bullet's fillContactJacobianMultiDof: random bodies, points
  // and directions, after 0.3 s of standing on the moving platform and at random poses in
  // the air; the same zeros, and the entries to 1e-12 of the largest (measured: 5.2e-16
  // standing). The base's lever arm taken about the world origin instead of the base's COM
  // gives 1.05 (checked).
  after_standing(
      [](Simulation& sim) { EXPECT_LT(sim.physics().contact_jacobian_mismatch(3, 50), 1e-12); });

  at_random_poses(5, {1, 2, 3}, {0.2, 1.1, 0.4}, [](PhysicsWorld& w, int trial) {
    EXPECT_LT(w.contact_jacobian_mismatch(static_cast<unsigned>(trial), 50), 1e-12) << trial;
  });
}

TEST(MassMatrix, AccelerationsMatchBulletsArticulatedPass) {
  // The factored forward dynamics (MultibodyInertia::accelerations: a Newton-Euler pass for
  // the bias forces, then the L^T L factor) against Bullet's articulated-body pass, with
  // random rates, joint torques and body forces, after 0.3 s of standing on the moving
  // platform and at random poses in the air: to 1e-10 of the largest acceleration
  // (measured: 3.6e-14 standing). Without the bodies' w x I w (gyroscopic_term false) they
  // part by 2.3e-4 (checked below).
  after_standing([](Simulation& sim) {
    const double mismatch = sim.physics().forward_dynamics_mismatch(3, 20);
    EXPECT_LT(mismatch, 1e-10);
    EXPECT_GT(mismatch, 0.0);  // two computations, not one
    EXPECT_GT(sim.physics().forward_dynamics_mismatch(3, 20, false), 1e-4);
  });
  at_random_poses(5, {1, 2, 3}, {0.2, 1.1, 0.4}, [](PhysicsWorld& w, int trial) {
    EXPECT_LT(w.forward_dynamics_mismatch(static_cast<unsigned>(trial), 20), 1e-10) << trial;
  });
}
