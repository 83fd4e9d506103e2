// The platform's prescribed mediolateral (Z) motion and optional roll about X: a sine, a
// sum of sines, or a time series read from CSV. Pure functions of time; the physics layer
// moves its kinematic box to these poses (DESIGN "One step", step 1).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vibwalk/physics/body_state.hpp"

namespace vibwalk {

/// amplitude * sin(2 pi frequency t + phase).
struct Sine {
  double amplitude = 0;  ///< [m] for z, [deg] for roll
  double frequency = 0;  ///< [Hz]
  double phase_deg = 0;  ///< [deg]
};

class PlatformMotion {
 public:
  /// No motion.
  PlatformMotion() = default;
  static PlatformMotion sine(double amplitude, double frequency, double phase_deg = 0);
  static PlatformMotion sines(std::vector<Sine> z);
  /// z(t) through the samples (t strictly increasing, at least two) by cubic Hermite
  /// interpolation with finite-difference tangents (Catmull-Rom on a non-uniform grid):
  /// position and velocity continuous, acceleration piecewise linear. Before the first and
  /// after the last sample z holds the end value, velocity and acceleration are 0.
  static PlatformMotion series(std::vector<double> t, std::vector<double> z);
  /// Reads "time,z" rows ([s], [m]); an optional first line "time,z"; blank lines and lines
  /// starting with '#' are skipped. On a problem returns nothing and sets `error` to
  /// "path:line: error: message" ("path: error: message" for whole-file problems).
  static std::optional<PlatformMotion> from_csv(const std::string& path, std::string* error);
  static std::optional<PlatformMotion> from_csv_text(const std::string& text,
                                                     const std::string& path, std::string* error);

  /// Adds a roll about +X (amplitudes in degrees), through the top surface's centre line.
  PlatformMotion& with_roll(std::vector<Sine> roll_deg);

  /// Fades the whole motion (z and roll) in over its first `seconds` (0: none): the motion
  /// times e(t / seconds), e(u) = 10u^3 - 15u^4 + 6u^5 (quintic smoothstep), whose first and
  /// second derivatives are 0 at both ends, so that position, velocity and acceleration
  /// start from 0 and join the full motion without a step.
  PlatformMotion& with_ramp(double seconds);
  double ramp() const { return ramp_; }

  /// Position, velocity and acceleration at time t (analytic for the sines).
  PlatformState at(double t) const;

  const std::vector<Sine>& z_sines() const { return z_; }
  bool is_series() const { return !t_.empty(); }

 private:
  PlatformState unramped(double t) const;
  std::vector<Sine> z_;
  std::vector<Sine> roll_;
  std::vector<double> t_, zs_, slope_;  ///< series samples and Hermite tangents
  double ramp_ = 0;                     ///< [s] fade-in (with_ramp)
};

}  // namespace vibwalk
