#include "vibwalk/physics/joint_angles.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace vibwalk {

std::vector<double> ball_angles(const Joint& joint, const Eigen::Matrix3d& R_PC) {
  // With P the matrix whose rows are the three axes a1, a2, a3 and d = det P (+-1),
  // Rot(a_i, q) = P^T Rot(e_i, d q) P, so P R_PC P^T = Rx(d q1) Ry(d q2) Rz(d q3): the
  // standard intrinsic X-Y-Z decomposition of a rotation matrix.
  Eigen::Matrix3d P;
  for (int i = 0; i < 3; ++i) P.row(i) = joint.coords[static_cast<size_t>(i)].axis.transpose();
  const double d = P.determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d R = P * R_PC * P.transpose();
  const double a = std::atan2(-R(1, 2), R(2, 2));
  const double b = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  const double c = std::atan2(-R(0, 1), R(0, 0));
  return {d * a, d * b, d * c};
}

CoordinateJacobian coordinate_jacobian(const Joint& joint, const std::vector<double>& q) {
  const int n = static_cast<int>(joint.coords.size());
  CoordinateJacobian J(3, n);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = joint.coords[static_cast<size_t>(i)].axis;
    J.col(i) = R * a;
    const double qi = i < static_cast<int>(q.size()) ? q[static_cast<size_t>(i)] : 0.0;
    R = R * Eigen::AngleAxisd(qi, a).toRotationMatrix();
  }
  return J;
}

CoordinateJacobian state_coordinate_jacobian(const BodyState& state, const Joint& joint, size_t j) {
  const std::vector<CoordinateState>& cs = state.joints[j];
  if (j < state.ball_jacobians.size() && state.ball_jacobians[j].valid && cs.size() == 3) {
    const BallJacobian& b = state.ball_jacobians[j];
    if (b.angles[0] == cs[0].angle && b.angles[1] == cs[1].angle && b.angles[2] == cs[2].angle)
      return b.J;
  }
  std::vector<double> q(cs.size());
  for (size_t i = 0; i < q.size(); ++i) q[i] = cs[i].angle;
  return coordinate_jacobian(joint, q);
}

std::vector<double> coordinate_rates(const Joint& joint, const std::vector<double>& q,
                                     const Eigen::Vector3d& w_rel_P) {
  return coordinate_rates(coordinate_jacobian(joint, q), w_rel_P);
}

std::vector<double> coordinate_rates(const CoordinateJacobian& J, const Eigen::Vector3d& w_rel_P) {
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1> qd =
      J.colPivHouseholderQr().solve(w_rel_P);
  return std::vector<double>(qd.data(), qd.data() + qd.size());
}

}  // namespace vibwalk
