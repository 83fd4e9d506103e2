#include "vibwalk/sim/measures/foot_slip.hpp"

#include <algorithm>

namespace vibwalk::measures {

void FootSlip::add(double t, const Eigen::Vector2d& xz, double vertical_force) {
  const bool loaded = vertical_force > threshold_;
  if (started_ && !loaded) unloaded_time_ += t - t_prev_;
  if (loaded) {
    if (!loaded_) anchor_ = xz;  // a loaded stretch starts here
    slip_max_ = std::max(slip_max_, (xz - anchor_).norm());
  }
  loaded_ = loaded;
  started_ = true;
  t_prev_ = t;
}

}  // namespace vibwalk::measures
