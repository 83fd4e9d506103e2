// Bullet's articulated-body caches of one multibody, kept for the pose as it is now only
// when a row made by Bullet needs them (PhysicsOptions::factored_dynamics). Private to
// src/physics.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace vibwalk {

/// Bullet's articulated-body caches of one multibody (what calcAccelerationDeltasMultiDof
/// and fillMultiBodyConstraint read). Bullet's forward dynamics make them for each step's
/// pose; a step whose dynamics came from the factor leaves them at an older pose, and
/// ensure() makes them for the pose as it is now, only when a Bullet row needs them.
class ArticulatedCaches {
 public:
  void set_body(btMultiBody* body) { body_ = body; }
  /// The caches no longer belong to the body's pose.
  void invalidate() { stale_ = true; }
  /// The caches for the pose as it is now: Bullet's articulated-body pass with dt = 0 (it
  /// changes no velocity), if they are stale.
  void ensure() {
    if (!stale_ || !body_) return;
    body_->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, r_, v_, m_, false, false, false);
    stale_ = false;
  }
  bool stale() const { return stale_; }

 private:
  btMultiBody* body_ = nullptr;
  bool stale_ = false;
  btAlignedObjectArray<btScalar> r_;
  btAlignedObjectArray<btVector3> v_;
  btAlignedObjectArray<btMatrix3x3> m_;
};

}  // namespace vibwalk
