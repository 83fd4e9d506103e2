// Runs a standing case for the control tests: a model file and overrides compiled by
// setup::compile into a setup::Run (the one way a run starts from files, issue 12), stepped
// until the end or a fall, feeding the test's own measures every substep.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "vibwalk/model/number_format.hpp"
#include "vibwalk/setup/run.hpp"
#include "vibwalk/setup/run_setup.hpp"
#include "vibwalk/sim/control/reflex.hpp"
#include "vibwalk/sim/measures/standing_measures.hpp"

namespace vibwalk::test {

/// Compiles `model_rel` (relative to the source tree) with "key=value" overrides; throws the
/// compile step's diagnostics when it fails.
inline std::shared_ptr<const setup::RunSetup> compile_or_throw(
    const std::string& model_rel, const std::vector<std::string>& sets) {
  setup::SetupRequest request;
  request.path = std::string(VIBWALK_SOURCE_DIR) + "/" + model_rel;
  for (const std::string& text : sets) {
    std::string problem;
    const auto o = setup::parse_assignment(text, &problem, "test");
    if (!o) throw std::runtime_error(problem);
    request.overrides.push_back(*o);
  }
  Diagnostics diag;
  auto r = setup::compile(request, diag);
  if (!r) throw std::runtime_error(diag.format());
  return r;
}

/// The overrides of a free body standing on a still platform for `duration` s: constant
/// excitations of 0.05 (the muscles start at that activation), the controller's mobility
/// from the simulation, its gains as written (not scaled to the subject), the PD law of
/// pd_default_params(). Only one channel is recorded (the tests read the state).
inline std::vector<std::string> standing_sets(const std::string& controller, double duration) {
  return {"duration=" + format_double(duration),
          "root=free",
          "controller=" + controller,
          "controller.mobility=simulation",
          "controller.gain_scaling=none",
          "controller.law=implicit_damping",
          "excitation.*=0.05",
          "record.channels=com.y"};
}

/// A sine of the platform: amplitude [m], frequency [Hz], phase [deg].
inline std::vector<std::string> platform_sets(double amplitude, double frequency, double phase) {
  return {"platform.motion=sine", "platform.amplitude=" + format_double(amplitude),
          "platform.frequency=" + format_double(frequency),
          "platform.phase=" + format_double(phase)};
}

/// The reflex start pose of `p` as initial.* overrides (the reflex stands in the initial pose).
inline std::vector<std::string> start_pose_sets(const ReflexParams& p) {
  std::vector<std::string> out;
  for (const auto& [coord, deg] : p.start_pose_deg)
    out.push_back("initial." + coord + "=" + format_double(deg));
  return out;
}

/// `a` then `b`.
inline std::vector<std::string> joined(std::vector<std::string> a,
                                       const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct StandResult {
  measures::StandingSummary summary;
  std::string stop_message;
  double end_time = 0;
  double wall_s = 0;
  int min_points[2] = {1000, 1000};  ///< fewest contact points per foot after 0.5 s
};

/// Steps `run` until `duration` or a fall/guard stop, feeding the measures every substep;
/// `each_substep` (optional) sees the run after every substep.
inline StandResult run_standing(setup::Run& run, measures::StandingMeasures& meas, double duration,
                                const std::function<void(const setup::Run&)>& each_substep = {}) {
  StandResult r;
  const Simulation& sim = run.simulation();
  std::vector<double> act;
  const auto t0 = std::chrono::steady_clock::now();
  run.begin();
  while (sim.time() < duration - 0.5 * sim.substep()) {
    if (!run.step()) {
      r.stop_message = sim.stop_message().empty() ? run.non_finite() : sim.stop_message();
      break;
    }
    act.clear();
    for (const auto& rec : run.muscles().records()) act.push_back(rec.update.activation);
    meas.add(sim.state(), act);
    if (each_substep) each_substep(run);
    if (sim.time() > 0.5)
      for (int s = 0; s < 2; ++s)
        r.min_points[s] =
            std::min(r.min_points[s], sim.state().feet[static_cast<size_t>(s)].points);
    if (meas.fell()) break;
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.end_time = sim.time();
  r.summary = meas.summary();
  return r;
}

}  // namespace vibwalk::test
