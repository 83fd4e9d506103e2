// The body's state as read back from the physics engine after each substep, and the
// commands (forces, torques) the step pipeline sends to it. Plain structs: no Bullet types,
// so the sim, render and app layers read them without knowing the engine.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/model/model.hpp"

namespace vibwalk {

/// One segment, its frame at the centre of mass.
struct SegmentState {
  SegmentPose pose;                                   ///< p_W [m], R_WB
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();      ///< COM velocity [m/s]
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();      ///< angular velocity [rad/s]
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();      ///< COM acceleration [m/s^2]
  Eigen::Vector3d alpha_W = Eigen::Vector3d::Zero();  ///< angular acceleration [rad/s^2]
};

/// One joint coordinate (flex, abd or rot). Torques are generalized forces on the
/// coordinate [N m]: positive torque drives the angle up.
struct CoordinateState {
  double angle = 0;            ///< [rad]
  double rate = 0;             ///< [rad/s]
  double torque_passive = 0;   ///< [N m] stiffness + damping
  double torque_limit = 0;     ///< [N m] joint limit constraint impulse / h
  double torque_actuator = 0;  ///< [N m] generalized force of the actuators' loads (muscles)
  double torque_control = 0;   ///< [N m] the controllers' part of torque_actuator
};

/// Ground reaction on one foot (foot, toe, heel and pad segments) from the platform.
struct FootContact {
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  ///< [N] on the foot, world frame
  Eigen::Vector3d cop_W = Eigen::Vector3d::Zero();    ///< [m] centre of pressure (0 if no contact)
  int points = 0;                                     ///< contact points this substep
  /// [m/s] velocity of the foot's own material points at its contact points, each weighted
  /// by its normal impulse, world frame (0 if no contact). A foot that rolls over its heel or
  /// toes has this near 0 while its segments move; one that slides has the sliding velocity
  /// plus the platform's. The measures subtract the platform's (foot_slide.hpp).
  Eigen::Vector3d contact_v_W = Eigen::Vector3d::Zero();
};

/// The platform's prescribed motion at the state's time.
struct PlatformState {
  double z = 0, vz = 0, az = 0;                  ///< [m], [m/s], [m/s^2]
  double roll = 0, roll_rate = 0, roll_acc = 0;  ///< about +X [rad], [rad/s], [rad/s^2]
};

enum FootSide { kLeft = 0, kRight = 1 };

/// A ball joint's coordinate Jacobian (coordinate_jacobian in joint_angles.hpp) and the
/// angles [rad] it was made at: read_state keeps the one it made, so that the step's other
/// users (the generalized forces, the actuator torques, the coordinate mobility) need not
/// make it again. state_coordinate_jacobian() hands it out while the angles still match.
struct BallJacobian {
  bool valid = false;
  std::array<double, 3> angles{};
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
};

struct BodyState {
  double time = 0;                     ///< [s]
  std::vector<SegmentState> segments;  ///< indexed like Model::segments
  /// Indexed like Model::joints, each over the joint's coordinates. Locked joints keep
  /// their coordinates, all zero.
  std::vector<std::vector<CoordinateState>> joints;
  Eigen::Vector3d com_W = Eigen::Vector3d::Zero();    ///< whole-body COM [m]
  Eigen::Vector3d com_v_W = Eigen::Vector3d::Zero();  ///< [m/s]
  std::array<FootContact, 2> feet;                    ///< kLeft, kRight
  PlatformState platform;
  double max_penetration = 0;   ///< [m] deepest body-platform contact (>= 0)
  int contact_points = 0;       ///< body-platform contact points
  int self_contact_points = 0;  ///< body-body contact points (legs, with leg self-collision)
  /// The sagittal-plane hold's loads on the root in the last step (test.sagittal_plane):
  /// [0] the lateral force along world Z [N], [1] the torque about world X (roll) and [2]
  /// about world Y (yaw) [N m]; zero without the hold.
  Eigen::Vector3d sagittal_hold = Eigen::Vector3d::Zero();
  /// Indexed like Model::joints: each ball joint's coordinate Jacobian as read_state made
  /// it (the others' invalid; empty until read_state runs).
  std::vector<BallJacobian> ball_jacobians;

  /// Sized for the model, everything zero.
  static BodyState zeros(const Model& model);
};

/// A force at a world point of a segment. The physics layer applies F at the segment's
/// COM and adds the moment (p_W - com_W) x F.
struct PointForce {
  int segment = -1;
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  ///< [N]
};

/// A pure torque on a segment, world frame.
struct SegmentTorque {
  int segment = -1;
  Eigen::Vector3d torque_W = Eigen::Vector3d::Zero();  ///< [N m]
};

/// What the step pipeline sends to the body for one substep. Cleared before every substep.
struct BodyCommands {
  std::vector<PointForce> forces;
  std::vector<SegmentTorque> torques;
  /// Generalized forces per joint coordinate [N m], indexed like Model::joints, each over
  /// the joint's coordinates. Ignored for locked joints.
  std::vector<std::vector<double>> joint_torques;

  /// Empty lists, joint torques sized for the model and zero.
  void reset(const Model& model);
  void add_force(int segment, const Eigen::Vector3d& point_W, const Eigen::Vector3d& force_W) {
    forces.push_back({segment, point_W, force_W});
  }
  void add_torque(int segment, const Eigen::Vector3d& torque_W) {
    torques.push_back({segment, torque_W});
  }
  void add_joint_torque(int joint, int coord, double torque) {
    joint_torques[static_cast<size_t>(joint)][static_cast<size_t>(coord)] += torque;
  }
};

}  // namespace vibwalk
