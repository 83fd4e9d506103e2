// The Bullet objects behind PhysicsWorld (private to src/physics).
#pragma once

#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "articulated_caches.hpp"
#include "coordinate_limit.hpp"
#include "factored_world.hpp"
#include "mass_matrix.hpp"
#include "sagittal_hold.hpp"
#include "sparse_row_solver.hpp"
#include "vibwalk/physics/physics_world.hpp"

namespace vibwalk {

/// Collision groups (bits above Bullet's default filter bits).
constexpr int kPlatformGroup = 1 << 8;
constexpr int kBodyGroup = 1 << 9;   ///< every segment that is not in a leg
constexpr int kLegLGroup = 1 << 10;  ///< hip_l's subtree
constexpr int kLegRGroup = 1 << 11;  ///< hip_r's subtree

/// A link that carries no segment (the double hinge's intermediate link) or a zero-mass
/// segment that is a link of its own: Bullet's articulated-body algorithm is fine with it,
/// but a tiny mass keeps every link's spatial inertia regular.
constexpr double kTinyMass = 1e-6;     ///< [kg]
constexpr double kTinyInertia = 1e-9;  ///< [kg m^2]

struct JointMap {
  enum class Kind { revolute, double_hinge, spherical, fixed, merged };
  Kind kind = Kind::fixed;
  int link = -1;         ///< Bullet link of the child segment
  int first_link = -1;   ///< double hinge: the intermediate (massless) link
  int parent_link = -1;  ///< Bullet link of the parent segment (-1: base)
  /// revolute: [0]; double hinge: [0] flex on first_link, [1] abd on link.
  std::vector<btMultiBodyJointLimitConstraint*> limits;
  CoordinateLimit* ball_limit = nullptr;
};

struct PhysicsWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  SparseRowSolver solver;  ///< Bullet's solver without its zero terms (the same numbers)
  /// Bullet's world, with the body's forward dynamics from the factor when asked
  FactoredDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  ArticulatedCaches caches;  ///< Bullet's articulated-body caches, made when a row needs them

  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;

  std::unique_ptr<btBoxShape> platform_shape;
  std::unique_ptr<btDefaultMotionState> platform_motion;
  std::unique_ptr<btRigidBody> platform;
  double platform_half_height = 0;

  std::vector<int> seg_link;                 ///< Bullet link per segment (-1: base); merged: host's
  std::vector<int> host;                     ///< segment whose collider holds this one
  std::vector<Eigen::Vector3d> host_offset;  ///< merged segment's COM in the host frame [m]
  std::vector<int> foot_side;                ///< per segment: -1, kLeft, kRight
  std::vector<int> link_segment;             ///< per Bullet link: segment (-1: intermediate)
  int base_segment = 0;
  std::vector<JointMap> joints;
  btMultiBodyFixedConstraint* hold = nullptr;  ///< holds a non-root segment in space
  int held_segment = -1;
  SagittalHold* sagittal = nullptr;  ///< holds the root in the sagittal plane (or none)

  // scratch for read_state
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  std::vector<btVector3> omega, vel;
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  std::vector<btScalar> unit_force, response;
  bool stepped = false;  ///< Bullet's articulated inertias exist once a step has run
  /// coordinate_mobility's last answer and the generation it was computed in: reused
  /// within one step (a controller and the passive moments both ask for it).
  long generation = 0;  ///< counts set_pose and step calls
  long mobility_generation = -1;
  std::vector<std::vector<double>> mobility;
  /// the pose of the last step's start (or set_pose's) and its mass matrix
  MultibodyInertia inertia;
  /// The generation `inertia` was factored in, and whether M was positive definite.
  long factor_generation = -1;
  bool factor_ok = false;
  bool factored_contacts = true;  ///< PhysicsOptions::factored_contacts
  bool factored_dynamics = true;  ///< PhysicsOptions::factored_dynamics

  ~Impl();
  btTransform platform_transform(const PlatformState& pose) const;
};

/// Builds the multibody, colliders, limits and platform into `impl` (body_builder.cpp).
void build_body(const Model& model, const PhysicsOptions& options, PhysicsWorld::Impl& impl);

}  // namespace vibwalk
