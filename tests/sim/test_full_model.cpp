#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model_files.hpp"
#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

namespace {

using test::deleva;

/// Stiff passive joints that hold the standing pose: k and c from the child segment's
/// inertia about the pivot I_c, k = min(kMax, 0.2 I_c / h^2) keeps h sqrt(k / I_c) < 0.45.
Model stiff(const Model& base, double h) {
  Model m = base;
  for (Joint& j : m.joints) {
    if (j.dof() == 0) continue;
    const Segment& c = m.segments[static_cast<size_t>(j.child_index)];
    const double I = c.inertia.maxCoeff() + c.mass * j.child_position.squaredNorm();
    j.stiffness = std::min(3000.0, 0.2 * I / (h * h));
    j.damping = std::min(60.0, 0.1 * I / h);
  }
  return m;
}

}  // namespace

TEST(FullModel, MassCentreOfMassAndHeight) {
  const Model& m = deleva();
  Simulation sim(m);
  const double bullet_mass = sim.physics().bullet_mass();
  EXPECT_NEAR(bullet_mass, m.total_mass(), 1e-4);
  EXPECT_NEAR(m.total_mass(), m.subject.mass_total(), 1e-9);
  const std::vector<SegmentPose> pose = standing_pose(m, zero_angles(m));
  EXPECT_LT((sim.state().com_W - centre_of_mass(m, pose)).norm(), 1e-9);
  std::vector<SegmentPose> got;
  for (const SegmentState& s : sim.state().segments) got.push_back(s.pose);
  std::printf("deleva_male: %d Bullet links, %d dof, mass %.4f kg, height %.4f m\n",
              sim.physics().bullet_link_count(), sim.physics().bullet_dof_count(), bullet_mass,
              standing_height(m, got));
  EXPECT_NEAR(standing_height(m, got), m.subject.height, 0.03 * m.subject.height);
  EXPECT_NEAR(lowest_point(m, got), 0.0, 1e-9);
}

TEST(FullModel, InitialAnglesAndPosesReadBackExactly) {
  const Model& m = deleva();
  JointAngles q = zero_angles(m);
  std::string unknown;
  ASSERT_TRUE(set_angles_deg(m,
                             {{"knee_l.flex", 20},
                              {"hip_r.abd", 8},
                              {"hip_r.flex", -15},
                              {"ankle_l.flex", 10},
                              {"ankle_l.abd", -5},
                              {"ankle_l.rot", 4},
                              {"shoulder_r.flex", 30},
                              {"shoulder_r.abd", 20},
                              {"shoulder_r.rot", -10},
                              {"lumbar.flex", 5}},
                             q, &unknown))
      << unknown;
  SimulationOptions o;
  o.initial_angles = q;
  Simulation sim(m, o);
  EXPECT_EQ(sim.physics().bullet_dof_count(), m.dof());
  const std::vector<SegmentPose> pose = standing_pose(m, q);
  for (size_t i = 0; i < m.segments.size(); ++i) {
    EXPECT_LT((sim.state().segments[i].pose.p_W - pose[i].p_W).norm(), 1e-12) << i;
    EXPECT_LT((sim.state().segments[i].pose.R_WB - pose[i].R_WB).norm(), 1e-12) << i;
  }
  for (size_t j = 0; j < m.joints.size(); ++j) {
    if (m.joints[j].dof() == 0) continue;
    for (size_t i = 0; i < q[j].size(); ++i)
      EXPECT_NEAR(sim.state().joints[j][i].angle, q[j][i], 1e-12) << m.joints[j].name << i;
  }
}

TEST(FullModel, StandsOnAStillPlatformWithStiffJoints) {
  const double h = deleva().simulation.substep;
  const Model m = stiff(deleva(), h);
  Simulation sim(m);
  const double com_y0 = sim.state().com_W.y();
  double worst_pen = 0;
  while (sim.time() < 2.0) {
    ASSERT_TRUE(sim.step()) << sim.stop_message();
    if (sim.time() > 0.2) worst_pen = std::max(worst_pen, sim.state().max_penetration);
  }
  const BodyState& s = sim.state();
  std::printf(
      "standing 2 s: max penetration %.3g mm, COM moved %.3g mm, GRF y %.1f N (weight %.1f N)\n",
      worst_pen * 1e3, (s.com_W.y() - com_y0) * 1e3,
      s.feet[kLeft].force_W.y() + s.feet[kRight].force_W.y(), m.total_mass() * 9.81);
  EXPECT_LT(worst_pen, 5e-3);
  EXPECT_GT(s.feet[kLeft].points, 0);
  EXPECT_GT(s.feet[kRight].points, 0);
  const double weight = m.total_mass() * 9.81;
  EXPECT_NEAR(s.feet[kLeft].force_W.y() + s.feet[kRight].force_W.y(), weight, 0.05 * weight);
  EXPECT_NEAR(s.com_W.y(), com_y0, 0.05);
  EXPECT_LT(s.com_v_W.norm(), 0.05);
}

TEST(FullModel, GroundReactionsCarryTheBodysMomentumOnAVibratingPlatform) {
  // The stiff body on 5 mm at 1.5 Hz rocks from foot to foot (a rigid doll, no balance
  // control); whatever it does, the feet's ground reactions and gravity are the only
  // external forces: M (v_com(T) - v_com(0)) = sum over steps of (GRF_L + GRF_R - M g) h.
  const double h = deleva().simulation.substep;
  const Model m = stiff(deleva(), h);
  SimulationOptions o;
  o.platform_motion = PlatformMotion::sine(0.005, 1.5, -90);
  Simulation sim(m, o);
  const double M = m.total_mass();
  const Eigen::Vector3d v0 = sim.state().com_v_W;
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  while (sim.time() < 2.0) {
    ASSERT_TRUE(sim.step()) << sim.stop_message();
    const BodyState& s = sim.state();
    impulse += (s.feet[kLeft].force_W + s.feet[kRight].force_W) * h;
    impulse.y() -= M * 9.81 * h;
  }
  const Eigen::Vector3d dp = M * (sim.state().com_v_W - v0);
  std::printf("momentum change %.4f %.4f %.4f N s, GRF + gravity impulse %.4f %.4f %.4f N s\n",
              dp.x(), dp.y(), dp.z(), impulse.x(), impulse.y(), impulse.z());
  EXPECT_LT((dp - impulse).norm(), 1e-3 * M * 9.81 * 2.0 * 1e-2);
}

TEST(FullModel, CollapsesWithoutStiffnessAndNeverHoldsNaN) {
  Model m = deleva();
  for (Joint& j : m.joints) j.stiffness = 0;
  Simulation sim(m);
  const double com_y0 = sim.state().com_W.y();
  while (sim.time() < 3.0) {
    ASSERT_TRUE(sim.step()) << sim.stop_message();
    ASSERT_TRUE(sim.state().com_W.allFinite());
  }
  EXPECT_LT(sim.state().com_W.y(), 0.5 * com_y0);
  EXPECT_LT(sim.state().com_v_W.norm(), 0.5);
}

TEST(FullModel, AJointLimitWithoutARowReadsNoTorque) {
  // A revolute limit makes its rows at the start of a step, only while its coordinate is at
  // or beyond a bound, and Bullet writes a row's impulse back only when the row exists. The
  // limit torque read after a step that started strictly inside the bounds must be 0: before
  // the impulses were reset each step, the default scenario's left knee kept reading the
  // 14.7 N m of its first step for the whole run. The unactuated body collapses onto the
  // platform, so limits come and go (checked: rows act, and stop acting, on several joints).
  const Model* m = &deleva();
  Simulation sim(*m, SimulationOptions{});
  std::vector<std::vector<double>> before(m->joints.size());
  int checked = 0, acting = 0;
  auto angles = [&] {
    for (size_t j = 0; j < m->joints.size(); ++j) {
      before[j].clear();
      for (const CoordinateState& c : sim.state().joints[j]) before[j].push_back(c.angle);
    }
  };
  angles();
  while (sim.time() < 1.0) {
    ASSERT_TRUE(sim.step()) << sim.stop_message();
    for (size_t j = 0; j < m->joints.size(); ++j) {
      const Joint& joint = m->joints[j];
      if (joint.dof() == 0 || joint.dof() > 2) continue;  // ball joints: CoordinateLimit
      for (size_t i = 0; i < joint.coords.size(); ++i) {
        const double lo = joint.coords[i].lo_deg * M_PI / 180,
                     hi = joint.coords[i].hi_deg * M_PI / 180;
        const double q = before[j][i];
        const double torque = sim.state().joints[j][i].torque_limit;
        if (q > lo && q < hi) {
          EXPECT_EQ(torque, 0.0) << joint.name << "." << joint.coords[i].name
                                 << " at t = " << sim.time() << " s, angle " << q << " rad";
          ++checked;
        } else if (torque != 0) {
          ++acting;
        }
      }
    }
    angles();
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(acting, 10);
}
