#include "vibwalk/sim/generalized_forces.hpp"

#include <algorithm>

#include "vibwalk/physics/joint_angles.hpp"

namespace vibwalk {

namespace {
int child_of(const Model& m, const Joint& j) {
  return j.child_index >= 0 ? j.child_index : m.segment_index(j.child);
}
int parent_of(const Model& m, const Joint& j) {
  return j.parent_index >= 0 ? j.parent_index : m.segment_index(j.parent);
}
}  // namespace

JointSubtrees::JointSubtrees(const Model& model) {
  const size_t ns = model.segments.size();
  inside_.assign(model.joints.size(), std::vector<bool>(ns, false));
  // parent segment of every segment
  std::vector<int>& parent = parent_;
  parent.assign(ns, -1);
  for (const Joint& j : model.joints) {
    const int c = child_of(model, j), p = parent_of(model, j);
    if (c >= 0) parent[static_cast<size_t>(c)] = p;
  }
  // Deepest first: a segment's depth exceeds its parent's.
  std::vector<int> depth(ns, 0);
  for (size_t s = 0; s < ns; ++s)
    for (int k = parent[s], guard = 0; k >= 0 && guard <= static_cast<int>(ns);
         k = parent[static_cast<size_t>(k)], ++guard)
      ++depth[s];
  leaves_first_.resize(ns);
  for (size_t s = 0; s < ns; ++s) leaves_first_[s] = static_cast<int>(s);
  std::stable_sort(leaves_first_.begin(), leaves_first_.end(), [&](int a, int b) {
    return depth[static_cast<size_t>(a)] > depth[static_cast<size_t>(b)];
  });
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const int c = child_of(model, model.joints[j]);
    for (size_t s = 0; s < ns; ++s) {
      // walk up from s; it is inside if the walk meets the joint's child
      for (int k = static_cast<int>(s), guard = 0; k >= 0 && guard <= static_cast<int>(ns);
           k = parent[static_cast<size_t>(k)], ++guard) {
        if (k == c) {
          inside_[j][s] = true;
          break;
        }
      }
    }
  }
}

std::vector<std::vector<double>> generalized_forces(const Model& model,
                                                    const JointSubtrees& subtrees,
                                                    const BodyState& state,
                                                    const BodyCommands& commands) {
  std::vector<std::vector<double>> q;
  generalized_forces(model, subtrees, state, commands, q);
  return q;
}

void generalized_forces(const Model& model, const JointSubtrees& subtrees, const BodyState& state,
                        const BodyCommands& commands, std::vector<std::vector<double>>& q) {
  q.resize(model.joints.size());
  const bool loads = !commands.forces.empty() || !commands.torques.empty();
  // Each subtree's loads in one pass: per segment the force and the moment about the world
  // origin, then summed into the parents (leaves first). A joint's moment about its pivot
  // is then its child's subtree moment less pivot x its subtree force.
  const size_t ns = model.segments.size();
  std::vector<Eigen::Vector3d> force, moment;
  if (loads) {
    force.assign(ns, Eigen::Vector3d::Zero());
    moment.assign(ns, Eigen::Vector3d::Zero());
    for (const PointForce& f : commands.forces) {
      force[static_cast<size_t>(f.segment)] += f.force_W;
      moment[static_cast<size_t>(f.segment)] += f.point_W.cross(f.force_W);
    }
    for (const SegmentTorque& t : commands.torques)
      moment[static_cast<size_t>(t.segment)] += t.torque_W;
    for (int s : subtrees.leaves_first()) {
      const int p = subtrees.parents()[static_cast<size_t>(s)];
      if (p < 0) continue;
      force[static_cast<size_t>(p)] += force[static_cast<size_t>(s)];
      moment[static_cast<size_t>(p)] += moment[static_cast<size_t>(s)];
    }
  }
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    q[j].assign(joint.coords.size(), 0.0);
    if (joint.dof() == 0) continue;
    if (j < commands.joint_torques.size())
      for (size_t i = 0; i < q[j].size() && i < commands.joint_torques[j].size(); ++i)
        q[j][i] = commands.joint_torques[j][i];
    if (!loads) continue;
    // moment of the subtree's loads about the pivot, world frame
    const SegmentPose& P = state.segments[static_cast<size_t>(parent_of(model, joint))].pose;
    const Eigen::Vector3d pivot_W = P.point_W(joint.position);
    const size_t c = static_cast<size_t>(child_of(model, joint));
    const Eigen::Vector3d about_pivot = moment[c] - pivot_W.cross(force[c]);
    if (about_pivot.isZero(0)) continue;
    const CoordinateJacobian J = state_coordinate_jacobian(state, joint, j);  // parent frame
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1> Q =
        J.transpose() * (P.R_WB.transpose() * about_pivot);
    for (size_t i = 0; i < q[j].size(); ++i) q[j][i] += Q[static_cast<Eigen::Index>(i)];
  }
}

}  // namespace vibwalk
