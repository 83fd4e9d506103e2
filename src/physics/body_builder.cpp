// From a Model to a btMultiBody with colliders, joint limits and the platform box.
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "bullet_convert.hpp"
#include "world_impl.hpp"

namespace vibwalk {

namespace {

constexpr double kDeg = M_PI / 180.0;

int find_segment(const Model& m, const std::string& name) {
  for (size_t i = 0; i < m.segments.size(); ++i)
    if (m.segments[i].name == name) return static_cast<int>(i);
  return -1;
}

int parent_of(const Model& m, const Joint& j) {
  return j.parent_index >= 0 ? j.parent_index : find_segment(m, j.parent);
}
int child_of(const Model& m, const Joint& j) {
  return j.child_index >= 0 ? j.child_index : find_segment(m, j.child);
}

btVector3 link_inertia(const Segment& s) {
  const Eigen::Vector3d I = s.inertia.cwiseMax(kTinyInertia);
  return to_bt(I);
}
double link_mass(const Segment& s) {
  return s.mass > 0 ? s.mass : kTinyMass;
}

bool is_locked(const Joint& j) {
  return j.locked || j.type == JointType::fixed;
}

/// Shape of one segment placed in its host's frame at `offset` (merged segments) or 0.
void add_segment_shape(const Segment& s, const Eigen::Vector3d& offset, btCompoundShape& compound,
                       std::vector<std::unique_ptr<btCollisionShape>>& shapes) {
  if (s.radius <= 0) return;
  btTransform tr;
  tr.setIdentity();
  if (s.shape == ShapeKind::sphere || s.length <= 0) {
    shapes.push_back(std::make_unique<btSphereShape>(s.radius));
    tr.setOrigin(to_bt(offset));
  } else {
    // btCapsuleShape's cylinder runs along its local Y; turn Y onto the segment's axis and
    // centre it between the proximal and distal joint centres.
    shapes.push_back(std::make_unique<btCapsuleShape>(s.radius, s.length));
    const Eigen::Vector3d centre = offset + 0.5 * (s.proximal() + s.distal());
    const Eigen::Quaterniond rot =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), s.axis.normalized());
    tr.setOrigin(to_bt(centre));
    tr.setRotation(btQuaternion(rot.x(), rot.y(), rot.z(), rot.w()));
  }
  compound.addChildShape(tr, shapes.back().get());
}

}  // namespace

void build_body(const Model& model, const PhysicsOptions& options, PhysicsWorld::Impl& impl) {
  const int ns = static_cast<int>(model.segments.size());
  const int nj = static_cast<int>(model.joints.size());
  if (ns == 0) throw std::invalid_argument("model has no segments");

  // --- tree ---
  std::vector<std::vector<int>> child_joints(static_cast<size_t>(ns));
  std::vector<int> parent_joint(static_cast<size_t>(ns), -1);
  for (int j = 0; j < nj; ++j) {
    const Joint& joint = model.joints[static_cast<size_t>(j)];
    const int p = parent_of(model, joint), c = child_of(model, joint);
    if (p < 0 || c < 0)
      throw std::invalid_argument("joint " + joint.name + ": unknown parent or child segment");
    child_joints[static_cast<size_t>(p)].push_back(j);
    parent_joint[static_cast<size_t>(c)] = j;
  }
  const int root = 0;
  impl.base_segment = root;

  impl.joints.assign(static_cast<size_t>(nj), JointMap{});
  impl.seg_link.assign(static_cast<size_t>(ns), -1);
  impl.host.resize(static_cast<size_t>(ns));
  impl.host_offset.assign(static_cast<size_t>(ns), Eigen::Vector3d::Zero());
  for (int s = 0; s < ns; ++s) impl.host[static_cast<size_t>(s)] = s;

  // Locked joints to a zero-mass leaf (heel and pad spheres) are merged into the parent's
  // collider as a compound child: no link, no joint, no solver rows.
  auto merged = [&](int j) {
    const Joint& joint = model.joints[static_cast<size_t>(j)];
    const int c = child_of(model, joint);
    return is_locked(joint) && model.segments[static_cast<size_t>(c)].mass <= 0 &&
           child_joints[static_cast<size_t>(c)].empty();
  };

  // --- link order: depth first from the root, children in joint order ---
  std::vector<int> order;  // joints in link order
  std::function<void(int)> visit = [&](int s) {
    for (int j : child_joints[static_cast<size_t>(s)]) {
      order.push_back(j);
      visit(child_of(model, model.joints[static_cast<size_t>(j)]));
    }
  };
  visit(root);
  if (static_cast<int>(order.size()) != nj)
    throw std::invalid_argument("model joints do not form one tree from " +
                                model.segments[root].name);

  int nlinks = 0;
  for (int j : order) {
    const Joint& joint = model.joints[static_cast<size_t>(j)];
    if (merged(j)) continue;
    nlinks += (!is_locked(joint) && joint.type == JointType::double_hinge) ? 2 : 1;
  }

  const Segment& base = model.segments[root];
  const int held = options.root_held ? options.held_segment : -1;
  if (held >= ns) throw std::invalid_argument("held segment index out of range");
  const bool fixed_base = held == root;
  if (options.sagittal_plane && options.root_held)
    throw std::invalid_argument("the sagittal plane hold needs a free root, not a held one");
  impl.body =
      std::make_unique<btMultiBody>(nlinks, link_mass(base), link_inertia(base), fixed_base, false);
  btMultiBody& mb = *impl.body;
  impl.link_segment.assign(static_cast<size_t>(nlinks), -1);

  const btQuaternion identity = btQuaternion::getIdentity();
  int next = 0;
  for (int j : order) {
    const Joint& joint = model.joints[static_cast<size_t>(j)];
    JointMap& jm = impl.joints[static_cast<size_t>(j)];
    const int p = parent_of(model, joint), c = child_of(model, joint);
    const Segment& child = model.segments[static_cast<size_t>(c)];
    jm.parent_link = impl.seg_link[static_cast<size_t>(p)];
    const btVector3 to_pivot = to_bt(joint.position);  // parent COM -> pivot, parent frame
    const btVector3 from_pivot =
        to_bt(Eigen::Vector3d(-joint.child_position));  // pivot -> child COM, child frame
    if (merged(j)) {
      jm.kind = JointMap::Kind::merged;
      impl.host[static_cast<size_t>(c)] = impl.host[static_cast<size_t>(p)];
      impl.host_offset[static_cast<size_t>(c)] =
          impl.host_offset[static_cast<size_t>(p)] + joint.position - joint.child_position;
      impl.seg_link[static_cast<size_t>(c)] = jm.parent_link;
      continue;
    }
    const auto need_coords = [&](size_t n) {
      if (joint.coords.size() != n)
        throw std::invalid_argument("joint " + joint.name + ": " + to_string(joint.type) +
                                    " needs " + std::to_string(n) + " coordinates");
    };
    if (is_locked(joint)) {
      jm.kind = JointMap::Kind::fixed;
      jm.link = next++;
      mb.setupFixed(jm.link, link_mass(child), link_inertia(child), jm.parent_link, identity,
                    to_pivot, from_pivot);
    } else if (joint.type == JointType::hinge) {
      need_coords(1);
      jm.kind = JointMap::Kind::revolute;
      jm.link = next++;
      mb.setupRevolute(jm.link, link_mass(child), link_inertia(child), jm.parent_link, identity,
                       to_bt(joint.coords[0].axis), to_pivot, from_pivot, true);
    } else if (joint.type == JointType::double_hinge) {
      need_coords(2);
      jm.kind = JointMap::Kind::double_hinge;
      jm.first_link = next++;
      jm.link = next++;
      const btVector3 tiny(kTinyInertia, kTinyInertia, kTinyInertia);
      mb.setupRevolute(jm.first_link, kTinyMass, tiny, jm.parent_link, identity,
                       to_bt(joint.coords[0].axis), to_pivot, btVector3(0, 0, 0), true);
      mb.setupRevolute(jm.link, link_mass(child), link_inertia(child), jm.first_link, identity,
                       to_bt(joint.coords[1].axis), btVector3(0, 0, 0), from_pivot, true);
    } else {  // ball
      need_coords(3);
      Eigen::Matrix3d P;
      for (int i = 0; i < 3; ++i) P.row(i) = joint.coords[static_cast<size_t>(i)].axis.transpose();
      if (!(P * P.transpose()).isIdentity(1e-6))
        throw std::invalid_argument("joint " + joint.name +
                                    ": ball joint axes must be orthonormal");
      jm.kind = JointMap::Kind::spherical;
      jm.link = next++;
      mb.setupSpherical(jm.link, link_mass(child), link_inertia(child), jm.parent_link, identity,
                        to_pivot, from_pivot, true);
    }
    impl.seg_link[static_cast<size_t>(c)] = jm.link;
    impl.link_segment[static_cast<size_t>(jm.link)] = c;
  }

  mb.finalizeMultiDof();
  mb.setLinearDamping(0);
  mb.setAngularDamping(0);
  mb.setMaxCoordinateVelocity(options.max_coordinate_velocity);
  mb.setCanSleep(false);
  mb.setHasSelfCollision(options.leg_self_collision);
  mb.setUseGyroTerm(true);
  impl.world.setGravity(btVector3(0, -options.gravity, 0));
  impl.world.getSolverInfo().m_numIterations = options.solver_iterations;
  impl.world.getSolverInfo().m_leastSquaresResidualThreshold = options.solver_residual_threshold;
  impl.solver.set_sparse(options.sparse_rows);
  impl.solver.set_deferred_body_update(options.deferred_body_update);
  impl.factored_contacts = options.sparse_rows && options.factored_contacts;
  impl.solver.set_factored_limits(options.factored_limits);
  impl.solver.set_row_space(options.row_space);
  impl.factored_dynamics = impl.factored_contacts && options.factored_dynamics;
  impl.caches.set_body(&mb);
  impl.solver.set_articulated_caches(&impl.caches);
  impl.world.addMultiBody(&mb);

  // --- collision groups: legs are the subtrees below hip_l and hip_r ---
  std::vector<int> group(static_cast<size_t>(ns), kBodyGroup);
  impl.foot_side.assign(static_cast<size_t>(ns), -1);
  std::function<void(int, std::vector<int>&, int)> mark = [&](int s, std::vector<int>& v, int g) {
    v[static_cast<size_t>(s)] = g;
    for (int j : child_joints[static_cast<size_t>(s)])
      mark(child_of(model, model.joints[static_cast<size_t>(j)]), v, g);
  };
  for (const Joint& joint : model.joints) {
    if (joint.name == "hip_l") mark(child_of(model, joint), group, kLegLGroup);
    if (joint.name == "hip_r") mark(child_of(model, joint), group, kLegRGroup);
  }
  const int foot_l = find_segment(model, "foot_l"), foot_r = find_segment(model, "foot_r");
  if (foot_l >= 0) mark(foot_l, impl.foot_side, kLeft);
  if (foot_r >= 0) mark(foot_r, impl.foot_side, kRight);

  // --- colliders: one compound per host segment ---
  for (int s = 0; s < ns; ++s) {
    if (impl.host[static_cast<size_t>(s)] != s) continue;
    auto compound = std::make_unique<btCompoundShape>();
    add_segment_shape(model.segments[static_cast<size_t>(s)], Eigen::Vector3d::Zero(), *compound,
                      impl.shapes);
    for (int t = 0; t < ns; ++t)
      if (t != s && impl.host[static_cast<size_t>(t)] == s)
        add_segment_shape(model.segments[static_cast<size_t>(t)],
                          impl.host_offset[static_cast<size_t>(t)], *compound, impl.shapes);
    if (compound->getNumChildShapes() == 0) continue;
    const int link = impl.seg_link[static_cast<size_t>(s)];
    auto col = std::make_unique<btMultiBodyLinkCollider>(&mb, link);
    col->setCollisionShape(compound.get());
    // Contact friction and restitution are products of both objects' values: the body's
    // are 1, so the platform's (the model's) apply.
    col->setFriction(1.0);
    col->setRestitution(1.0);
    const int g = group[static_cast<size_t>(s)];
    int mask = kPlatformGroup;
    if (options.leg_self_collision && g == kLegLGroup) mask |= kLegRGroup;
    if (options.leg_self_collision && g == kLegRGroup) mask |= kLegLGroup;
    impl.world.addCollisionObject(col.get(), g, mask);
    if (link < 0) {
      mb.setBaseCollider(col.get());
    } else {
      mb.getLink(link).m_collider = col.get();
      mb.getLink(link).m_flags |= BT_MULTIBODYLINKFLAGS_DISABLE_ALL_PARENT_COLLISION;
    }
    impl.shapes.push_back(std::move(compound));
    impl.colliders.push_back(std::move(col));
  }

  // --- joint limits ---
  for (int j = 0; j < nj; ++j) {
    const Joint& joint = model.joints[static_cast<size_t>(j)];
    JointMap& jm = impl.joints[static_cast<size_t>(j)];
    auto revolute_limit = [&](int link, const JointCoordinate& c) {
      auto lim = std::make_unique<btMultiBodyJointLimitConstraint>(&mb, link, c.lo_deg * kDeg,
                                                                   c.hi_deg * kDeg);
      lim->setMaxAppliedImpulse(options.max_limit_impulse);
      lim->finalizeMultiDof();  // allocates the impulse slots read before the first step
      jm.limits.push_back(lim.get());
      impl.world.addMultiBodyConstraint(lim.get());
      impl.constraints.push_back(std::move(lim));
    };
    if (jm.kind == JointMap::Kind::revolute) {
      revolute_limit(jm.link, joint.coords[0]);
    } else if (jm.kind == JointMap::Kind::double_hinge) {
      revolute_limit(jm.first_link, joint.coords[0]);
      revolute_limit(jm.link, joint.coords[1]);
    } else if (jm.kind == JointMap::Kind::spherical) {
      auto lim = std::make_unique<CoordinateLimit>(&mb, jm.link, jm.parent_link, joint,
                                                   options.max_limit_impulse, &impl.caches);
      jm.ball_limit = lim.get();
      impl.world.addMultiBodyConstraint(lim.get());
      impl.constraints.push_back(std::move(lim));
    }
  }

  // --- a non-root segment held in space (placed by set_pose) ---
  if (held > root) {
    if (impl.host[static_cast<size_t>(held)] != held)
      throw std::invalid_argument("segment " + model.segments[static_cast<size_t>(held)].name +
                                  " is merged into its parent and cannot be held");
    btMatrix3x3 eye;
    eye.setIdentity();
    auto hold = std::make_unique<btMultiBodyFixedConstraint>(
        &mb, impl.seg_link[static_cast<size_t>(held)], nullptr, btVector3(0, 0, 0),
        btVector3(0, 0, 0), eye, eye);
    hold->setMaxAppliedImpulse(options.max_limit_impulse);
    impl.hold = hold.get();
    impl.held_segment = held;
    impl.world.addMultiBodyConstraint(hold.get());
    impl.constraints.push_back(std::move(hold));
  }

  // --- the root held in the sagittal plane (its plane and angles taken in set_pose) ---
  if (options.sagittal_plane) {
    auto hold = std::make_unique<SagittalHold>(
        &mb, options.max_limit_impulse, options.sagittal_max_force, options.sagittal_max_torque);
    impl.sagittal = hold.get();
    impl.world.addMultiBodyConstraint(hold.get());
    impl.constraints.push_back(std::move(hold));
  }

  // --- platform: kinematic box, top at y = 0 ---
  if (options.build_platform) {
    const Eigen::Vector3d half = 0.5 * model.platform.size;
    impl.platform_half_height = half.y();
    impl.platform_shape = std::make_unique<btBoxShape>(to_bt(half));
    impl.platform_motion = std::make_unique<btDefaultMotionState>(impl.platform_transform({}));
    btRigidBody::btRigidBodyConstructionInfo info(0.0, impl.platform_motion.get(),
                                                  impl.platform_shape.get());
    info.m_friction = model.platform.friction;
    info.m_restitution = model.platform.restitution;
    impl.platform = std::make_unique<btRigidBody>(info);
    impl.platform->setCollisionFlags(impl.platform->getCollisionFlags() |
                                     btCollisionObject::CF_KINEMATIC_OBJECT);
    impl.platform->setActivationState(DISABLE_DEACTIVATION);
    if (options.contact_stiffness > 0)
      impl.platform->setContactStiffnessAndDamping(options.contact_stiffness,
                                                   options.contact_damping);
    impl.world.addRigidBody(impl.platform.get(), kPlatformGroup,
                            kBodyGroup | kLegLGroup | kLegRGroup);
  }
}

}  // namespace vibwalk
