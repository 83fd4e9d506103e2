#include "factored_world.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace vibwalk {

void FactoredDynamicsWorld::solveExternalForces(btContactSolverInfo& info) {
  btCollisionObject* collider = nullptr;
  if (body_) {
    collider = body_->getBaseCollider();
    for (int i = 0; !collider && i < body_->getNumLinks(); ++i)
      collider = body_->getLink(i).m_collider;
  }
  // The factor's dynamics need a factor, a collider to put to sleep, no damping (they have
  // none) and the gyroscopic term on (they have it); otherwise Bullet's pass runs.
  const bool factored = inertia_ && collider && body_->getLinearDamping() == 0 &&
                        body_->getAngularDamping() == 0 && body_->getUseGyroTerm();
  if (!factored) {
    btMultiBodyDynamicsWorld::solveExternalForces(info);
    return;
  }
  // Bullet 3.24's solveExternalForces skips a sleeping body's articulated-body pass, and
  // nothing else (the forward kinematics and the solver's set-up still run; Debian's build
  // defines BT_USE_VIRTUAL_CLEARFORCES_AND_GRAVITY, so gravity came earlier, in
  // applyGravity): the body sleeps through it, then gets its accelerations here.
  const int state = collider->getActivationState();
  collider->forceActivationState(ISLAND_SLEEPING);
  btMultiBodyDynamicsWorld::solveExternalForces(info);
  collider->forceActivationState(state);

  btMultiBody& mb = *body_;
  qdd_.resize(static_cast<size_t>(6 + mb.getNumDofs()));
  inertia_->accelerations(mb, qdd_.data());
  if (info.m_timeStep > 0) mb.applyDeltaVeeMultiDof(qdd_.data(), info.m_timeStep);
  if (caches_) caches_->invalidate();
}

}  // namespace vibwalk
