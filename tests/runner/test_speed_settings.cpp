// The speed keys (docs/performance.md): simulation.solver_iterations,
// simulation.solver_residual_threshold and simulation.mobility_interval reach the
// simulation, bad values are refused with their message, and the speed setting
// simulation.mobility_interval=4 and the default simulation.factored_dynamics (against
// false) keep one study case's measures (models/scenarios/
// standing.xml at 5 mm, 2 Hz, the case nearest the default scenario) within the study's
// tolerance of the default settings: 1% relative (above the floors of
// scripts/perf/compare_measures.py), phases 1 deg.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "scenario_files.hpp"
#include "vibwalk/runner/run.hpp"

using namespace vibwalk;
using namespace vibwalk::runner;

namespace {

const std::string kStanding = std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/standing.xml";

RunRequest study_case(const std::string& out, const std::vector<std::string>& extra) {
  RunRequest req;
  req.scenario_path = kStanding;
  req.out_dir = out;
  // the study's case command (scripts/study/sweep.py), 3 s: the measures skip the first 1 s
  req.sets = {"platform.amplitude=0.005", "platform.frequency=2",
              "platform.phase=90",        "duration=3",
              "record.rate=100",          "record.channels=com.* seg.sacrum.*",
              "snapshots.times="};
  req.sets.insert(req.sets.end(), extra.begin(), extra.end());
  return req;
}

nlohmann::json measures_of(const RunRequest& req) {
  Diagnostics d;
  auto run = prepare_run(req, d);
  if (!run) throw std::runtime_error(d.format());
  const RunResult r = execute_run(run, req, RunHooks{});
  EXPECT_EQ(r.end, RunEnd::finished) << r.message;
  std::ifstream in(req.out_dir + "/summary.json");
  return nlohmann::json::parse(in).at("measures");
}

std::string prepare_error(const std::vector<std::string>& sets) {
  RunRequest req;
  req.scenario_path = kStanding;
  req.sets = sets;
  Diagnostics d;
  EXPECT_FALSE(prepare_run(req, d));
  return test::errors_only(d.format());
}

}  // namespace

TEST(SpeedSettings, KeysReachTheSimulationOptions) {
  RunRequest req = study_case(
      "", {"simulation.solver_iterations=20", "simulation.solver_residual_threshold=1e-6",
           "simulation.mobility_interval=4"});
  Diagnostics d;
  auto run = prepare_run(req, d);
  ASSERT_TRUE(run) << d.format();
  EXPECT_EQ(run->options.solver_iterations, 20);
  EXPECT_EQ(run->options.solver_residual_threshold, 1e-6);
  EXPECT_EQ(run->options.mobility_interval, 4);
  RunRequest plain = study_case("", {});
  auto def = prepare_run(plain, d);
  ASSERT_TRUE(def) << d.format();
  EXPECT_EQ(def->options.solver_iterations, 50);  // Bullet's iterations before issue 13
  EXPECT_EQ(def->options.solver_residual_threshold, 0.0);
  EXPECT_EQ(def->options.mobility_interval, 1);
}

TEST(SpeedSettings, BadValuesAreRefused) {
  EXPECT_EQ(prepare_error({"simulation.solver_iterations=0"}),
            "--set: error: key 'simulation.solver_iterations': must be a whole number in [1, "
            "1000000], got 0\n");
  EXPECT_EQ(prepare_error({"simulation.mobility_interval=2.5"}),
            "--set: error: key 'simulation.mobility_interval': must be a whole number in [1, "
            "1000000], got 2.5\n");
  EXPECT_EQ(prepare_error({"simulation.solver_residual_threshold=-1"}),
            "--set: error: key 'simulation.solver_residual_threshold': must be >= 0, got -1\n");
}

namespace {
/// The study case's measures with `a_sets` and with `b_sets` agree within the study's
/// tolerance (1% above the floors, phases 1 deg), and are not the same run.
void expect_case_measures_kept(const std::string& name, const std::vector<std::string>& a_sets,
                               const std::vector<std::string>& b_sets) {
  const nlohmann::json a = measures_of(study_case(test::temp_dir(name + "_a"), a_sets));
  const nlohmann::json b = measures_of(study_case(test::temp_dir(name + "_b"), b_sets));
  const nlohmann::json& sa = a.at("segments").at(0);
  const nlohmann::json& sb = b.at("segments").at(0);
  ASSERT_EQ(sa.at("name"), "sacrum");
  auto near = [](double x, double y, double floor) {
    return std::fabs(x - y) < std::max(floor, 0.01 * std::max(std::fabs(x), std::fabs(y)));
  };
  // sway [m] (floor 0.01 mm), transmissibility, margin of stability, apparent mass
  for (const char* k : {"std", "rms", "peak"})
    EXPECT_TRUE(near(sa["z_relative"][k], sb["z_relative"][k], 1e-5)) << k;
  EXPECT_TRUE(near(sa["transmissibility"], sb["transmissibility"], 1e-4));
  EXPECT_TRUE(near(a["margin_of_stability"]["min"], b["margin_of_stability"]["min"], 1e-5));
  const nlohmann::json& ma = a.at("apparent_mass").at(0);
  const nlohmann::json& mb = b.at("apparent_mass").at(0);
  EXPECT_TRUE(near(ma["normalized"]["value"], mb["normalized"]["value"], 1e-4));
  EXPECT_LT(std::fabs(double(ma["phase"]["value"]) - double(mb["phase"]["value"])), 1.0);
  EXPECT_LT(std::fabs(double(sa["response"][0]["displacement_phase_deg"]) -
                      double(sb["response"][0]["displacement_phase_deg"])),
            1.0);
  // and it is a different run (the setting is not ignored): some digit moved
  EXPECT_NE(double(sa["z_relative"]["std"]), double(sb["z_relative"]["std"]));
}
}  // namespace

TEST(SpeedSettings, MobilityIntervalKeepsTheCaseMeasures) {
  expect_case_measures_kept("speed_mobility", {}, {"simulation.mobility_interval=4"});
}

TEST(SpeedSettings, FactoredDynamicsKeepTheCaseMeasures) {
  // The default's forward dynamics from the factor against Bullet's articulated-body pass
  // (docs/performance.md "An eleventh change").
  expect_case_measures_kept("speed_dynamics", {"simulation.factored_dynamics=false"}, {});
}
