// Joint coordinates from relative rotations, and back. Pure math on the model's joint
// coordinate axes (no engine): a joint's child rotation relative to its parent is the
// coordinates' rotations applied in order (intrinsic), R_PC = Rot(a1,q1) Rot(a2,q2) Rot(a3,q3),
// exactly as joint_rotation() in kinematics.hpp builds it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "vibwalk/model/model.hpp"
#include "vibwalk/physics/body_state.hpp"

namespace vibwalk {

/// Angles [rad] of a ball joint (three mutually orthogonal coordinate axes) from R_PC.
/// Away from gimbal lock (second angle +-90 deg) joint_rotation(joint, angles) == R_PC.
std::vector<double> ball_angles(const Joint& joint, const Eigen::Matrix3d& R_PC);

/// A joint's coordinate Jacobian: 3 rows, one column per coordinate (at most 3), stored in
/// place so that the step allocates nothing for it.
using CoordinateJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3>;

/// Matrix J with w_rel_P = J qdot (relative angular velocity in the parent frame) for the
/// joint's coordinates at angles q: column i is axis i rotated by the coordinates before it.
CoordinateJacobian coordinate_jacobian(const Joint& joint, const std::vector<double>& q);

/// coordinate_jacobian(joint, the angles of joint j in `state`): for a ball joint the one
/// read_state kept in state.ball_jacobians while its angles are still the state's (the same
/// numbers, made once a step), otherwise made here.
CoordinateJacobian state_coordinate_jacobian(const BodyState& state, const Joint& joint, size_t j);

/// Coordinate rates from the relative angular velocity (least squares; exact when J is
/// square and regular).
std::vector<double> coordinate_rates(const Joint& joint, const std::vector<double>& q,
                                     const Eigen::Vector3d& w_rel_P);
/// The same from the joint's coordinate Jacobian J at q.
std::vector<double> coordinate_rates(const CoordinateJacobian& J, const Eigen::Vector3d& w_rel_P);

}  // namespace vibwalk
