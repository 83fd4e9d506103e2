#include "vibwalk/physics/physics_world.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "bullet_convert.hpp"
#include "vibwalk/physics/joint_angles.hpp"
#include "world_impl.hpp"

namespace vibwalk {

PhysicsWorld::Impl::~Impl() {
  for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
  if (platform) world.removeRigidBody(platform.get());
  for (auto& c : colliders) world.removeCollisionObject(c.get());
  if (body) world.removeMultiBody(body.get());
}

btTransform PhysicsWorld::Impl::platform_transform(const PlatformState& pose) const {
  // Rotate by roll about +X through the top surface's centre line (0, 0, z).
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(pose.roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d top(0, 0, pose.z);
  const Eigen::Vector3d centre = top + R * Eigen::Vector3d(0, -platform_half_height, 0);
  return btTransform(to_bt_matrix(R), to_bt(centre));
}

PhysicsWorld::PhysicsWorld(const Model& model, const PhysicsOptions& options)
    : model_(model), options_(options), impl_(std::make_unique<Impl>()) {
  build_body(model_, options_, *impl_);
  set_pose(forward_kinematics(model_, zero_angles(model_), Eigen::Vector3d::Zero(),
                              Eigen::Matrix3d::Identity()),
           zero_angles(model_));
}

PhysicsWorld::~PhysicsWorld() = default;

int PhysicsWorld::bullet_link_count() const {
  return impl_->body->getNumLinks();
}
int PhysicsWorld::bullet_dof_count() const {
  return impl_->body->getNumDofs();
}
double PhysicsWorld::bullet_mass() const {
  double m = impl_->body->getBaseMass();
  for (int i = 0; i < impl_->body->getNumLinks(); ++i) m += impl_->body->getLinkMass(i);
  return m;
}
int PhysicsWorld::host_segment(int s) const {
  return impl_->host[static_cast<size_t>(s)];
}

void PhysicsWorld::set_pose(const std::vector<SegmentPose>& pose, const JointAngles& q) {
  btMultiBody& mb = *impl_->body;
  const SegmentPose& root = pose[static_cast<size_t>(impl_->base_segment)];
  mb.setBasePos(to_bt(root.p_W));
  mb.setWorldToBaseRot(to_bt_quat(root.R_WB).inverse());
  mb.setBaseVel(btVector3(0, 0, 0));
  mb.setBaseOmega(btVector3(0, 0, 0));
  for (size_t j = 0; j < model_.joints.size(); ++j) {
    const Joint& joint = model_.joints[j];
    const JointMap& jm = impl_->joints[j];
    auto qi = [&](size_t i) { return i < q[j].size() ? q[j][i] : 0.0; };
    switch (jm.kind) {
      case JointMap::Kind::revolute:
        mb.setJointPos(jm.link, qi(0));
        mb.setJointVel(jm.link, 0);
        break;
      case JointMap::Kind::double_hinge:
        mb.setJointPos(jm.first_link, qi(0));
        mb.setJointPos(jm.link, qi(1));
        mb.setJointVel(jm.first_link, 0);
        mb.setJointVel(jm.link, 0);
        break;
      case JointMap::Kind::spherical: {
        // Bullet's spherical joint position is the quaternion of R_PC (child in parent).
        const Eigen::Quaterniond r(joint_rotation(joint, q[j]));
        const double qq[4] = {r.x(), r.y(), r.z(), r.w()};
        const double zero[3] = {0, 0, 0};
        mb.setJointPosMultiDof(jm.link, qq);
        mb.setJointVelMultiDof(jm.link, zero);
        break;
      }
      default:
        break;
    }
  }
  mb.clearForcesAndTorques();
  if (impl_->hold) {
    const SegmentPose& held = pose[static_cast<size_t>(impl_->held_segment)];
    impl_->hold->setPivotInB(to_bt(held.p_W));
    impl_->hold->setFrameInB(to_bt_matrix(held.R_WB));
  }
  if (impl_->sagittal) impl_->sagittal->capture();
  // Forget contact manifolds, cached pairs and the solver's random seed, so that a run
  // from this pose does not depend on what happened before (reset is repeatable).
  btOverlappingPairCache* pairs = impl_->world.getBroadphase()->getOverlappingPairCache();
  btCollisionObjectArray& objects = impl_->world.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i)
    if (objects[i]->getBroadphaseHandle())
      pairs->cleanProxyFromPairs(objects[i]->getBroadphaseHandle(), &impl_->dispatcher);
  impl_->solver.reset();
  // Bullet's articulated-body inertias for this pose (coordinate_mobility_by_solves reads
  // them): one forward-dynamics pass with dt = 0 and no forces changes no velocity.
  impl_->caches.invalidate();
  impl_->caches.ensure();
  mb.clearForcesAndTorques();
  impl_->stepped = true;
  ++impl_->generation;
  impl_->mobility_generation = -1;  // a new pose: no mobility to reuse
  impl_->world_to_local.resize(mb.getNumLinks() + 1);
  impl_->local_origin.resize(mb.getNumLinks() + 1);
  mb.updateCollisionObjectWorldTransforms(impl_->world_to_local, impl_->local_origin);
}

void PhysicsWorld::set_root_velocity(const Eigen::Vector3d& v_W, const Eigen::Vector3d& w_W) {
  impl_->body->setBaseVel(to_bt(v_W));
  impl_->body->setBaseOmega(to_bt(w_W));
}

PlatformState PhysicsWorld::platform_pose() const {
  if (!impl_->platform) return {};
  const btTransform& tr = impl_->platform->getWorldTransform();
  const Eigen::Matrix3d R = to_eigen(tr.getBasis());
  const Eigen::Vector3d top =
      to_eigen(tr.getOrigin()) + R * Eigen::Vector3d(0, impl_->platform_half_height, 0);
  PlatformState pose;
  pose.z = top.z();
  pose.roll = std::atan2(R(2, 1), R(1, 1));
  return pose;
}

void PhysicsWorld::set_platform(const PlatformState& pose) {
  if (impl_->platform) impl_->platform_motion->setWorldTransform(impl_->platform_transform(pose));
}

void PhysicsWorld::teleport_platform(const PlatformState& pose) {
  if (!impl_->platform) return;
  const btTransform tr = impl_->platform_transform(pose);
  impl_->platform_motion->setWorldTransform(tr);
  impl_->platform->setWorldTransform(tr);
  impl_->platform->setInterpolationWorldTransform(tr);
  impl_->platform->setLinearVelocity(btVector3(0, 0, 0));
  impl_->platform->setAngularVelocity(btVector3(0, 0, 0));
  impl_->world.updateSingleAabb(impl_->platform.get());
}

void PhysicsWorld::apply(const BodyCommands& commands, const BodyState& state) {
  btMultiBody& mb = *impl_->body;
  auto add_force = [&](int link, const btVector3& f) {
    if (link < 0)
      mb.addBaseForce(f);
    else
      mb.addLinkForce(link, f);
  };
  auto add_torque = [&](int link, const btVector3& t) {
    if (link < 0)
      mb.addBaseTorque(t);
    else
      mb.addLinkTorque(link, t);
  };
  for (const PointForce& f : commands.forces) {
    const int host = impl_->host[static_cast<size_t>(f.segment)];
    const int link = impl_->seg_link[static_cast<size_t>(host)];
    const Eigen::Vector3d& com = state.segments[static_cast<size_t>(host)].pose.p_W;
    add_force(link, to_bt(f.force_W));
    add_torque(link, to_bt((f.point_W - com).cross(f.force_W)));
  }
  for (const SegmentTorque& t : commands.torques)
    add_torque(impl_->seg_link[static_cast<size_t>(t.segment)], to_bt(t.torque_W));
  for (size_t j = 0; j < model_.joints.size() && j < commands.joint_torques.size(); ++j) {
    const JointMap& jm = impl_->joints[j];
    const std::vector<double>& tau = commands.joint_torques[j];
    switch (jm.kind) {
      case JointMap::Kind::revolute:
        mb.addJointTorque(jm.link, tau[0]);
        break;
      case JointMap::Kind::double_hinge:
        mb.addJointTorque(jm.first_link, tau[0]);
        mb.addJointTorque(jm.link, tau[1]);
        break;
      case JointMap::Kind::spherical: {
        // Generalized forces Q on the coordinates -> a torque pair: Q = J^T tau_P.
        const Joint& joint = model_.joints[j];
        const Eigen::Matrix3d J = state_coordinate_jacobian(state, joint, j);
        if (std::fabs(J.determinant()) < 1e-9) break;
        const Eigen::Vector3d Q(tau[0], tau[1], tau[2]);
        const int p =
            joint.parent_index >= 0 ? joint.parent_index : model_.segment_index(joint.parent);
        const Eigen::Matrix3d& R_WP = state.segments[static_cast<size_t>(p)].pose.R_WB;
        const Eigen::Vector3d tau_W = R_WP * J.transpose().inverse() * Q;
        add_torque(jm.link, to_bt(tau_W));
        add_torque(jm.parent_link, to_bt(Eigen::Vector3d(-tau_W)));
        break;
      }
      default:
        break;
    }
  }
}

namespace {
/// The mass matrix factored at the pose as it is now (once per generation); false if M is
/// not positive definite.
bool current_factor(PhysicsWorld::Impl& impl) {
  if (impl.factor_generation != impl.generation) {
    impl.inertia.snapshot(*impl.body);
    impl.factor_ok = impl.inertia.factor(*impl.body);
    impl.factor_generation = impl.generation;
  }
  return impl.factor_ok;
}
}  // namespace

void PhysicsWorld::step(double h) {
  Impl& impl = *impl_;
  if (impl.factored_contacts) {
    // The contact rows' velocity changes from the mass matrix at this step's pose: the one
    // coordinate_mobility factored in this generation, or a new factor.
    const bool ok = current_factor(impl);
    impl.solver.set_factor(ok ? &impl.inertia : nullptr, impl.body.get());
    // The forward dynamics from the same factor (factored_world.cpp); Bullet's rows made in
    // this step then make Bullet's caches first (impl.caches).
    if (impl.factored_dynamics && ok)
      impl.world.set_factored(&impl.inertia, impl.body.get(), &impl.caches);
  }
  // A joint limit makes rows only while it is violated, and Bullet writes a row's impulse
  // back to its constraint only when the row exists: without this, a limit that acted once
  // kept reporting its last impulse (the default scenario's left knee read 14.7 N m for the
  // whole run after its first step). Its impulses start each step at 0; no row reads them
  // (the solver starts every limit row at 0), so the motion is the same.
  for (const JointMap& jm : impl.joints) {
    for (btMultiBodyJointLimitConstraint* limit : jm.limits)
      for (int r = 0; r < limit->getNumRows(); ++r) limit->internalSetAppliedImpulse(r, 0);
    if (jm.ball_limit)
      for (int r = 0; r < jm.ball_limit->getNumRows(); ++r)
        jm.ball_limit->internalSetAppliedImpulse(r, 0);
  }
  impl_->world.stepSimulation(h, 0, h);
  impl.solver.set_factor(nullptr, nullptr);
  impl.world.set_factored(nullptr, nullptr, nullptr);
  impl_->stepped = true;
  ++impl_->generation;
}

void PhysicsWorld::coordinate_mobility(const BodyState& state,
                                       std::vector<std::vector<double>>& out) const {
  Impl& impl = *impl_;
  if (impl.mobility_generation == impl.generation) {
    out = impl.mobility;
    return;
  }
  const bool ok = current_factor(impl) && impl.stepped;
  mobility_from_blocks(state, ok, out, [&](int offset, int count) {
    return impl.inertia.inverse_block(offset, count);
  });
  impl.mobility = out;
  impl.mobility_generation = impl.generation;
}

void PhysicsWorld::coordinate_mobility_by_solves(const BodyState& state,
                                                 std::vector<std::vector<double>>& out) const {
  Impl& impl = *impl_;
  btMultiBody& mb = *impl.body;
  const size_t n = static_cast<size_t>(6 + mb.getNumDofs());
  impl.unit_force.assign(n, 0.0);
  impl.response.assign(n, 0.0);
  // Bullet's articulated-body inertias at the pose as it is now: a forward-dynamics pass
  // with dt = 0 changes no velocity (Bullet's own from the last step belong to the pose
  // at the step's start, while its solves below use the link transforms of its end).
  {
    btAlignedObjectArray<btScalar> r;
    btAlignedObjectArray<btVector3> v;
    btAlignedObjectArray<btMatrix3x3> m;
    mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, r, v, m, false, false, false);
    mb.clearForcesAndTorques();
  }
  // Bullet's response to a unit generalized force on each dof: one column of M^-1 per
  // solve.
  mobility_from_blocks(state, impl.stepped, out, [&](int offset, int count) {
    Eigen::Matrix3d block = Eigen::Matrix3d::Zero();
    const size_t k = static_cast<size_t>(6 + offset);
    for (int d = 0; d < count; ++d) {
      impl.unit_force[k + static_cast<size_t>(d)] = 1.0;
      mb.calcAccelerationDeltasMultiDof(impl.unit_force.data(), impl.response.data(),
                                        impl.scratch_r, impl.scratch_v);
      impl.unit_force[k + static_cast<size_t>(d)] = 0.0;
      for (int e = 0; e < count; ++e) block(e, d) = impl.response[k + static_cast<size_t>(e)];
    }
    return block;
  });
}

namespace {
/// The largest difference of two vectors relative to `slow`'s largest entry; with `pattern`,
/// more than 1 where one has a zero the other has not.
double relative_difference(const std::vector<double>& fast, const std::vector<double>& slow,
                           bool pattern) {
  double largest = 0, diff = 0;
  bool same_zeros = true;
  for (size_t i = 0; i < slow.size(); ++i) {
    largest = std::max(largest, std::fabs(slow[i]));
    diff = std::max(diff, std::fabs(fast[i] - slow[i]));
    same_zeros = same_zeros && (slow[i] == 0) == (fast[i] == 0);
  }
  const double relative = diff / largest;
  return pattern && !same_zeros ? std::max(relative, 2.0) : relative;
}
}  // namespace

double PhysicsWorld::contact_response_mismatch(unsigned seed, int trials) const {
  Impl& impl = *impl_;
  btMultiBody& mb = *impl.body;
  {
    // Bullet's articulated-body inertias at the pose as it is now (see above).
    btAlignedObjectArray<btScalar> r;
    btAlignedObjectArray<btVector3> v;
    btAlignedObjectArray<btMatrix3x3> m;
    mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, r, v, m, false, false, false);
    mb.clearForcesAndTorques();
  }
  MultibodyInertia inertia;
  inertia.snapshot(mb);
  if (!inertia.factor(mb)) return std::numeric_limits<double>::infinity();
  const size_t n = static_cast<size_t>(6 + mb.getNumDofs());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> jac(n), fast(n), slow(n);
  double worst = 0;
  for (int t = 0; t < trials; ++t) {
    for (double& x : jac) x = u(rng);
    inertia.response(jac.data(), fast.data());
    mb.calcAccelerationDeltasMultiDof(jac.data(), slow.data(), impl.scratch_r, impl.scratch_v);
    worst = std::max(worst, relative_difference(fast, slow, false));
  }
  return worst;
}

double PhysicsWorld::contact_jacobian_mismatch(unsigned seed, int trials) const {
  Impl& impl = *impl_;
  btMultiBody& mb = *impl.body;
  // Random contacts: a body (-1: the base), a point near its frame, a direction.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(-1, mb.getNumLinks() - 1);
  MultibodyInertia inertia;
  inertia.snapshot(mb);
  if (!inertia.factor(mb)) return std::numeric_limits<double>::infinity();
  std::vector<double> fast(6 + static_cast<size_t>(mb.getNumDofs())), slow(fast.size());
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  double worst = 0;
  for (int t = 0; t < trials; ++t) {
    const int link = pick(rng);
    const btVector3 origin =
        link < 0 ? mb.getBasePos() : mb.getLink(link).m_cachedWorldTransform.getOrigin();
    const btVector3 point = origin + btVector3(u(rng), u(rng), u(rng)) * 0.2;
    const btVector3 normal = btVector3(u(rng), u(rng), u(rng)).normalized();
    inertia.contact_jacobian(link, to_eigen(point), to_eigen(normal), fast.data());
    mb.fillContactJacobianMultiDof(link, point, normal, slow.data(), impl.scratch_r, impl.scratch_v,
                                   scratch_m);
    worst = std::max(worst, relative_difference(fast, slow, true));
  }
  return worst;
}

template <typename Block>
void PhysicsWorld::mobility_from_blocks(const BodyState& state, bool valid,
                                        std::vector<std::vector<double>>& out,
                                        const Block& block) const {
  const btMultiBody& mb = *impl_->body;
  out.resize(model_.joints.size());
  for (size_t j = 0; j < model_.joints.size(); ++j) {
    out[j].assign(model_.joints[j].coords.size(), 0.0);
    if (!valid) continue;
    const JointMap& jm = impl_->joints[j];
    auto single = [&](int link) {
      return std::max(0.0, block(mb.getLink(link).m_dofOffset, 1)(0, 0));
    };
    if (jm.kind == JointMap::Kind::revolute) {
      out[j][0] = single(jm.link);
    } else if (jm.kind == JointMap::Kind::double_hinge) {
      out[j][0] = single(jm.first_link);
      out[j][1] = single(jm.link);
    } else if (jm.kind == JointMap::Kind::spherical) {
      // The spherical dofs are the child's angular velocity relative to the parent, in the
      // child frame: qdot = J^-1 R_PC w_C. A unit Q_i is the torque R_PC^T J^-T e_i on them,
      // so qddot_i = e_i^T J^-1 R_PC B R_PC^T J^-T e_i with B the dofs' block of M^-1.
      const Joint& joint = model_.joints[j];
      const Eigen::Matrix3d J = state_coordinate_jacobian(state, joint, j);
      if (std::fabs(J.determinant()) < 1e-9) continue;
      const int p =
          joint.parent_index >= 0 ? joint.parent_index : model_.segment_index(joint.parent);
      const int c = joint.child_index >= 0 ? joint.child_index : model_.segment_index(joint.child);
      const Eigen::Matrix3d R_PC = state.segments[static_cast<size_t>(p)].pose.R_WB.transpose() *
                                   state.segments[static_cast<size_t>(c)].pose.R_WB;
      const Eigen::Matrix3d A = J.inverse() * R_PC;
      const Eigen::Matrix3d Q = A * block(mb.getLink(jm.link).m_dofOffset, 3) * A.transpose();
      for (size_t i = 0; i < 3; ++i)
        out[j][i] = std::max(0.0, Q(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)));
    }
  }
}

}  // namespace vibwalk
