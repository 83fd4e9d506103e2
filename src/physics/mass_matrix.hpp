// The joint-space mass matrix of a btMultiBody by the composite-rigid-body algorithm, its
// sparse L^T L factor and the diagonal blocks of its inverse (Featherstone, Rigid Body
// Dynamics Algorithms, 2008, sections 6.2 and 6.5): what coordinate_mobility needs, without
// one Bullet solve (calcAccelerationDeltasMultiDof) per coordinate. Private to src/physics.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Core>
#include <vector>

namespace vibwalk {

class MultibodyInertia {
 public:
  /// Records the pose of `mb` as it is now: each link's world rotation and COM.
  void snapshot(const btMultiBody& mb);

  /// Builds M from the snapshot and factors it as M = L^T L. `mb` gives the masses, inertias and
  /// dof axes (they do not change with the pose). Returns false if M is not positive definite.
  bool factor(const btMultiBody& mb);

  /// The block of M^-1 for Bullet dofs [offset, offset + count) (offsets as
  /// btMultibodyLink::m_dofOffset, without the base's 6): the dofs' accelerations per unit
  /// generalized force on them, every other dof free. count is 1 to 3. After factor().
  Eigen::Matrix3d inverse_block(int offset, int count) const;

  /// Bullet's velocity change per unit impulse along a Jacobian row, M^-1 j, in Bullet's
  /// coordinates (a floating base's world angular velocity and its COM's world velocity,
  /// then the joints' dofs): what btMultiBody::calcAccelerationDeltasMultiDof gives, from
  /// the factor instead of an articulated-body pass. `jac` and `out` have 6 + dofs entries
  /// (a fixed base's first six are ignored and set to 0). After factor().
  void response(const double* jac, double* out) const;
  /// The first half of response(): y = L^-T T^-T j, with M = T^T L^T L T (T the base's change
  /// of coordinates), so that j_a^T M^-1 j_b = y_a . y_b. `y` has dofs() entries.
  void half_response(const double* jac, double* y) const;
  /// The same for a Jacobian that is zero off body `link`'s way to the root (-1: the base), as
  /// a contact's on that body is: only those dofs are visited, in the same order, so the
  /// numbers are the same.
  void half_response(const double* jac, double* y, int link) const;
  /// The second half: M^-1 j = T^-1 L^-1 y, in Bullet's coordinates as response() gives it.
  void response_from_half(const double* y, double* out) const;
  /// A contact row's Jacobian, what btMultiBody::fillContactJacobianMultiDof gives, from the
  /// snapshot's dof axes: the velocity along `normal` of the world point `point` moving with
  /// body `link` (-1: the base) per unit rate of each dof, in Bullet's coordinates (a
  /// floating base's world angular velocity and COM velocity, then the joints' dofs); zero
  /// for the dofs off the link's way to the root. `jac` has 6 + the joints' dofs entries.
  void contact_jacobian(int link, const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                        double* jac) const;
  /// Bullet's forward dynamics, what
  /// btMultiBody::computeAccelerationsArticulatedBodyAlgorithmMultiDof gives with no damping and
  /// its gyroscopic terms on, from the factor instead of an articulated-body pass
  /// (forward_dynamics.cpp): the accelerations of `mb`'s velocities under its applied forces,
  /// torques and joint torques, in Bullet's coordinates (a floating base's world angular
  /// acceleration and its COM's world acceleration, then the joints' dofs). `mb`'s pose is the
  /// snapshot's; `qdd` has 6 + the joints' dofs entries. After factor(). `gyroscopic_term` false
  /// leaves the bodies' w x I w out (for the tests only).
  void accelerations(const btMultiBody& mb, double* qdd, bool gyroscopic_term = true) const;
  /// The factor's size: a floating base's 6 and the joints' dofs.
  int dofs() const { return static_cast<int>(parent_dof_.size()); }

 private:
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  /// per body (0: the base, i + 1: link i), world frame
  std::vector<Eigen::Matrix3d> rotation_;
  std::vector<Eigen::Vector3d> com_;
  std::vector<double> mass_;              ///< per body [kg]
  std::vector<Eigen::Matrix3d> inertia_;  ///< per body, about its COM, world frame [kg m^2]
  /// accelerations()' scratch per body: velocity, bias acceleration, force (at the origin)
  mutable std::vector<Vec6, Eigen::aligned_allocator<Vec6>> velocity_, bias_, force_;
  mutable std::vector<double> residual_;
  std::vector<Mat6, Eigen::aligned_allocator<Mat6>> composite_;  ///< about the world origin
  std::vector<Vec6, Eigen::aligned_allocator<Vec6>> axis_;       ///< per dof of M, at the origin
  std::vector<int> dof_body_;                                    ///< per dof of M
  /// per dof of M: the dof before it on the way to the root (-1: none). The dofs of one
  /// link form a chain; a link's first dof follows its parent's last.
  std::vector<int> parent_dof_;
  std::vector<int> last_dof_;  ///< per body: its last dof, or its nearest ancestor's (-1: none)
  int base_dofs_ = 0;
  /// M's rows, then L's in place, packed along each dof's way to the root (chain_begin_).
  std::vector<double> lower_;
  mutable Eigen::VectorXd rhs_, mid_;  ///< response()'s scratch, sized once
  mutable std::vector<int> way_;       ///< half_response()'s scratch: a body's dofs to the root
  /// Each dof's way to the root: dof k's entries are [chain_begin_[k], chain_begin_[k + 1]),
  /// k first, then each dof before it to the root (chain_dof_, the order parent_dof_ walks);
  /// chain_x_ holds L^-1 (k, m) in that layout.
  std::vector<int> chain_begin_, chain_dof_;
  std::vector<double> chain_x_;
};

}  // namespace vibwalk
