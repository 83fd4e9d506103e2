// Observers of a run's recorded samples: the channel files, the study's measures and the
// window's recorder all attach to a run this way, as controllers attach as actuators.
#pragma once

#include <vector>

#include "vibwalk/physics/body_state.hpp"
#include "vibwalk/sim/muscle_set.hpp"

namespace vibwalk {

/// One recorded sample: the state after a substep (or the initial state), the muscles'
/// records of that substep and the selected channels' values (time first).
struct Sample {
  long step = 0;
  const BodyState& state;
  const std::vector<MuscleRecord>& muscles;
  const std::vector<double>& row;
};

class SampleObserver {
 public:
  virtual ~SampleObserver() = default;
  virtual void on_sample(const Sample& sample) = 0;
};

}  // namespace vibwalk
