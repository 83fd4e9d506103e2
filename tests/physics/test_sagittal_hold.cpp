// The root held in the sagittal plane (PhysicsOptions::sagittal_plane, scenario key
// test.sagittal_plane): a free capsule thrown with lateral, roll and yaw velocity keeps its
// lateral position, roll and yaw, while its forward, vertical and pitch motion is that of the
// same capsule thrown in the plane without the hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "test_models.hpp"
#include "vibwalk/physics/physics_world.hpp"

using namespace vibwalk;

namespace {

struct Track {
  double max_z = 0, max_roll = 0, max_yaw = 0;  ///< [m], [rad], [rad] largest magnitudes
  BodyState end;
};

/// Throws the capsule from rest pose with (v, w) and steps 1 s at 1 ms under gravity.
Track throw_capsule(bool hold, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  const Model m = test::free_capsule();
  PhysicsOptions o;
  o.build_platform = false;
  o.sagittal_plane = hold;
  PhysicsWorld world(m, o);
  const double h = 1e-3;
  world.set_root_velocity(v, w);
  Track t{0, 0, 0, BodyState::zeros(m)};
  world.read_state(h, t.end);
  const double start_z = t.end.segments[0].pose.p_W.z();
  for (int i = 0; i < 1000; ++i) {
    world.step(h);
    world.read_state(h, t.end);
    const Eigen::Matrix3d& R = t.end.segments[0].pose.R_WB;
    const Eigen::Vector3d e = R * Eigen::Vector3d::UnitZ();  // the rest pose's R is I
    t.max_z = std::max(t.max_z, std::fabs(t.end.segments[0].pose.p_W.z() - start_z));
    t.max_roll = std::max(t.max_roll, std::fabs(std::atan2(-e.y(), e.z())));
    t.max_yaw = std::max(t.max_yaw, std::fabs(std::atan2(e.x(), e.z())));
  }
  return t;
}

}  // namespace

TEST(SagittalHold, KeepsLateralPositionRollAndYawOfAThrownBody) {
  const Eigen::Vector3d v(1.0, 2.0, 0.5), w(2.0, 1.5, 3.0);  // [m/s], [rad/s]
  const Track held = throw_capsule(true, v, w);
  // Without the hold the same throw moves it 0.5 m sideways and tumbles it.
  const Track free = throw_capsule(false, v, w);
  EXPECT_GT(free.max_z, 0.4);
  EXPECT_GT(free.max_roll, 0.2);
  // With it: the rows remove the lateral, roll and yaw rates in the first step, before the
  // positions are integrated, so nothing moves out of the plane beyond rounding (measured:
  // 7e-55 m, 1e-21 rad, 2e-19 rad).
  std::printf("held: lateral %.3e m, roll %.3e rad, yaw %.3e rad at most over 1 s\n", held.max_z,
              held.max_roll, held.max_yaw);
  EXPECT_LT(held.max_z, 1e-12);
  EXPECT_LT(held.max_roll, 1e-12);
  EXPECT_LT(held.max_yaw, 1e-12);
  const SegmentState& s = held.end.segments[0];
  EXPECT_LT(std::fabs(s.pose.p_W.z()), 1e-6);
  EXPECT_LT(std::fabs(s.w_W.x()) + std::fabs(s.w_W.y()) + std::fabs(s.v_W.z()), 1e-6);
  // Forward, vertical and pitch: those of the capsule thrown in the plane, unheld.
  const Track plane =
      throw_capsule(false, Eigen::Vector3d(v.x(), v.y(), 0), Eigen::Vector3d(0, 0, w.z()));
  const SegmentState& p = plane.end.segments[0];
  EXPECT_NEAR(s.pose.p_W.x(), p.pose.p_W.x(), 1e-9);
  EXPECT_NEAR(s.pose.p_W.y(), p.pose.p_W.y(), 1e-9);
  EXPECT_NEAR(s.v_W.x(), p.v_W.x(), 1e-9);
  EXPECT_NEAR(s.v_W.y(), p.v_W.y(), 1e-9);
  // The pitch rate, but for the first step's gyroscopic term, taken before the rows remove
  // the roll and yaw rates (Euler: I_z dw_z/dt = (I_x - I_y) w_x w_y; a cylinder 0.4 m, r
  // 0.05 m, 3 kg along Y: I_x = I_z = 0.041875, I_y = 0.00375 kg m^2).
  const double Ix = 3 * (3 * 0.05 * 0.05 + 0.4 * 0.4) / 12, Iy = 0.5 * 3 * 0.05 * 0.05;
  EXPECT_NEAR(s.w_W.z(), p.w_W.z() + 1e-3 * (Ix - Iy) / Ix * w.x() * w.y(), 1e-9);
  EXPECT_NEAR(s.pose.p_W.x(), 1.0, 1e-9);          // 1 m/s for 1 s
  EXPECT_NEAR(s.v_W.y(), 2.0 - 9.81 * 1.0, 1e-9);  // thrown up at 2 m/s, 1 s of g
}

TEST(SagittalHold, NeedsAFreeRoot) {
  const Model m = test::free_capsule();
  PhysicsOptions o;
  o.build_platform = false;
  o.sagittal_plane = true;
  o.root_held = true;
  try {
    PhysicsWorld w(m, o);
    FAIL() << "a held root was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the sagittal plane hold needs a free root, not a held one");
  }
}

namespace {

struct Pushed {
  double lateral_v = 0, roll_rate = 0;             ///< [m/s], [rad/s] after 0.5 s
  Eigen::Vector3d hold = Eigen::Vector3d::Zero();  ///< the hold's loads in the last step
};

/// The capsule (3 kg, I_x 0.041875 kg m^2) pushed by a constant lateral force [N] at its COM
/// and a constant roll torque [N m] for 0.5 s at 1 ms, held by a hold bounded by max_force and
/// max_torque.
Pushed push_capsule(double force, double torque, double max_force, double max_torque) {
  const Model m = test::free_capsule();
  PhysicsOptions o;
  o.build_platform = false;
  o.sagittal_plane = true;
  o.sagittal_max_force = max_force;
  o.sagittal_max_torque = max_torque;
  PhysicsWorld world(m, o);
  const double h = 1e-3;
  BodyState s = BodyState::zeros(m);
  world.read_state(h, s);
  for (int i = 0; i < 500; ++i) {
    BodyCommands c;
    c.reset(m);
    c.forces.push_back({0, s.segments[0].pose.p_W, Eigen::Vector3d(0, 0, force)});
    c.torques.push_back({0, Eigen::Vector3d(torque, 0, 0)});
    world.apply(c, s);
    world.step(h);
    world.read_state(h, s);
  }
  return {s.segments[0].v_W.z(), s.segments[0].w_W.x(), s.sagittal_hold};
}

}  // namespace

TEST(SagittalHold, ABoundedHoldGivesWayByTheLoadBeyondItsBound) {
  // 30 N and 0.6 N m against bounds of 12 N and 0.5 N m: the rest accelerates the capsule,
  // (30 - 12) / 3 = 6 m/s^2 and (0.6 - 0.5) / 0.041875 = 2.39 rad/s^2, for 0.5 s (it rolls
  // 0.3 rad, so the yaw row's error stays small).
  const double Ix = 3 * (3 * 0.05 * 0.05 + 0.4 * 0.4) / 12;
  const Pushed p = push_capsule(30, 0.6, 12, 0.5);
  EXPECT_NEAR(p.lateral_v, 0.5 * (30 - 12) / 3.0, 1e-6);
  EXPECT_NEAR(p.roll_rate, 0.5 * (0.6 - 0.5) / Ix, 1e-6);
  // The channel's reading: the hold pushes back with its bounds.
  EXPECT_NEAR(p.hold[0], -12, 1e-9);
  EXPECT_NEAR(p.hold[1], -0.5, 1e-9);
  EXPECT_NEAR(p.hold[2], 0, 1e-9);
  // Within its bounds it holds as the rigid hold does, and reads the load it carries.
  const Pushed held = push_capsule(10, 0.4, 12, 0.5);
  EXPECT_LT(std::fabs(held.lateral_v) + std::fabs(held.roll_rate), 1e-9);
  EXPECT_NEAR(held.hold[0], -10, 1e-6);
  EXPECT_NEAR(held.hold[1], -0.4, 1e-6);
  const double inf = std::numeric_limits<double>::infinity();
  const Pushed rigid = push_capsule(30, 2, inf, inf);
  EXPECT_LT(std::fabs(rigid.lateral_v) + std::fabs(rigid.roll_rate), 1e-9);
  EXPECT_NEAR(rigid.hold[0], -30, 1e-6);
  // Bounds of zero: the capsule moves as if unheld.
  const Pushed none = push_capsule(30, 2, 0, 0);
  EXPECT_NEAR(none.lateral_v, 0.5 * 30 / 3.0, 1e-9);
  EXPECT_NEAR(none.roll_rate, 0.5 * 2 / Ix, 1e-9);
}
