// SparseRowSolver's contact rows: Bullet 3.24's btMultiBodyConstraintSolver::convertContacts
// (convertMultiBodyContact, addMultiBodyFrictionConstraint, setupMultiBodyContactConstraint)
// step by step, with one difference: a row's velocity change per unit impulse on the
// simulated body, M^-1 j, comes from the mass matrix's L^T L factor (MultibodyInertia::
// response) instead of one articulated-body pass per row (calcAccelerationDeltasMultiDof,
// 17 k instructions each, about 16 rows a step standing). The same numbers up to rounding.
// What this does not cover goes to Bullet's own code: articulated warm starting, rolling
// and spinning friction, contacts without a multibody, and a body without a current factor.
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "articulated_caches.hpp"
#include "bullet_convert.hpp"
#include "coordinate_limit.hpp"
#include "mass_matrix.hpp"
#include "sparse_row_solver.hpp"

namespace vibwalk {

namespace {
/// sum += a[0] b[0] + ... + a[n-1] b[n-1], term by term in that order (Bullet's loops).
void add_products(btScalar& sum, const btScalar* a, const btScalar* b, int n) {
  for (int i = 0; i < n; ++i) sum += a[i] * b[i];
}
/// A rigid body's velocity at rel_pos after this step's external loads (Bullet's rel_vel).
btVector3 rigid_velocity(const btRigidBody& rb, const btVector3& rel_pos, btScalar dt) {
  return rb.getVelocityInLocalPoint(rel_pos) +
         (rb.getTotalTorque() * rb.getInvInertiaTensorWorld() * dt).cross(rel_pos) +
         rb.getTotalForce() * rb.getInvMass() * dt;
}
}  // namespace

void SparseRowSolver::convertContacts(btPersistentManifold** manifoldPtr, int numManifolds,
                                      const btContactSolverInfo& infoGlobal) {
  const bool own =
      factor_ != nullptr && (infoGlobal.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING) == 0;
  if (!own) {
    if (caches_) caches_->ensure();
    btMultiBodyConstraintSolver::convertContacts(manifoldPtr, numManifolds, infoGlobal);
    return;
  }
  for (int i = 0; i < numManifolds; ++i) {
    btPersistentManifold* manifold = manifoldPtr[i];
    const bool multibody = btMultiBodyLinkCollider::upcast(manifold->getBody0()) ||
                           btMultiBodyLinkCollider::upcast(manifold->getBody1());
    bool twisting = false;
    for (int j = 0; j < manifold->getNumContacts(); ++j) {
      const btManifoldPoint& cp = manifold->getContactPoint(j);
      twisting = twisting || cp.m_combinedSpinningFriction > 0 || cp.m_combinedRollingFriction > 0;
    }
    if (!multibody)
      convertContact(manifold, infoGlobal);
    else if (twisting) {
      if (caches_) caches_->ensure();
      convertMultiBodyContact(manifold, infoGlobal);
    } else {
      convert_manifold(manifold, infoGlobal);
    }
  }
  // The multibody constraints' rows (joint limits), as Bullet's convertContacts makes them,
  // with their impulses starting at 0 (no warm start).
  for (int i = 0; i < m_tmpNumMultiBodyConstraints; ++i) {
    btMultiBodyConstraint* c = m_tmpMultiBodyConstraints[i];
    m_data.m_solverBodyPool = &m_tmpSolverBodyPool;
    m_data.m_fixedBodyId = m_fixedBodyId;
    if (factored_limit_rows(c, infoGlobal)) continue;
    // Bullet's own rows read its articulated-body caches; a ball joint's CoordinateLimit
    // makes them itself, only when one of its bounds is violated.
    if (caches_ && !dynamic_cast<CoordinateLimit*>(c)) caches_->ensure();
    c->createConstraintRows(m_multiBodyNonContactConstraints, m_data, infoGlobal);
  }
  for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i)
    m_multiBodyNonContactConstraints[i].m_appliedImpulse = 0;
}

SparseRowSolver::ManifoldSides SparseRowSolver::manifold_sides(
    btPersistentManifold* manifold, const btContactSolverInfo& infoGlobal) {
  ManifoldSides m;
  const btMultiBodyLinkCollider* fcA = btMultiBodyLinkCollider::upcast(manifold->getBody0());
  const btMultiBodyLinkCollider* fcB = btMultiBodyLinkCollider::upcast(manifold->getBody1());
  m.mbA = fcA ? fcA->m_multiBody : nullptr;
  m.mbB = fcB ? fcB->m_multiBody : nullptr;
  if (m.mbA) m.linkA = fcA->m_link;
  if (m.mbB) m.linkB = fcB->m_link;
  m.colObj0 = const_cast<btCollisionObject*>(manifold->getBody0());
  m.colObj1 = const_cast<btCollisionObject*>(manifold->getBody1());
  // Bullet inits the solver bodies once per manifold, before its points (getOrInitSolverBody
  // returns the same id when asked again, as addMultiBodyFrictionConstraint does).
  m.solverBodyIdA = m.mbA ? -1 : getOrInitSolverBody(*m.colObj0, infoGlobal.m_timeStep);
  m.solverBodyIdB = m.mbB ? -1 : getOrInitSolverBody(*m.colObj1, infoGlobal.m_timeStep);
  return m;
}

void SparseRowSolver::set_sides(btMultiBodySolverConstraint& row, const ManifoldSides& m) {
  row.m_solverBodyIdA = m.solverBodyIdA;
  row.m_solverBodyIdB = m.solverBodyIdB;
  row.m_multiBodyA = m.mbA;
  if (m.mbA) row.m_linkA = m.linkA;
  row.m_multiBodyB = m.mbB;
  if (m.mbB) row.m_linkB = m.linkB;
}

void SparseRowSolver::convert_manifold(btPersistentManifold* manifold,
                                       const btContactSolverInfo& infoGlobal) {
  const ManifoldSides sides = manifold_sides(manifold, infoGlobal);
  btCollisionObject* colObj0 = sides.colObj0;
  btCollisionObject* colObj1 = sides.colObj1;

  for (int j = 0; j < manifold->getNumContacts(); ++j) {
    btManifoldPoint& cp = manifold->getContactPoint(j);
    if (cp.getDistance() > manifold->getContactProcessingThreshold()) {
      cp.m_appliedImpulse = 0;  // Bullet resets the warm-start quantities too
      cp.m_prevRHS = 0;
      continue;
    }
    btScalar relaxation;
    const int frictionIndex = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& row = m_multiBodyNormalContactConstraints.expandNonInitializing();
    row.m_orgConstraint = nullptr;
    row.m_orgDofIndex = -1;
    set_sides(row, sides);
    row.m_originalContactPoint = &cp;
    setup_contact_row(row, cp.m_normalWorldOnB, cp, infoGlobal, relaxation, false, 0, 0);

    row.m_frictionIndex = m_multiBodyFrictionContactConstraints.size();
    btPlaneSpace1(cp.m_normalWorldOnB, cp.m_lateralFrictionDir1, cp.m_lateralFrictionDir2);
    cp.m_lateralFrictionDir1.normalize();
    cp.m_lateralFrictionDir2.normalize();
    const bool two = (infoGlobal.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0;
    if (!(infoGlobal.m_solverMode & SOLVER_ENABLE_FRICTION_DIRECTION_CACHING) ||
        !(cp.m_contactPointFlags & BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED)) {
      applyAnisotropicFriction(colObj0, cp.m_lateralFrictionDir1,
                               btCollisionObject::CF_ANISOTROPIC_FRICTION);
      applyAnisotropicFriction(colObj1, cp.m_lateralFrictionDir1,
                               btCollisionObject::CF_ANISOTROPIC_FRICTION);
      add_friction_row(cp.m_lateralFrictionDir1, sides, frictionIndex, cp, relaxation, infoGlobal,
                       0, 0);
      if (two) {
        applyAnisotropicFriction(colObj0, cp.m_lateralFrictionDir2,
                                 btCollisionObject::CF_ANISOTROPIC_FRICTION);
        applyAnisotropicFriction(colObj1, cp.m_lateralFrictionDir2,
                                 btCollisionObject::CF_ANISOTROPIC_FRICTION);
        add_friction_row(cp.m_lateralFrictionDir2, sides, frictionIndex, cp, relaxation, infoGlobal,
                         0, 0);
      }
      if (two && (infoGlobal.m_solverMode & SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION))
        cp.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
    } else {
      add_friction_row(cp.m_lateralFrictionDir1, sides, frictionIndex, cp, relaxation, infoGlobal,
                       cp.m_contactMotion1, cp.m_frictionCFM);
      if (two)
        add_friction_row(cp.m_lateralFrictionDir2, sides, frictionIndex, cp, relaxation, infoGlobal,
                         cp.m_contactMotion2, cp.m_frictionCFM);
      row.m_appliedImpulse = 0;
      row.m_appliedPushImpulse = 0;
    }
  }
}

void SparseRowSolver::add_friction_row(const btVector3& normalAxis, const ManifoldSides& sides,
                                       int frictionIndex, btManifoldPoint& cp, btScalar relaxation,
                                       const btContactSolverInfo& infoGlobal,
                                       btScalar desiredVelocity, btScalar cfmSlip) {
  btMultiBodySolverConstraint& row = m_multiBodyFrictionContactConstraints.expandNonInitializing();
  row.m_orgConstraint = nullptr;
  row.m_orgDofIndex = -1;
  row.m_frictionIndex = frictionIndex;
  set_sides(row, sides);
  row.m_originalContactPoint = &cp;
  setup_contact_row(row, normalAxis, cp, infoGlobal, relaxation, true, desiredVelocity, cfmSlip);
}

void SparseRowSolver::row_response(btMultiBody& mb, const btScalar* jac, btScalar* delta) {
  if (&mb == factored_body_)
    factor_->response(jac, delta);
  else
    mb.calcAccelerationDeltasMultiDof(jac, delta, m_data.scratch_r, m_data.scratch_v);
}

/// One side of a row on a multibody: its Jacobian and velocity change per unit impulse in
/// m_data, and the lever arm. `sign` is +1 for side A (along the normal), -1 for side B.
void SparseRowSolver::setup_multibody_side(btMultiBodySolverConstraint& row, btMultiBody& mb,
                                           int link, const btVector3& point, const btVector3& axis,
                                           bool a) {
  const int ndof = mb.getNumDofs() + 6;
  int& velocity_index = a ? row.m_deltaVelAindex : row.m_deltaVelBindex;
  velocity_index = mb.getCompanionId();
  if (velocity_index < 0) {
    velocity_index = m_data.m_deltaVelocities.size();
    mb.setCompanionId(velocity_index);
    m_data.m_deltaVelocities.resize(m_data.m_deltaVelocities.size() + ndof);
  }
  int& jac_index = a ? row.m_jacAindex : row.m_jacBindex;
  jac_index = m_data.m_jacobians.size();
  m_data.m_jacobians.resize(m_data.m_jacobians.size() + ndof);
  m_data.m_deltaVelocitiesUnitImpulse.resize(m_data.m_deltaVelocitiesUnitImpulse.size() + ndof);
  btScalar* jac = &m_data.m_jacobians[jac_index];
  if (half_setup_ && &mb == factored_body_) {
    // The Jacobian from the factor's dof axes (the same numbers as Bullet's up to rounding,
    // MassMatrix.ContactJacobianMatchesBullets...) and the response's first half only
    // (row_space.cpp): the iterations in row space need nothing else; complete_halves()
    // makes the response if they cannot run.
    factor_->contact_jacobian(link, to_eigen(point), to_eigen(a ? axis : -axis), jac);
    half_y_.resize(m_data.m_jacobians.size());
    half_has_.resize(m_data.m_jacobians.size());
    factor_->half_response(jac, &half_y_[static_cast<size_t>(jac_index)], link);
    half_has_[static_cast<size_t>(jac_index)] = 1;
  } else {
    mb.fillContactJacobianMultiDof(link, point, a ? axis : -axis, jac, m_data.scratch_r,
                                   m_data.scratch_v, m_data.scratch_m);
    row_response(mb, jac, &m_data.m_deltaVelocitiesUnitImpulse[jac_index]);
  }
}

void SparseRowSolver::setup_contact_row(btMultiBodySolverConstraint& row,
                                        const btVector3& contactNormal, btManifoldPoint& cp,
                                        const btContactSolverInfo& infoGlobal, btScalar& relaxation,
                                        bool isFriction, btScalar desiredVelocity,
                                        btScalar cfmSlip) {
  // Bullet 3.24's setupMultiBodyContactConstraint without its warm start (never on here).
  (void)desiredVelocity;
  (void)cfmSlip;
  btMultiBody* mbA = row.m_multiBodyA;
  btMultiBody* mbB = row.m_multiBodyB;
  const btVector3& pos1 = cp.getPositionWorldOnA();
  const btVector3& pos2 = cp.getPositionWorldOnB();
  btSolverBody* bodyA = mbA ? nullptr : &m_tmpSolverBodyPool[row.m_solverBodyIdA];
  btSolverBody* bodyB = mbB ? nullptr : &m_tmpSolverBodyPool[row.m_solverBodyIdB];
  btRigidBody* rb0 = mbA ? nullptr : bodyA->m_originalBody;
  btRigidBody* rb1 = mbB ? nullptr : bodyB->m_originalBody;
  btVector3 rel_pos1, rel_pos2;
  if (bodyA) rel_pos1 = pos1 - bodyA->getWorldTransform().getOrigin();
  if (bodyB) rel_pos2 = pos2 - bodyB->getWorldTransform().getOrigin();
  relaxation = infoGlobal.m_sor;
  const btScalar invTimeStep = btScalar(1) / infoGlobal.m_timeStep;

  // cfm = 1 / (dt kp + kd), erp = dt kp / (dt kp + kd)
  btScalar cfm, erp;
  if (isFriction) {
    cfm = infoGlobal.m_frictionCFM;
    erp = infoGlobal.m_frictionERP;
  } else {
    cfm = infoGlobal.m_globalCfm;
    erp = infoGlobal.m_erp2;
    if ((cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) ||
        (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_ERP)) {
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) cfm = cp.m_contactCFM;
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_ERP) erp = cp.m_contactERP;
    } else if (cp.m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING) {
      btScalar denom =
          infoGlobal.m_timeStep * cp.m_combinedContactStiffness1 + cp.m_combinedContactDamping1;
      if (denom < SIMD_EPSILON) denom = SIMD_EPSILON;
      cfm = btScalar(1) / denom;
      erp = (infoGlobal.m_timeStep * cp.m_combinedContactStiffness1) / denom;
    }
  }
  cfm *= invTimeStep;

  if (mbA) {
    rel_pos1 =
        pos1 - (row.m_linkA < 0 ? mbA->getBasePos()
                                : mbA->getLink(row.m_linkA).m_cachedWorldTransform.getOrigin());
    setup_multibody_side(row, *mbA, row.m_linkA, pos1, contactNormal, true);
  }
  row.m_relpos1CrossNormal = rel_pos1.cross(contactNormal);
  row.m_contactNormal1 = contactNormal;
  if (!mbA)
    row.m_angularComponentA =
        rb0 ? rb0->getInvInertiaTensorWorld() * row.m_relpos1CrossNormal * rb0->getAngularFactor()
            : btVector3(0, 0, 0);
  if (mbB) {
    rel_pos2 =
        pos2 - (row.m_linkB < 0 ? mbB->getBasePos()
                                : mbB->getLink(row.m_linkB).m_cachedWorldTransform.getOrigin());
    setup_multibody_side(row, *mbB, row.m_linkB, pos2, contactNormal, false);
  }
  const btVector3 torqueAxis1 = rel_pos2.cross(contactNormal);
  row.m_relpos2CrossNormal = -torqueAxis1;
  row.m_contactNormal2 = -contactNormal;
  if (!mbB)
    row.m_angularComponentB =
        rb1 ? rb1->getInvInertiaTensorWorld() * -torqueAxis1 * rb1->getAngularFactor()
            : btVector3(0, 0, 0);

  {
    // j M^-1 j^T: with the first half y only, y . y (the same number up to rounding).
    btScalar denom0 = 0, denom1 = 0;
    auto half_of = [&](int jac_index) -> const btScalar* {
      const size_t i = static_cast<size_t>(jac_index);
      return i < half_has_.size() && half_has_[i] ? &half_y_[i] : nullptr;
    };
    if (const btScalar* y = mbA ? half_of(row.m_jacAindex) : nullptr)
      add_products(denom0, y, y, factor_->dofs());
    else if (mbA)
      add_products(denom0, &m_data.m_jacobians[row.m_jacAindex],
                   &m_data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex], mbA->getNumDofs() + 6);
    else if (rb0)
      denom0 = rb0->getInvMass() + contactNormal.dot(row.m_angularComponentA.cross(rel_pos1));
    if (const btScalar* y = mbB ? half_of(row.m_jacBindex) : nullptr)
      add_products(denom1, y, y, factor_->dofs());
    else if (mbB)
      add_products(denom1, &m_data.m_jacobians[row.m_jacBindex],
                   &m_data.m_deltaVelocitiesUnitImpulse[row.m_jacBindex], mbB->getNumDofs() + 6);
    else if (rb1)
      denom1 = rb1->getInvMass() + contactNormal.dot((-row.m_angularComponentB).cross(rel_pos2));
    const btScalar d = denom0 + denom1 + cfm;
    // a singular or redundant row is switched off
    row.m_jacDiagABInv = d > SIMD_EPSILON ? relaxation / d : btScalar(0);
  }

  btScalar restitution = 0, distance = 0;
  if (!isFriction)
    distance = cp.getDistance() + infoGlobal.m_linearSlop;
  else if (cp.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR)
    distance = (cp.getPositionWorldOnA() - cp.getPositionWorldOnB()).dot(contactNormal);

  // One running sum over side A, then side B, as Bullet adds them.
  btScalar rel_vel = 0;
  if (mbA)
    add_products(rel_vel, mbA->getVelocityVector(), &m_data.m_jacobians[row.m_jacAindex],
                 mbA->getNumDofs() + 6);
  else if (rb0)
    rel_vel += rigid_velocity(*rb0, rel_pos1, infoGlobal.m_timeStep).dot(row.m_contactNormal1);
  if (mbB)
    add_products(rel_vel, mbB->getVelocityVector(), &m_data.m_jacobians[row.m_jacBindex],
                 mbB->getNumDofs() + 6);
  else if (rb1)
    rel_vel += rigid_velocity(*rb1, rel_pos2, infoGlobal.m_timeStep).dot(row.m_contactNormal2);
  row.m_friction = cp.m_combinedFriction;
  if (!isFriction) {
    restitution = restitutionCurve(rel_vel, cp.m_combinedRestitution,
                                   infoGlobal.m_restitutionVelocityThreshold);
    if (restitution <= btScalar(0)) restitution = 0;
  }

  btScalar positionalError = 0;
  btScalar velocityError = restitution - rel_vel;
  if (isFriction) {
    positionalError = -distance * erp / infoGlobal.m_timeStep;
  } else if (distance > 0) {
    velocityError -= distance / infoGlobal.m_timeStep;
  } else {
    positionalError = -distance * erp / infoGlobal.m_timeStep;
  }
  const btScalar penetrationImpulse = positionalError * row.m_jacDiagABInv;
  const btScalar velocityImpulse = velocityError * row.m_jacDiagABInv;
  row.m_rhs = penetrationImpulse + velocityImpulse;
  row.m_rhsPenetration = 0;
  if (!isFriction) {
    row.m_lowerLimit = 0;
    row.m_upperLimit = 1e10f;
  } else {
    row.m_lowerLimit = -row.m_friction;
    row.m_upperLimit = row.m_friction;
  }
  row.m_cfm = cfm * row.m_jacDiagABInv;
  row.m_appliedImpulse = 0;
  row.m_appliedPushImpulse = 0;
}

}  // namespace vibwalk
