// Joint-coordinate torques of the actuators' loads: what a set of point forces, segment
// torques and joint torques does to each joint coordinate (the generalized force,
// Q_i = sum over loads on the joint's distal subtree of (p - pivot) x F . a_i, plus the
// joint torques sent directly). Recorded as the `torque.muscle` channel, so point-path
// muscles show their joint moments too. Pure: model tree and body state only.
#pragma once

#include <vector>

#include "vibwalk/model/model.hpp"
#include "vibwalk/physics/body_state.hpp"

namespace vibwalk {

/// For each segment, the joints whose distal subtree holds it (precomputed once).
class JointSubtrees {
 public:
  explicit JointSubtrees(const Model& model);
  /// True if segment s moves with joint j's coordinates (s is j's child or below it).
  bool moves_with(int joint, int segment) const {
    return inside_[static_cast<size_t>(joint)][static_cast<size_t>(segment)];
  }
  /// Each segment's parent segment (-1: the root).
  const std::vector<int>& parents() const { return parent_; }
  /// The segments, every one before its parent (to sum over subtrees in one pass).
  const std::vector<int>& leaves_first() const { return leaves_first_; }

 private:
  std::vector<std::vector<bool>> inside_;
  std::vector<int> parent_, leaves_first_;
};

/// Per joint, per coordinate [N m] (locked joints: zeros).
std::vector<std::vector<double>> generalized_forces(const Model& model,
                                                    const JointSubtrees& subtrees,
                                                    const BodyState& state,
                                                    const BodyCommands& commands);

/// The same into `q`, reusing its storage (the step calls this).
void generalized_forces(const Model& model, const JointSubtrees& subtrees, const BodyState& state,
                        const BodyCommands& commands, std::vector<std::vector<double>>& q);

}  // namespace vibwalk
