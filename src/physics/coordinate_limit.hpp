// Limits on the coordinates (intrinsic angles) of a ball joint, lo/hi per coordinate.
// Bullet's btMultiBodySphericalJointLimit only knows symmetric swing/twist ranges about the
// link's Z axis, which cannot express the model's asymmetric flex/abd/rot ranges; this
// constraint adds one unilateral row per violated bound with the Jacobian of that
// coordinate's rate (row i of J^-1, w_rel_P = J qdot), so its impulse / h is the
// generalized force on the coordinate. Private to src/physics.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include <vector>

#include "articulated_caches.hpp"
#include "vibwalk/model/model.hpp"

namespace vibwalk {

/// [deg] bound on the middle (second) coordinate of a ball joint, whatever the model says.
constexpr double kMaxMiddleDeg = 85.0;

class CoordinateLimit : public btMultiBodyConstraint {
 public:
  /// `link`: the ball joint's Bullet link; `parent_link`: its parent (-1: the base).
  /// `caches`: Bullet's articulated-body caches, made before a row is (or nullptr: always
  /// Bullet's own).
  CoordinateLimit(btMultiBody* body, int link, int parent_link, const Joint& joint,
                  btScalar max_impulse, ArticulatedCaches* caches = nullptr);

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(class btIDebugDraw*) override {}

  /// Generalized force on coordinate i over the last step [N m].
  double torque(int i, double h);

 private:
  Joint joint_;
  ArticulatedCaches* caches_ = nullptr;
  std::vector<double> lo_, hi_;  ///< [rad]
};

}  // namespace vibwalk
