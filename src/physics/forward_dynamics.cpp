// MultibodyInertia::accelerations: the forward dynamics from the mass matrix's factor.
// M qdd = Q - b(q, qd), with b the generalized forces the recursive Newton-Euler algorithm
// finds for qdd = 0 (Featherstone, Rigid Body Dynamics Algorithms, 2008, chapter 5), every
// spatial vector in world coordinates at the origin as the factor's, and M^-1 from the L^T L
// factor (mass_matrix.cpp). It replaces Bullet's articulated-body pass, which costs about 0.1 M
// instructions a step (docs/performance.md "An eleventh change"); the answer is the same up
// to rounding (test MassMatrix.AccelerationsMatchBulletsArticulatedPass).
#include <cmath>

#include "bullet_convert.hpp"
#include "mass_matrix.hpp"

namespace vibwalk {

namespace {
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// The motion cross product [w; v] x [w2; v2] = [w x w2; w x v2 + v x w2].
Vec6 cross_motion(const Vec6& a, const Vec6& b) {
  Vec6 out;
  out << a.head<3>().cross(b.head<3>()),
      a.head<3>().cross(b.tail<3>()) + a.tail<3>().cross(b.head<3>());
  return out;
}

/// A body's spatial force at the origin, [n_O; f], for the motion `a` (an acceleration) and
/// the velocity `v` (both at the origin): I a + v x* (I v). m, c and ic: its mass, COM and
/// inertia about the COM in the world frame.
Vec6 body_force(double m, const Vec3& c, const Eigen::Matrix3d& ic, const Vec6& v, const Vec6& a,
                bool gyroscopic_term) {
  const Vec3 w = v.head<3>(), vo = v.tail<3>();
  const Vec3 p = m * (vo + w.cross(c));  // momentum: m v_c
  // angular momentum about the origin (without the spin's for the tests' broken variant)
  const Vec3 l = (gyroscopic_term ? Vec3(ic * w) : Vec3::Zero()) + c.cross(p);
  const Vec3 alpha = a.head<3>();
  const Vec3 mac = m * (a.tail<3>() + alpha.cross(c));  // m times the COM's spatial acceleration
  Vec6 out;
  out << ic * alpha + c.cross(mac) + w.cross(l) + vo.cross(p), mac + w.cross(p);
  return out;
}
}  // namespace

void MultibodyInertia::accelerations(const btMultiBody& mb, double* qdd,
                                     bool gyroscopic_term) const {
  const int nl = mb.getNumLinks();
  const size_t nb = static_cast<size_t>(nl + 1);
  const btScalar* qd = mb.getVelocityVector();
  velocity_.resize(nb);
  bias_.resize(nb);
  force_.resize(nb);
  // The base: Bullet's rates are its world angular velocity w and its COM's velocity v_c.
  // At the origin v_O = v_c + c x w, and with w' = 0 and v_c' = 0 its spatial acceleration
  // is (0, v_c x w).
  const Vec3& c0 = com_[0];
  if (base_dofs_ == 6) {
    const Vec3 w(qd[0], qd[1], qd[2]), vc(qd[3], qd[4], qd[5]);
    velocity_[0] << w, vc + c0.cross(w);
    bias_[0] << Vec3::Zero(), vc.cross(w);
  } else {
    velocity_[0].setZero();
    bias_[0].setZero();
  }
  // Outward: each link's velocity and its acceleration at qdd = 0, v x (S qd) added to its
  // parent's (its axes are fixed in it).
  for (int i = 0; i < nl; ++i) {
    const btMultibodyLink& link = mb.getLink(i);
    const size_t b = static_cast<size_t>(i + 1), p = static_cast<size_t>(mb.getParent(i) + 1);
    Vec6 joint = Vec6::Zero();
    for (int d = 0; d < link.m_dofCount; ++d) {
      const int k = link.m_dofOffset + d;
      joint += axis_[static_cast<size_t>(base_dofs_ + k)] * qd[6 + k];
    }
    velocity_[b] = velocity_[p] + joint;
    bias_[b] = bias_[p] + cross_motion(velocity_[b], joint);
  }
  // Each body's force less the applied ones (Bullet's are at the COM, in the world frame).
  for (size_t b = 0; b < nb; ++b) {
    const int i = static_cast<int>(b) - 1;
    const Vec3 f = to_eigen(i < 0 ? mb.getBaseForce() : mb.getLink(i).m_appliedForce);
    const Vec3 t = to_eigen(i < 0 ? mb.getBaseTorque() : mb.getLink(i).m_appliedTorque);
    Vec6 applied;
    applied << t + com_[b].cross(f), f;
    force_[b] =
        body_force(mass_[b], com_[b], inertia_[b], velocity_[b], bias_[b], gyroscopic_term) -
        applied;
  }
  // Inward: a subtree's force on its parent (all at the origin, so a plain sum).
  for (int i = nl - 1; i >= 0; --i)
    force_[static_cast<size_t>(mb.getParent(i) + 1)] += force_[static_cast<size_t>(i + 1)];

  // Q - b in Bullet's coordinates: the joint torques less each dof's share of its body's
  // force; the base's is -(torque about its COM, force).
  const int joints = mb.getNumDofs();
  residual_.resize(static_cast<size_t>(6 + joints));
  const Vec6& f0 = force_[0];
  const Vec3 t0 = f0.head<3>() - c0.cross(f0.tail<3>());
  for (int k = 0; k < 3; ++k) {
    residual_[static_cast<size_t>(k)] = -t0[k];
    residual_[static_cast<size_t>(3 + k)] = -f0[3 + k];
  }
  for (int i = 0; i < nl; ++i) {
    const btMultibodyLink& link = mb.getLink(i);
    for (int d = 0; d < link.m_dofCount; ++d) {
      const size_t k = static_cast<size_t>(link.m_dofOffset + d);
      residual_[6 + k] = link.m_jointTorque[d] - axis_[static_cast<size_t>(base_dofs_) + k].dot(
                                                     force_[static_cast<size_t>(i + 1)]);
    }
  }
  response(residual_.data(), qdd);
}

}  // namespace vibwalk
