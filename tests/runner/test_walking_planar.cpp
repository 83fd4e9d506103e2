// The shipped walkers (issue 16, docs/walking.md): walking_planar.xml (stage 2, its frontal
// plane held), walking.xml (the tuned 3D walker) and walking_calf.xml (stage 15: the ankle
// stop at 30 deg) walk 10 s without a fall, their mean speed over the steps in range, and two
// runs write identical summaries except for the wall-clock fields. What holds the stance
// ankle: walking.xml's 20 deg stop, walking_calf.xml's muscles. walking_robust.xml (stage 19)
// walks the minute on the 5 mm 1 Hz walkway where walking.xml falls. walking_converged.xml
// (stage 23: contact damping 2000 N s/m, substep 0.25 ms) walks the same at twice its substep.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario_files.hpp"
#include "vibwalk/runner/run.hpp"

using namespace vibwalk;
using namespace vibwalk::runner;

namespace {

nlohmann::json run_walker(const std::string& scenario, const std::string& name,
                          std::vector<std::string> sets = {"record.rate=10",
                                                           "record.channels=com.*"}) {
  RunRequest req;
  req.scenario_path = std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/" + scenario;
  req.out_dir = test::temp_dir(name) + "/out";
  // 10 s; by default few channels at 10 Hz: the test is about the summary.
  req.sets = {"duration=10", "snapshots.times="};
  req.sets.insert(req.sets.end(), sets.begin(), sets.end());
  Diagnostics d;
  auto run = prepare_run(req, d);
  if (!run) throw std::runtime_error(d.format());
  execute_run(run, req, RunHooks{});
  nlohmann::json s = nlohmann::json::parse(test::slurp(req.out_dir + "/summary.json"));
  // The only fields that depend on the wall clock.
  s.erase("wall_seconds");
  s.erase("real_time_factor");
  return s;
}

// 10 s of SCENARIO twice: no fall, at least 12 steps, the mean speed over the steps in
// (lo, hi) m/s, and the same summary both times.
void expect_walks_10s(const std::string& scenario, double lo, double hi) {
  const nlohmann::json a = run_walker(scenario, scenario + "_a");
  EXPECT_EQ(a["end"], "finished") << a["message"];
  EXPECT_TRUE(a["fall_time"].is_null());
  const nlohmann::json& w = a["measures"]["walking"];
  EXPECT_GE(w["steps"].get<int>(), 12);
  EXPECT_FALSE(w.contains("steps_until")) << "no fall: every step counts";
  EXPECT_GT(w["speed"]["mean"].get<double>(), lo);
  EXPECT_LT(w["speed"]["mean"].get<double>(), hi);
  const nlohmann::json b = run_walker(scenario, scenario + "_b");
  EXPECT_TRUE(a == b) << "two runs of " << scenario << " differ";
}

/// The least (most plantarflexing) value of the channel NAME over every substep of 10 s.
double channel_min(const nlohmann::json& summary, const std::string& name) {
  for (const nlohmann::json& c : summary["channels"])
    if (c["name"] == name) return c["min"].get<double>();
  throw std::runtime_error("no channel " + name);
}

/// 10 s of SCENARIO with the ankles' stop and muscle torques recorded at every 1 ms substep
/// (a channel's min is over the recorded rows).
nlohmann::json ankle_torques(const std::string& scenario) {
  return run_walker(scenario, scenario + "_ankle",
                    {"record.rate=1000", "record.channels=com.* joint.ankle_?.flex.torque.*"});
}

/// The relative change of measures.walking.NAME.mean from A to B.
double walking_change(const nlohmann::json& a, const nlohmann::json& b, const std::string& name) {
  const double va = a["measures"]["walking"][name]["mean"].get<double>();
  const double vb = b["measures"]["walking"][name]["mean"].get<double>();
  return std::fabs(vb - va) / std::fabs(va);
}

}  // namespace

TEST(WalkingPlanar, Walks10sInRangeAndDeterministic) {
  // 60 s: 91 steps at 1.12 +- 0.06 m/s over the steps (docs/walking.md); 10 s: at least 12
  // steps (0.66 s each after the first), the mean speed within 1.0-1.25 m/s.
  expect_walks_10s("walking_planar.xml", 1.0, 1.25);
}

TEST(WalkingXml, Walks10sInItsRangeAndDeterministic) {
  // Measured over 10 s: 15 steps at 0.82 +- 0.05 m/s. Its range, not issue 16's target
  // (1.1-1.5 m/s), which this walker does not reach (docs/walking.md).
  expect_walks_10s("walking.xml", 0.7, 0.95);
}

TEST(WalkingCalf, Walks10sInItsRangeAndDeterministic) {
  // Measured over 10 s: 15 steps at 0.78 m/s (docs/walking.md, "Stages 14-15").
  expect_walks_10s("walking_calf.xml", 0.65, 0.9);
}

TEST(WalkingCalf, TheMusclesNotTheStopHoldTheStanceAnkle) {
  // Measured over 10 s, every substep: walking.xml's stops reach -186 and -200 N m, its ankle
  // muscles -23 and -26 N m; walking_calf.xml's stops never act (exactly 0) and its muscles
  // reach -72 and -75 N m (negative: plantarflexing).
  const nlohmann::json stop = ankle_torques("walking.xml");
  const nlohmann::json calf = ankle_torques("walking_calf.xml");
  for (const char* side : {"l", "r"}) {
    const std::string j = std::string("joint.ankle_") + side + ".flex.torque.";
    EXPECT_LT(channel_min(stop, j + "limit"), -150.0) << side;
    EXPECT_GT(channel_min(stop, j + "muscle"), -30.0) << side;
    EXPECT_EQ(channel_min(calf, j + "limit"), 0.0) << side;
    EXPECT_LT(channel_min(calf, j + "muscle"), -60.0) << side;
  }
}

TEST(WalkingRobust, Walks10sInItsRangeAndDeterministic) {
  // Measured over 10 s: 15 steps at 0.76 m/s (docs/walking.md, "Stages 16-21").
  expect_walks_10s("walking_robust.xml", 0.65, 0.9);
}

TEST(WalkingRobust, WalksTheMinuteOnAWalkwayMoving5mmAt1HzWhereWalkingXmlFalls) {
  // Issue 16's robustness case. Measured: walking_robust.xml walks the 60 s; walking.xml falls
  // at 9.64 s (docs/walking.md, "How robust they are").
  const std::vector<std::string> moving = {"duration=60", "platform.amplitude=0.005",
                                           "platform.frequency=1", "record.rate=10",
                                           "record.channels=com.*"};
  const nlohmann::json robust = run_walker("walking_robust.xml", "robust_5mm_1Hz", moving);
  EXPECT_EQ(robust["end"], "finished") << robust["message"];
  EXPECT_TRUE(robust["fall_time"].is_null());
  const nlohmann::json tuned = run_walker("walking.xml", "walking_5mm_1Hz", moving);
  ASSERT_FALSE(tuned["fall_time"].is_null());
  EXPECT_LT(tuned["fall_time"].get<double>(), 20.0);
}

TEST(WalkingConverged, Walks10sInItsRangeAndDeterministic) {
  // Measured over 10 s at its 0.25 ms: 0.764 m/s (docs/walking.md, "Stage 23: a contact the
  // substep resolves").
  expect_walks_10s("walking_converged.xml", 0.65, 0.9);
}

TEST(WalkingConverged, ItsGaitMovesUnder1PercentFrom0_5To0_25msButNotWithTheModelsDamping) {
  // Issue 17's trust bar (under 2% at half the substep), for the means. Measured over 10 s,
  // 0.5 -> 0.25 ms: speed 0.767 -> 0.764 m/s (0.4%), step length 0.485 -> 0.485 m, cadence
  // 93.8 -> 93.5; the same walker on the model's 5000 N s/m damping: speed 0.760 -> 0.742 m/s
  // (2.4%), and a fall at 9.4 s at 0.125 ms (docs/walking.md, "Stage 23: a contact the substep
  // resolves").
  std::vector<std::string> half = {"record.rate=10", "record.channels=com.*", "substep=0.0005"};
  const nlohmann::json a = run_walker("walking_converged.xml", "converged_2h", half);
  const nlohmann::json b = run_walker("walking_converged.xml", "converged_h");
  ASSERT_TRUE(a["fall_time"].is_null() && b["fall_time"].is_null());
  EXPECT_LT(walking_change(a, b, "speed"), 0.01);
  EXPECT_LT(walking_change(a, b, "step_length"), 0.01);
  EXPECT_LT(walking_change(a, b, "cadence"), 0.01);
  EXPECT_LT(walking_change(a, b, "step_width"), 0.02);
  half.push_back("platform.contact_damping=5000");
  const nlohmann::json c = run_walker("walking_converged.xml", "damped_2h", half);
  const nlohmann::json d =
      run_walker("walking_converged.xml", "damped_h",
                 {"record.rate=10", "record.channels=com.*", "platform.contact_damping=5000"});
  ASSERT_TRUE(c["fall_time"].is_null() && d["fall_time"].is_null());
  EXPECT_GT(walking_change(c, d, "speed"), 0.02);
}

TEST(WalkingPlanarConverged, WalksInIssue16sSpeedRangeAndMovesUnder1PercentAtHalfItsSubstep) {
  // Stage 26 (docs/walking.md, "Stages 26-31"), held in the sagittal plane: measured over 10 s
  // at its 0.5 ms, 16 steps at 1.128 m/s, 0.666 m, 97.7 steps/min; at 0.25 ms 1.132 m/s
  // (0.31%), 0.667 m (0.16%), 97.8 steps/min (0.15%).
  expect_walks_10s("walking_planar_converged.xml", 1.05, 1.25);
  const nlohmann::json a = run_walker("walking_planar_converged.xml", "planar_converged_h");
  const nlohmann::json b =
      run_walker("walking_planar_converged.xml", "planar_converged_h2",
                 {"record.rate=10", "record.channels=com.*", "substep=0.00025"});
  ASSERT_TRUE(a["fall_time"].is_null() && b["fall_time"].is_null());
  EXPECT_LT(walking_change(a, b, "speed"), 0.01);
  EXPECT_LT(walking_change(a, b, "step_length"), 0.01);
  EXPECT_LT(walking_change(a, b, "cadence"), 0.01);
}
