// Reading the body's state back from Bullet after a step.
#include <cmath>

#include "bullet_convert.hpp"
#include "vibwalk/physics/joint_angles.hpp"
#include "world_impl.hpp"

namespace vibwalk {

namespace {

void read_contacts(const PhysicsWorld::Impl& impl, double h, BodyState& state) {
  for (FootContact& f : state.feet) f = FootContact{};
  state.max_penetration = 0;
  state.contact_points = 0;
  state.self_contact_points = 0;
  std::array<double, 2> weight{0, 0};
  std::array<Eigen::Vector3d, 2> moment{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> velocity{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  btCollisionDispatcher& dispatcher = const_cast<btCollisionDispatcher&>(impl.dispatcher);
  const int n = dispatcher.getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* man = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* a = man->getBody0();
    const btCollisionObject* b = man->getBody1();
    const bool platform_is_b = impl.platform && b == impl.platform.get();
    if (!platform_is_b && a != impl.platform.get()) {
      for (int k = 0; k < man->getNumContacts(); ++k)
        if (man->getContactPoint(k).getDistance() <= 0) ++state.self_contact_points;
      continue;
    }
    const btMultiBodyLinkCollider* col = btMultiBodyLinkCollider::upcast(platform_is_b ? a : b);
    if (!col) continue;
    const int seg =
        col->m_link < 0 ? impl.base_segment : impl.link_segment[static_cast<size_t>(col->m_link)];
    const int side = seg < 0 ? -1 : impl.foot_side[static_cast<size_t>(seg)];
    // The normal points from B to A; impulses push A along +normal and +friction dirs.
    const double sign = platform_is_b ? 1.0 : -1.0;
    for (int k = 0; k < man->getNumContacts(); ++k) {
      const btManifoldPoint& pt = man->getContactPoint(k);
      // Points a little apart (within Bullet's contact threshold) may carry impulse too.
      if (pt.getDistance() > 0 && pt.getAppliedImpulse() <= 0) continue;
      ++state.contact_points;
      state.max_penetration = std::max(state.max_penetration, -pt.getDistance());
      if (side < 0) continue;
      const btVector3 imp = pt.m_normalWorldOnB * pt.getAppliedImpulse() +
                            pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                            pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
      const Eigen::Vector3d f = sign * to_eigen(imp) / h;
      const Eigen::Vector3d on_platform =
          to_eigen(platform_is_b ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
      const Eigen::Vector3d on_body =
          to_eigen(platform_is_b ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      // The segment's frame is at its centre of mass (read_state fills it before this).
      const SegmentState& g = state.segments[static_cast<size_t>(seg)];
      const Eigen::Vector3d v_point = g.v_W + g.w_W.cross(on_body - g.pose.p_W);
      FootContact& foot = state.feet[static_cast<size_t>(side)];
      foot.force_W += f;
      ++foot.points;
      const double w = std::max(0.0, pt.getAppliedImpulse());
      weight[static_cast<size_t>(side)] += w;
      moment[static_cast<size_t>(side)] += w * on_platform;
      velocity[static_cast<size_t>(side)] += w * v_point;
    }
  }
  for (size_t s = 0; s < 2; ++s) {
    if (weight[s] <= 0) continue;
    state.feet[s].cop_W = moment[s] / weight[s];
    state.feet[s].contact_v_W = velocity[s] / weight[s];
  }
}

}  // namespace

void PhysicsWorld::read_state(double h, BodyState& state) const {
  Impl& impl = *impl_;
  btMultiBody& mb = *impl.body;
  const int nl = mb.getNumLinks();
  impl.world_to_local.resize(nl + 1);
  impl.local_origin.resize(nl + 1);
  impl.omega.resize(static_cast<size_t>(nl + 1));
  impl.vel.resize(static_cast<size_t>(nl + 1));
  mb.forwardKinematics(impl.world_to_local, impl.local_origin);
  mb.compTreeLinkVelocities(impl.omega.data(), impl.vel.data());

  if (state.segments.size() != model_.segments.size()) state = BodyState::zeros(model_);
  // Segments that are links (or the base), then merged ones from their host.
  for (size_t s = 0; s < model_.segments.size(); ++s) {
    if (impl.host[s] != static_cast<int>(s)) continue;
    const int idx = impl.seg_link[s] + 1;  // Bullet's arrays: 0 = base, i + 1 = link i
    const Eigen::Matrix3d R_WB = to_eigen(btMatrix3x3(impl.world_to_local[idx].inverse()));
    SegmentState& ss = state.segments[s];
    ss.pose.R_WB = R_WB;
    ss.pose.p_W = to_eigen(impl.local_origin[idx]);
    ss.w_W = R_WB * to_eigen(impl.omega[static_cast<size_t>(idx)]);
    ss.v_W = R_WB * to_eigen(impl.vel[static_cast<size_t>(idx)]);
  }
  for (size_t s = 0; s < model_.segments.size(); ++s) {
    const size_t hs = static_cast<size_t>(impl.host[s]);
    if (hs == s) continue;
    const SegmentState& host = state.segments[hs];
    SegmentState& ss = state.segments[s];
    const Eigen::Vector3d r_W = host.pose.R_WB * impl.host_offset[s];
    ss.pose.R_WB = host.pose.R_WB;
    ss.pose.p_W = host.pose.p_W + r_W;
    ss.w_W = host.w_W;
    ss.v_W = host.v_W + host.w_W.cross(r_W);
  }

  // Joint coordinates.
  state.ball_jacobians.resize(model_.joints.size());
  for (size_t j = 0; j < model_.joints.size(); ++j) {
    const Joint& joint = model_.joints[j];
    const JointMap& jm = impl.joints[j];
    std::vector<CoordinateState>& cs = state.joints[j];
    switch (jm.kind) {
      case JointMap::Kind::revolute:
        cs[0].angle = mb.getJointPos(jm.link);
        cs[0].rate = mb.getJointVel(jm.link);
        cs[0].torque_limit =
            (jm.limits[0]->getAppliedImpulse(0) - jm.limits[0]->getAppliedImpulse(1)) / h;
        break;
      case JointMap::Kind::double_hinge:
        cs[0].angle = mb.getJointPos(jm.first_link);
        cs[0].rate = mb.getJointVel(jm.first_link);
        cs[1].angle = mb.getJointPos(jm.link);
        cs[1].rate = mb.getJointVel(jm.link);
        for (size_t i = 0; i < 2; ++i)
          cs[i].torque_limit =
              (jm.limits[i]->getAppliedImpulse(0) - jm.limits[i]->getAppliedImpulse(1)) / h;
        break;
      case JointMap::Kind::spherical: {
        const int p =
            joint.parent_index >= 0 ? joint.parent_index : model_.segment_index(joint.parent);
        const int c =
            joint.child_index >= 0 ? joint.child_index : model_.segment_index(joint.child);
        const SegmentState& P = state.segments[static_cast<size_t>(p)];
        const SegmentState& C = state.segments[static_cast<size_t>(c)];
        const Eigen::Matrix3d R_PC = P.pose.R_WB.transpose() * C.pose.R_WB;
        const std::vector<double> q = ball_angles(joint, R_PC);
        BallJacobian& bj = state.ball_jacobians[j];
        bj.J = coordinate_jacobian(joint, q);
        bj.angles = {q[0], q[1], q[2]};
        bj.valid = true;
        const std::vector<double> qd =
            coordinate_rates(CoordinateJacobian(bj.J), P.pose.R_WB.transpose() * (C.w_W - P.w_W));
        for (size_t i = 0; i < 3; ++i) {
          cs[i].angle = q[i];
          cs[i].rate = qd[i];
          cs[i].torque_limit = jm.ball_limit->torque(static_cast<int>(i), h);
        }
        break;
      }
      default:
        break;
    }
  }

  // Whole-body centre of mass from the model's masses.
  double m = 0;
  Eigen::Vector3d mp = Eigen::Vector3d::Zero(), mv = Eigen::Vector3d::Zero();
  for (size_t s = 0; s < model_.segments.size(); ++s) {
    const double ms = model_.segments[s].mass;
    m += ms;
    mp += ms * state.segments[s].pose.p_W;
    mv += ms * state.segments[s].v_W;
  }
  if (m > 0) {
    state.com_W = mp / m;
    state.com_v_W = mv / m;
  }
  read_contacts(impl, h, state);
  if (impl.sagittal)
    for (int i = 0; i < 3; ++i) state.sagittal_hold[i] = impl.sagittal->getAppliedImpulse(i) / h;
}

}  // namespace vibwalk
