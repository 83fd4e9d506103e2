// Slip and lift-off of one foot (issue 18): fed one sample at a time with the foot's
// horizontal position relative to the platform and its vertical load, it keeps the largest
// sliding while the foot is loaded and the time it spends unloaded. Pure, no physics
// (docs/posture-control.md "Measures").
#pragma once

#include <Eigen/Core>

namespace vibwalk::measures {

class FootSlip {
 public:
  /// `load_threshold` [N]: the foot is loaded while its vertical force exceeds it (the
  /// runner uses 10% of body weight).
  explicit FootSlip(double load_threshold = 0) : threshold_(load_threshold) {}

  /// One sample at time t [s]: `xz` [m] the foot's horizontal position (x, z) relative to
  /// the platform, `vertical_force` [N] the platform's vertical force on it. Samples must
  /// come in time order.
  void add(double t, const Eigen::Vector2d& xz, double vertical_force);

  /// Largest horizontal distance [m] of the foot from where it stood at the start of its
  /// loaded stretch (consecutive loaded samples), over every loaded sample; 0 if never loaded.
  double slip_max() const { return slip_max_; }
  /// Sum over consecutive sample pairs (t_{i-1}, t_i] of t_i - t_{i-1} where sample i is
  /// unloaded [s] (the first sample opens the span and adds nothing).
  double unloaded_time() const { return unloaded_time_; }
  double load_threshold() const { return threshold_; }

 private:
  double threshold_;
  bool started_ = false, loaded_ = false;
  double t_prev_ = 0;
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();
  double slip_max_ = 0, unloaded_time_ = 0;
};

}  // namespace vibwalk::measures
