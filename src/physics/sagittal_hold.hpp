// The root segment held in the sagittal plane (scenario key test.sagittal_plane, issue 16's
// "a walker with its frontal plane held first"): no lateral translation, no roll, no yaw;
// forward, vertical and pitch free. A bilateral Bullet multibody constraint of three rows on
// the base: its COM's velocity along world Z (lateral), its angular velocity about world X
// (roll) and world Y (yaw). The drift the rows leave is pushed back by Bullet's Baumgarte
// term (info.m_erp), as Bullet's own btMultiBodyFixedConstraint does. A force-limited hold
// (keys test.sagittal_plane.max_force, .max_torque) bounds each row's impulse by the limit
// times the step, so the hold gives way beyond it, and it resists the rates only: no
// Baumgarte pull back (a Coulomb damper, as a hand resting on a rail; docs/walking.md says
// why).
// Private to src/physics.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace vibwalk {

class SagittalHold : public btMultiBodyConstraint {
 public:
  /// max_impulse: every row's bound [N s]; max_force [N] (the lateral row) and max_torque
  /// [N m] (roll and yaw) bound them further, times the step (infinity: no further bound).
  SagittalHold(btMultiBody* body, btScalar max_impulse, btScalar max_force, btScalar max_torque);

  /// Holds the base's current lateral position and its current roll and yaw (call after
  /// placing the body: PhysicsWorld::set_pose).
  void capture();

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override { return -1; }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(class btIDebugDraw*) override {}

  /// The errors the rows push back: [0] the lateral offset [m], [1] roll about world X,
  /// [2] yaw about world Y [rad] (the base's rotation since capture applied to world Z,
  /// read as angles; exact for a rotation about one axis).
  void errors(btScalar out[3]) const;

  /// The bound of row i's impulse in a step of h [N s or N m s].
  btScalar row_bound(int i, btScalar h) const;

 private:
  btScalar z0_ = 0;                  ///< [m] the base COM's lateral position at capture
  btMatrix3x3 R0_;                   ///< the base's orientation (world from base) at capture
  btScalar max_force_, max_torque_;  ///< [N], [N m]
};

}  // namespace vibwalk
