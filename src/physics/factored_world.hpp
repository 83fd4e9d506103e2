// Bullet's dynamics world with the forward dynamics of one multibody from the mass matrix's
// factor (MultibodyInertia::accelerations) instead of Bullet's articulated-body pass
// (PhysicsOptions::factored_dynamics). Private to src/physics.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <vector>

#include "articulated_caches.hpp"
#include "mass_matrix.hpp"

namespace vibwalk {

class FactoredDynamicsWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;
  /// The next steps' forward dynamics of `body` from `inertia`'s factor (made at the step's
  /// pose); nullptr: Bullet's. `caches` is told that Bullet's caches went stale.
  void set_factored(const MultibodyInertia* inertia, btMultiBody* body, ArticulatedCaches* caches) {
    inertia_ = inertia;
    body_ = body;
    caches_ = caches;
  }
  void solveExternalForces(btContactSolverInfo& info) override;
  /// Bullet's prediction of the rigid bodies' motion only. Bullet also predicts each
  /// multibody's next pose for its colliders' interpolation transforms, which only rigid
  /// bodies' continuous collision detection and motion states read: none of vibwalk's
  /// bodies (the same channels, byte for byte; docs/performance.md "An eleventh change").
  void predictUnconstraintMotion(btScalar timeStep) override {
    btDiscreteDynamicsWorld::predictUnconstraintMotion(timeStep);
  }

 private:
  const MultibodyInertia* inertia_ = nullptr;
  btMultiBody* body_ = nullptr;
  ArticulatedCaches* caches_ = nullptr;
  std::vector<btScalar> qdd_;
};

}  // namespace vibwalk
