// Walking measures over the steps of a run (issue 16, docs/walking.md "Measures"): from the
// feet's vertical loads (gait_events.hpp), the feet's and the COM's positions relative to the
// walkway, and the trunk's mediolateral position. Pure, no physics: the runner turns each
// substep's BodyState into a WalkingSample.
//
// A step runs from one foot's heel strike to the other foot's next heel strike. Per step:
//   step_time [s]       t_1 - t_0;
//   cadence [steps/min] 60 / step_time;
//   step_length [m]     the striking foot's x minus the other foot's x at t_1 (forward, +X);
//   step_width [m]      |z of the striking foot - z of the other foot| at t_1;
//   speed [m/s]         the COM's forward travel over the step / step_time;
//   double_support_fraction [-] the time both feet are in stance within [t_0, t_1) / step_time;
//   mos_ml_heel_strike [m] Hof (2005): at t_1, the striking foot's z minus the XcoM's z,
//       signed so that positive is the XcoM medial to that foot (right foot: +Z is lateral);
//       XcoM = z + v_z / omega_0, omega_0 = sqrt(g / l), l the leg length; z and v_z relative
//       to the walkway (its frame accelerates; Hof's form is the inertial one: a limit);
//   trunk_ml_sway [m]   the trunk's mediolateral range (max - min) over the step, relative
//       to the walkway;
//   metabolic_power [W/kg] the step's metabolic energy / (body mass x step_time), the energy
//       the sum of each sample's metabolic_power [W] times the time since the last sample
//       (the rate of the substep that ended at the sample), split at the heel strikes;
//   cost_of_transport [J/(kg m)] the step's metabolic energy / (body mass x the COM's forward
//       travel over the step); a step whose COM does not move forward has none.
// A heel strike of the same foot as the last one starts a new step without ending one. The
// values at a heel strike are the first sample's at or after it.
//
// Debounce (GaitDebounce): a foot's contact change (a threshold crossing of its load, the
// rule of gait_events.hpp) is an event only once the foot has been in its accepted phase
// for at least min_stance (in stance) or min_swing (in swing) since its last accepted event:
// a bounce that ends sooner is ignored; a change that lasts is accepted at the later of its
// crossing and the end of that minimum. The walking controller's phase does the same
// (walking_debounced_contact). The first sample's state is accepted with no event.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "vibwalk/sim/measures/gait_events.hpp"

namespace vibwalk::measures {

struct WalkingSample {
  double t = 0;                              ///< [s]
  std::array<double, 2> load{};              ///< vertical load per foot [N] (left, right)
  std::array<double, 2> foot_x{}, foot_z{};  ///< each foot's position [m], world
  double com_x = 0, com_z = 0, com_vz = 0;   ///< [m], [m], [m/s], world
  double trunk_z = 0;                        ///< the trunk's mediolateral position [m]
  double walkway_z = 0, walkway_vz = 0;      ///< the walkway's motion [m], [m/s]
  /// [W] the whole body's metabolic rate over the substep that ended at t (0: none known)
  double metabolic_power = 0;
};

/// [s] the default minimum phase time of the measures' events when the walking controller
/// sets none. Measured reason: in the 60 s planar run (walking_planar.xml, docs/walking.md)
/// every contact phase of a foot lasts either under 0.031 s (the foot bouncing at
/// touch-down or lift-off) or over 0.53 s (a stance or swing); 0.05 s is the debounce the
/// planar tuning's phase used and lies between the two.
constexpr double kDefaultMinPhaseTime = 0.05;

/// The minimum times [s] a foot stays in stance and in swing before its next event (0: no
/// debounce, every threshold crossing is an event).
struct GaitDebounce {
  double min_stance = kDefaultMinPhaseTime;
  double min_swing = kDefaultMinPhaseTime;
};

/// Mean, standard deviation (population) and coefficient of variation (std / |mean|; 0 for a
/// zero mean) over the steps, with the unit.
struct StepStat {
  double mean = 0, std = 0, cv = 0;
  int n = 0;
  std::string unit;
};

struct WalkingSummary {
  std::vector<GaitEvent> events;  ///< every heel strike and toe-off, in time order
  int steps = 0;
  /// [s] the steps counted close at or before this time (summary's `until`; +inf: all)
  double until = std::numeric_limits<double>::infinity();
  StepStat speed, step_length, step_width, step_time, cadence, double_support_fraction,
      mos_ml_heel_strike, trunk_ml_sway, metabolic_power, cost_of_transport;
};

class WalkingMeasures {
 public:
  /// `threshold` [N]: the stance load (stance_threshold); `leg_length` [m] > 0 for the XcoM;
  /// `g` [m/s^2]; `body_mass` [kg] > 0 for the metabolic measures. Throws
  /// std::invalid_argument on a leg length, g or body mass that is not > 0
  /// ("walking measures: leg length must be > 0, got -1") or a debounce time < 0
  /// ("walking measures: min_stance must be >= 0, got -1").
  WalkingMeasures(double threshold, double leg_length, double g, double body_mass,
                  GaitDebounce debounce = {});
  /// One sample; samples come in time order. Streaming: memory grows with the steps, not
  /// with the samples (the window runs for hours).
  void add(const WalkingSample& s);
  /// The steps whose closing heel strike is at or before `until` [s] (default: all), and
  /// every event. The runner passes a fallen run's standing span end (the last time the XcoM
  /// was inside the base of support before the fall), so that the fall's stumbling steps
  /// stay out of the means.
  WalkingSummary summary(double until = std::numeric_limits<double>::infinity()) const;

 private:
  /// A heel strike at time t between the last sample and `s`; closes the step it ends.
  void heel_strike(int side, double t, const WalkingSample& s);

  /// This interval's accepted events (at most one a foot), in time order.
  int accepted_events(const WalkingSample& s, GaitEvent found[2]);

  double threshold_, omega0_, body_mass_;
  GaitDebounce debounce_;
  bool have_prev_ = false;
  std::array<bool, 2> stance_{};       ///< each foot's accepted phase
  std::array<double, 2> changed_t_{};  ///< [s] each foot's last accepted event (-inf: none)
  WalkingSample prev_;
  std::vector<GaitEvent> events_;
  // The step in progress: from the last heel strike (side -1: none yet).
  int step_side_ = -1;
  double step_t_ = 0, step_com_x_ = 0, step_both_ = 0, trunk_lo_ = 0, trunk_hi_ = 0;
  double step_energy_ = 0;  ///< [J] since the step's heel strike
  /// One closed step: its closing heel strike's time and its values (cot: NaN when the COM
  /// did not move forward over it).
  struct Step {
    double t_end, speed, length, width, time, ds, mos, sway, power, cot;
  };
  std::vector<Step> steps_;
};

}  // namespace vibwalk::measures
