// A body state by hand for the measures tests: the model's standing pose at rest (zero
// angles), its COM, everything else zero.
#pragma once

#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/model/model.hpp"
#include "vibwalk/physics/body_state.hpp"

namespace vibwalk::test {

inline BodyState standing_state(const Model& m) {
  BodyState s = BodyState::zeros(m);
  const auto pose = standing_pose(m, zero_angles(m));
  for (size_t i = 0; i < pose.size(); ++i) s.segments[i].pose = pose[i];
  s.com_W = centre_of_mass(m, pose);
  return s;
}

}  // namespace vibwalk::test
