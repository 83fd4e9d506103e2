#include "sagittal_hold.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>

namespace vibwalk {

namespace {
btMatrix3x3 base_rotation(const btMultiBody& body) {
  btMatrix3x3 eye;
  eye.setIdentity();
  return body.localFrameToWorld(-1, eye);
}
}  // namespace

SagittalHold::SagittalHold(btMultiBody* body, btScalar max_impulse, btScalar max_force,
                           btScalar max_torque)
    : btMultiBodyConstraint(body, nullptr, -1, -1, 3, false, MULTIBODY_CONSTRAINT_FIXED),
      max_force_(max_force),
      max_torque_(max_torque) {
  m_maxAppliedImpulse = max_impulse;
  R0_.setIdentity();
  finalizeMultiDof();
  capture();
}

void SagittalHold::capture() {
  z0_ = m_bodyA->getBasePos().z();
  R0_ = base_rotation(*m_bodyA);
}

void SagittalHold::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
}

int SagittalHold::getIslandIdA() const {
  const btMultiBodyLinkCollider* col = m_bodyA->getBaseCollider();
  return col ? col->getIslandTag() : -1;
}

void SagittalHold::errors(btScalar out[3]) const {
  // e = world Z carried by the rotation since capture. A roll a about X takes it to
  // (0, -sin a, cos a), a yaw b about Y to (sin b, 0, cos b); a pitch about Z keeps it.
  const btVector3 e = (base_rotation(*m_bodyA) * R0_.transpose()) * btVector3(0, 0, 1);
  out[0] = m_bodyA->getBasePos().z() - z0_;
  out[1] = std::atan2(-e.y(), e.z());
  out[2] = std::atan2(e.x(), e.z());
}

btScalar SagittalHold::row_bound(int i, btScalar h) const {
  const btScalar limit = (i == 0 ? max_force_ : max_torque_) * h;
  return std::isfinite(limit) ? std::min(m_maxAppliedImpulse, limit) : m_maxAppliedImpulse;
}

void SagittalHold::createConstraintRows(btMultiBodyConstraintArray& rows,
                                        btMultiBodyJacobianData& data,
                                        const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  btScalar err[3];
  errors(err);
  // A bounded hold resists the rates only: no Baumgarte pull back to the plane (header).
  for (int i = 0; i < 3; ++i)
    if (std::isfinite((i == 0 ? max_force_ : max_torque_))) err[i] = 0;
  const btVector3 zero(0, 0, 0);
  const btVector3 pos = m_bodyA->getBasePos();
  for (int i = 0; i < 3; ++i) {
    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    row.m_orgConstraint = this;
    row.m_orgDofIndex = i;
    row.m_relpos1CrossNormal.setValue(0, 0, 0);
    row.m_contactNormal1.setValue(0, 0, 0);
    row.m_relpos2CrossNormal.setValue(0, 0, 0);
    row.m_contactNormal2.setValue(0, 0, 0);
    row.m_angularComponentA.setValue(0, 0, 0);
    row.m_angularComponentB.setValue(0, 0, 0);
    row.m_solverBodyIdA = data.m_fixedBodyId;
    row.m_solverBodyIdB = data.m_fixedBodyId;
    // row 0: the COM's velocity along world Z; rows 1, 2: the angular velocity about world
    // X and Y. fillMultiBodyConstraint drives J v to -err erp / h (Bullet's Baumgarte term).
    const btVector3 lin = i == 0 ? btVector3(0, 0, 1) : zero;
    const btVector3 ang = i == 1 ? btVector3(1, 0, 0) : i == 2 ? btVector3(0, 1, 0) : zero;
    const btScalar bound = row_bound(i, info.m_timeStep);
    fillMultiBodyConstraint(row, data, nullptr, nullptr, ang, lin, pos, pos, err[i], info, -bound,
                            bound, i > 0);
  }
}

}  // namespace vibwalk
