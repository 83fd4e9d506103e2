// Excitation schedules of the scenario file (constant, step, ramp, sine, pulse train,
// piecewise-linear table, CSV column) and the actuator that feeds them to the muscles each
// substep. See docs/scenario-format.md.
#pragma once

#include <string>
#include <vector>

#include "vibwalk/sim/actuator.hpp"
#include "vibwalk/sim/muscle_set.hpp"

namespace vibwalk {

enum class ScheduleKind { constant, step, ramp, sine, pulse, table, csv };
const char* to_string(ScheduleKind k);

/// One muscle's excitation e(t) [-]. The muscles clamp it to [0, 1].
struct ExcitationSchedule {
  ScheduleKind kind = ScheduleKind::constant;
  double value = 0;                  ///< constant
  double before = 0, after = 0;      ///< step: e before and from `at`
  double at = 0;                     ///< [s] step time
  double from = 0, to = 0;           ///< ramp: e at `start` and at `end`
  double start = 0, end = 0;         ///< [s] ramp interval; pulse train start
  double offset = 0, amplitude = 0;  ///< sine: offset + amplitude sin(2 pi f t + phase)
  double frequency = 0;              ///< [Hz] sine
  double phase_deg = 0;              ///< [deg] sine
  double low = 0, high = 0;          ///< pulse: e outside and inside a pulse
  double period = 0, width = 0;      ///< [s] pulse: period and pulse width
  std::vector<double> t, e;          ///< table and csv: samples (t strictly increasing)
  std::string file, column;          ///< csv: the file (as resolved) and its column

  static ExcitationSchedule constant_value(double v);
  /// e(t); piecewise-linear tables hold their end values outside their time range.
  double at_time(double time) const;
  /// Lowest and highest value it can take (for range checks).
  double min_value() const;
  double max_value() const;
  /// One line, e.g. "sine offset=0.1 amplitude=0.05 frequency=2 phase=0".
  std::string describe() const;
};

/// Sets each muscle's excitation from its schedule at the start of every substep. Add it
/// to the simulation before the MuscleSet.
class ExcitationController : public Actuator {
 public:
  /// `schedules` indexed like Model::muscles (and the MuscleSet).
  ExcitationController(MuscleSet& muscles, std::vector<ExcitationSchedule> schedules);
  void apply(double t, double h, const BodyState& state, BodyCommands& commands) override;
  /// The schedules' values at time t, for the initial activations.
  std::vector<double> values_at(double t) const;
  /// Replaces muscle i's schedule from the next substep (the window's sliders).
  void set_schedule(int i, ExcitationSchedule schedule);
  const std::vector<ExcitationSchedule>& schedules() const { return schedules_; }

 private:
  MuscleSet& muscles_;
  std::vector<ExcitationSchedule> schedules_;
};

}  // namespace vibwalk
