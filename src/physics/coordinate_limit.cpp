#include "coordinate_limit.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "bullet_convert.hpp"
#include "vibwalk/model/limit_violation.hpp"
#include "vibwalk/physics/joint_angles.hpp"

namespace vibwalk {

namespace {
constexpr double kDeg = M_PI / 180.0;
/// [rad] how far inside its bounds a cached angle must be to skip the exact ones: a million
/// times their difference (about 1e-15 rad; at most 11 times that at the middle angle's
/// 85 deg bound)
constexpr double kScreenMargin = 1e-9;

int island_of(btMultiBody* body, int link) {
  btMultiBodyLinkCollider* col =
      link < 0 ? body->getBaseCollider() : body->getLink(link).m_collider;
  return col ? col->getIslandTag() : -1;
}
}  // namespace

CoordinateLimit::CoordinateLimit(btMultiBody* body, int link, int parent_link, const Joint& joint,
                                 btScalar max_impulse, ArticulatedCaches* caches)
    : btMultiBodyConstraint(body, body, link, parent_link,
                            2 * static_cast<int>(joint.coords.size()), true,
                            MULTIBODY_CONSTRAINT_LIMIT),
      joint_(joint),
      caches_(caches) {
  for (const JointCoordinate& c : joint.coords) {
    lo_.push_back(c.lo_deg * kDeg);
    hi_.push_back(c.hi_deg * kDeg);
  }
  // The middle angle of an intrinsic decomposition lives in [-90, 90] deg: past it the
  // angles jump to the other solution. Keep it inside so the coordinates stay continuous.
  lo_[1] = std::max(lo_[1], -kMaxMiddleDeg * kDeg);
  hi_[1] = std::min(hi_[1], kMaxMiddleDeg * kDeg);
  m_maxAppliedImpulse = max_impulse;
  finalizeMultiDof();
}

void CoordinateLimit::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
}

int CoordinateLimit::getIslandIdA() const {
  return island_of(m_bodyA, m_linkA);
}
int CoordinateLimit::getIslandIdB() const {
  return island_of(m_bodyB, m_linkB);
}

double CoordinateLimit::torque(int i, double h) {
  if (m_numDofsFinalized != m_jacSizeBoth) return 0;
  return (getAppliedImpulse(2 * i) - getAppliedImpulse(2 * i + 1)) / h;
}

void CoordinateLimit::createConstraintRows(btMultiBodyConstraintArray& rows,
                                           btMultiBodyJacobianData& data,
                                           const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  for (int r = 0; r < getNumRows(); ++r) internalSetAppliedImpulse(r, 0);

  // A first look, cheap: the joint's rotation from the link's cached parent-to-link
  // rotation, the same rotation as R_WP^T R_WC below (both come from that cache; only the
  // rounding differs, by about 1e-15). When every angle lies inside its bounds by
  // kScreenMargin, the angles below do too and no row would be made; otherwise they decide.
  // The same rows either way; it saves the two localFrameToWorld chains (25 k instructions a
  // step for the six ball joints, docs/performance.md "A ninth change").
  const Eigen::Matrix3d R_PC_cached =
      to_eigen(btMatrix3x3(m_bodyA->getLink(m_linkA).m_cachedRotParentToThis)).transpose();
  const std::vector<double> q_cached = ball_angles(joint_, R_PC_cached);
  bool clear = true;
  for (int i = 0; i < 3; ++i)
    clear = clear && q_cached[i] >= lo_[i] + kScreenMargin && q_cached[i] <= hi_[i] - kScreenMargin;
  if (clear) return;

  btMatrix3x3 eye;
  eye.setIdentity();
  const Eigen::Matrix3d R_WC = to_eigen(m_bodyA->localFrameToWorld(m_linkA, eye));
  const Eigen::Matrix3d R_WP = to_eigen(m_bodyA->localFrameToWorld(m_linkB, eye));
  const std::vector<double> q = ball_angles(joint_, R_WP.transpose() * R_WC);
  // lower bound: q - lo >= 0 along +n; upper bound: hi - q >= 0 along -n. The first and
  // third angles are read on a circle: past +-180 deg the nearer bound is the violated one
  // (limit_violation.hpp; a middle angle stays within +-kMaxMiddleDeg).
  LimitViolation v[3];
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    v[i] = limit_violation(q[i], lo_[i], hi_[i], i != 1);
    any = any || v[i].side != LimitViolation::none;
  }
  if (!any) return;  // inside every bound: no rows, and no Jacobian needed
  const Eigen::Matrix3d J = coordinate_jacobian(joint_, q);
  if (std::fabs(J.determinant()) < 1e-6) return;  // gimbal lock: no limit rows this step
  const Eigen::Matrix3d Jinv = J.inverse();
  const btVector3 zero(0, 0, 0);
  // fillMultiBodyConstraint's velocity change reads Bullet's articulated-body caches.
  if (caches_) caches_->ensure();

  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d n_W = R_WP * Jinv.row(i).transpose();  // n . w_rel_W = qdot_i
    for (int side = 0; side < 2; ++side) {
      if (v[i].side != (side == 0 ? LimitViolation::lower : LimitViolation::upper)) continue;
      const double gap = -v[i].amount;
      const btVector3 n = to_bt(side == 0 ? n_W : Eigen::Vector3d(-n_W));
      btMultiBodySolverConstraint& row = rows.expandNonInitializing();
      const btScalar rel_vel =
          fillMultiBodyConstraint(row, data, nullptr, nullptr, n, zero, zero, zero, gap, info, 0,
                                  m_maxAppliedImpulse, true);
      // Velocity to zero plus a Baumgarte push out of the violation (no split impulse).
      row.m_rhs = (-rel_vel - gap * info.m_erp / info.m_timeStep) * row.m_jacDiagABInv;
      row.m_rhsPenetration = 0;
      row.m_lowerLimit = 0;
      row.m_upperLimit = m_maxAppliedImpulse;
      row.m_orgConstraint = this;
      row.m_orgDofIndex = 2 * i + side;
    }
  }
}

}  // namespace vibwalk
