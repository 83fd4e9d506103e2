// The humanoid in Bullet: one btMultiBody built from a Model, a kinematic platform box,
// contact, joint limits. The only header of the physics layer that the sim layer needs;
// Bullet stays behind the pimpl (src/physics), so nothing else includes Bullet headers.
// See docs/physics.md.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/model/model.hpp"
#include "vibwalk/physics/body_state.hpp"

namespace vibwalk {

struct PhysicsOptions {
  /// false: a free 6-DOF root (the body stands on the platform); true: one segment held
  /// fixed in space (the thesis leg tests hold the sacrum; scenario key root=held).
  bool root_held = false;
  /// With root_held: the segment held in space. The root (0, the default) becomes
  /// Bullet's fixed base (exact); any other segment is held by a btMultiBodyFixedConstraint
  /// to the world at its pose in set_pose (a solver constraint: it yields by the solver's
  /// error, measured in docs/physics.md).
  int held_segment = 0;
  /// The root segment held in the sagittal plane (scenario key test.sagittal_plane): no
  /// lateral translation, no roll, no yaw (at set_pose's values); forward, vertical and
  /// pitch free. A three-row Bullet multibody constraint (sagittal_hold.hpp); needs a free
  /// root (root_held false).
  bool sagittal_plane = false;
  /// With sagittal_plane: the hold's bounds (keys test.sagittal_plane.max_force [N] on the
  /// lateral row, .max_torque [N m] on roll and yaw); infinity: bounded by max_limit_impulse
  /// only (the rigid hold). Beyond them the hold gives way: an assist, not a constraint.
  double sagittal_max_force = std::numeric_limits<double>::infinity();
  double sagittal_max_torque = std::numeric_limits<double>::infinity();
  /// Legs collide with each other (left leg vs right leg); segments of one leg never
  /// collide with each other. Default from Model::simulation.leg_self_collision.
  bool leg_self_collision = false;
  double gravity = 9.81;       ///< [m/s^2] magnitude along -Y
  bool build_platform = true;  ///< build the platform box
  int solver_iterations = 50;  ///< Bullet's sequential impulse iterations (at most)
  /// Bullet's early exit: the solver stops once the sum of the squared impulse changes of
  /// one iteration is at or below it [N^2 s^2]; 0 (Bullet's default): every iteration runs.
  /// docs/performance.md measures its effect on the study's results.
  double solver_residual_threshold = 0;
  /// Bullet's solver iterations skip the terms that are exactly zero (src/physics
  /// sparse_row_solver.hpp): the same numbers, fewer operations. false runs Bullet's own
  /// btMultiBodyConstraintSolver, which the tests compare it with.
  bool sparse_rows = true;
  /// With sparse_rows: the body's own velocity change (which the step applies once the
  /// iterations end, and which no row reads) gets each row's summed impulse once, after the
  /// iterations, instead of its change in every iteration. The same sum in arithmetic; its
  /// rounding differs (about 1e-16 relative a step; docs/performance.md). false: Bullet's
  /// order, bit-identical to Bullet's own solver.
  bool deferred_body_update = true;
  /// With sparse_rows: each contact row's velocity change per unit impulse comes from the
  /// mass matrix's L^T L factor (coordinate_mobility's) instead of one Bullet articulated-
  /// body pass per row (src/physics/contact_rows.cpp). The same numbers up to rounding
  /// (docs/performance.md); false: Bullet's own contact rows.
  bool factored_contacts = true;
  /// With factored_contacts: each revolute joint-limit row's velocity change per unit impulse
  /// from the same factor instead of Bullet's articulated-body pass
  /// (src/physics/limit_rows.cpp); the same numbers up to rounding (docs/performance.md,
  /// "A ninth change"). false: Bullet's own limit rows.
  bool factored_limits = true;
  /// With sparse_rows and deferred_body_update: the solver's iterations keep each row's
  /// velocity and update them through the rows' Delassus matrix J M^-1 J^T, made once a step
  /// (src/physics/row_space.cpp), instead of the body's velocity change. The same sweeps in
  /// exact arithmetic; the same numbers up to rounding (docs/performance.md, "A tenth
  /// change"). false: the packed iterations, whose numbers are Bullet's.
  bool row_space = true;
  /// With factored_contacts: the body's forward dynamics each step from the mass matrix's L^T L
  /// factor and a Newton-Euler pass (src/physics/forward_dynamics.cpp) instead of Bullet's
  /// articulated-body pass; Bullet's pass then runs only when a row made by Bullet needs its
  /// caches (a ball joint's limit). The same numbers up to rounding (docs/performance.md, "An
  /// eleventh change"). false: Bullet's forward dynamics.
  bool factored_dynamics = true;
  double max_coordinate_velocity = 1e4;  ///< [rad/s] Bullet clamps joint rates beyond it
  /// Impulse bound of each joint-limit row and of the hold constraint [N m s].
  double max_limit_impulse = 1e4;
  /// Contact compliance of the platform per contact point [N/m], [N s/m] (Bullet's soft
  /// contact: ERP = h k / (h k + c), CFM = 1 / (h k + c)); 0: Bullet's rigid contact. The
  /// rigid contact chatters on the heel and pad spheres (the summed GRF of the standing
  /// model jumps by 15 % from step to step, mean error 14 %); 1e6 and 5e3 give a smooth
  /// GRF (mean error < 1e-4) at 0.24 mm penetration (docs/physics.md).
  double contact_stiffness = 1e6;
  double contact_damping = 5e3;
};

class PhysicsWorld {
 public:
  /// Builds the body. Throws std::invalid_argument naming the segment or joint when the
  /// model cannot be built (a non-orthogonal ball joint, say).
  PhysicsWorld(const Model& model, const PhysicsOptions& options);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const Model& model() const { return model_; }
  const PhysicsOptions& options() const { return options_; }

  /// Places the body in a pose (from forward_kinematics of angles q), all velocities zero.
  void set_pose(const std::vector<SegmentPose>& pose, const JointAngles& q);
  /// Sets the root segment's COM velocity and angular velocity (world frame), e.g. for a
  /// thrown body in tests. Joint rates are left as they are.
  void set_root_velocity(const Eigen::Vector3d& v_W, const Eigen::Vector3d& w_W);
  /// Sets the joint coordinates' rates qd [rad/s] (indexed like q) at the angles q of the
  /// last set_pose; locked joints are skipped. The root's velocity is left as it is.
  void set_joint_rates(const JointAngles& q, const JointAngles& qd);
  /// Sets the platform's pose (`z` and `roll` of the state: the top surface's centre line
  /// at z, rolled about +X through it; the rates are not used) for the end of the next step
  /// (the kinematic body's velocity is Bullet's (new pose - old pose) / h).
  void set_platform(const PlatformState& pose);
  /// Moves the platform without giving it velocity (at reset).
  void teleport_platform(const PlatformState& pose);
  /// The platform box's pose as Bullet holds it (for checks against the prescription):
  /// `z` and `roll`; the rates are 0.
  PlatformState platform_pose() const;
  /// Adds forces and torques for the next step only (Bullet clears them in each step).
  void apply(const BodyCommands& commands, const BodyState& state);
  /// One stepSimulation(h, 0) call.
  void step(double h);
  /// Reads poses, velocities, joint angles and rates, limit torques and the contacts of
  /// the last step (h is the step length, to turn impulses into forces). Leaves
  /// accelerations, passive and actuator torques, platform and time to the caller.
  void read_state(double h, BodyState& state) const;

  /// Inverse effective inertia of every joint coordinate [1/(kg m^2)]: the coordinate's
  /// acceleration per unit generalized force on it, with every other joint free and no
  /// contact (the diagonal of the joint-space M^-1), at the current pose. Indexed like
  /// Model::joints; locked joints get zeros. Used to make the passive moments implicit. Computed
  /// from the joint-space mass matrix (composite-rigid-body algorithm and a Cholesky factor).
  void coordinate_mobility(const BodyState& state, std::vector<std::vector<double>>& out) const;
  /// The same numbers from Bullet's articulated-body algorithm: one forward-dynamics pass
  /// at the current pose, then one calcAccelerationDeltasMultiDof solve per dof (the
  /// reference coordinate_mobility is tested against; it clears the forces applied for
  /// the next step, so call it between a step and the next apply).
  void coordinate_mobility_by_solves(const BodyState& state,
                                     std::vector<std::vector<double>>& out) const;
  /// For the tests of PhysicsOptions::factored_contacts: the largest difference, relative to
  /// the largest entry, between the factor's velocity change per unit impulse and Bullet's
  /// (calcAccelerationDeltasMultiDof) over `trials` random Jacobian rows at the current pose
  /// (dense, entries uniform in [-1, 1], from `seed`). Like coordinate_mobility_by_solves it
  /// clears the forces applied for the next step.
  double contact_response_mismatch(unsigned seed, int trials) const;
  /// For the tests of PhysicsOptions::factored_dynamics: the largest difference, relative to
  /// the largest entry, between the factor's accelerations (MultibodyInertia::accelerations)
  /// and Bullet's articulated-body pass over `trials` random states at the current pose
  /// (rates uniform in [-2, 2] rad/s or m/s, joint torques in [-50, 50] N m, each body's
  /// force in [-100, 100] N and torque in [-10, 10] N m, from `seed`; with
  /// `gyroscopic_term` false the factor's side leaves its bodies' w x I w out, to show the
  /// test can fail). The rates are put back; like coordinate_mobility_by_solves it clears the
  /// forces applied for the next step.
  double forward_dynamics_mismatch(unsigned seed, int trials, bool gyroscopic_term = true) const;
  /// For the tests of the factored contact Jacobians: the largest difference, relative to
  /// the largest entry, between MultibodyInertia's contact Jacobian and Bullet's
  /// (fillContactJacobianMultiDof) over `trials` random contacts at the current pose (a
  /// random body, a point within 0.2 m of its frame, a random direction, from `seed`); more
  /// than 1 where one has a zero the other has not.
  double contact_jacobian_mismatch(unsigned seed, int trials) const;

  /// Bullet-side facts for tests and docs.
  int bullet_link_count() const;
  int bullet_dof_count() const;
  /// Sum of Bullet's base and link masses [kg] (model mass + the tiny link masses).
  double bullet_mass() const;
  /// Segment whose collider holds segment `s` (itself, or the parent it was merged into).
  int host_segment(int s) const;

  struct Impl;  ///< the Bullet objects (src/physics only)

 private:
  /// Coordinate mobilities from `block(dof_offset, count)`: the block of M^-1 on a link's
  /// Bullet dofs. `valid` false gives zeros.
  template <typename Block>
  void mobility_from_blocks(const BodyState& state, bool valid,
                            std::vector<std::vector<double>>& out, const Block& block) const;

  Model model_;
  PhysicsOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vibwalk
