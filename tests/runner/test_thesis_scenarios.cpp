// Every scenario of the thesis' chapter 4 (models/scenarios/thesis_*.xml) runs to the end
// without a warning (docs/experiments.md); `<platform motion="none">` builds no platform,
// and muscle.<M>.point.<K>.at moves a path point.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "scenario_files.hpp"

namespace {

int run(const std::string& args, const std::string& tag) {
  const std::string log =
      ::testing::TempDir() + "/thesis_" + tag + "_" + std::to_string(getpid()) + ".log";
  const int status =
      std::system((std::string(VIBWALK_RUN) + " " + args + " >" + log + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double stat(const nlohmann::json& summary, const std::string& channel, const char* what) {
  for (const auto& c : summary["channels"])
    if (c["name"] == channel) return c[what].get<double>();
  ADD_FAILURE() << "no channel " << channel;
  return 0;
}

class ThesisScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(ThesisScenario, RunsToTheEndWithoutAWarning) {
  const std::string name = GetParam();
  const std::string scenario =
      std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/" + name + ".xml";
  const std::string out = vibwalk::test::temp_dir(name) + "/out";
  ASSERT_EQ(run(scenario + " --out " + out, name), 0) << name;
  const auto summary = nlohmann::json::parse(vibwalk::test::slurp(out + "/summary.json"));
  EXPECT_TRUE(summary["complete"].get<bool>());
  EXPECT_TRUE(summary["warnings"].empty()) << summary["warnings"].dump();
}

INSTANTIATE_TEST_SUITE_P(Chapter4, ThesisScenario,
                         ::testing::Values("thesis_4_3_vas_cyclic", "thesis_4_4_1_sol",
                                           "thesis_4_4_1_ta", "thesis_4_4_1_vas",
                                           "thesis_4_4_1_glu", "thesis_4_4_1_hfl",
                                           "thesis_4_4_2_hfl_velocity", "thesis_4_4_2_hfl_newton",
                                           "thesis_4_5_vas_origin_0", "thesis_4_5_vas_origin_1",
                                           "thesis_4_5_vas_origin_2", "thesis_4_5_vas_origin_3",
                                           "thesis_4_5_vas_origin_4", "thesis_4_6_activation_delay",
                                           "thesis_4_6_activation_delay_exact", "thesis_beyond_gas",
                                           "thesis_beyond_ham", "thesis_beyond_rf"));

TEST(ThesisScenarioFeatures, NoPlatformAndAMovedPathPoint) {
  const std::string dir = vibwalk::test::temp_dir("features");
  // No platform: the free body falls through where the platform would be.
  const std::string s = vibwalk::test::write_file(
      dir + "/s.xml", vibwalk::test::scenario_xml("duration=\"0.3\"",
                                                  "  <platform motion=\"none\"/>\n"
                                                  "  <record rate=\"100\" channels=\"com.y\"/>\n"));
  ASSERT_EQ(run(s + " --out " + dir + "/a", "none"), 0);
  const auto a = nlohmann::json::parse(vibwalk::test::slurp(dir + "/a/summary.json"));
  const double y0 = 1.0193, g = 9.81, t = 0.3;
  // Free fall from rest: com.y drops by g t^2 / 2 = 0.441 m.
  EXPECT_NEAR(stat(a, "com.y", "final"), y0 - 0.5 * g * t * t, 2e-3);
  // A path point moved by --set: the muscle's length at t = 0 changes by the move.
  const std::string s2 = vibwalk::test::write_file(
      dir + "/s2.xml",
      vibwalk::test::scenario_xml("duration=\"0.002\"",
                                  "  <root mode=\"held\" segment=\"sacrum\"/>\n"
                                  "  <record rate=\"1000\" channels=\"VAS_R.l_mtu\"/>\n"));
  ASSERT_EQ(run(s2 + " --out " + dir + "/b", "point_b"), 0);
  ASSERT_EQ(
      run(s2 + " --out " + dir + "/c --set \"muscle.VAS_R.point.0.at=0.03 -0.0438 0\"", "point_c"),
      0);
  const auto b = nlohmann::json::parse(vibwalk::test::slurp(dir + "/b/summary.json"));
  const auto c = nlohmann::json::parse(vibwalk::test::slurp(dir + "/c/summary.json"));
  // The origin (0.03, -0.0938) moved 5 cm up; the first piece runs to the patella via point
  // at (0.095, -0.2493) of the same segment (models/deleva_male.xml).
  const double expected = std::hypot(0.065, 0.2055) - std::hypot(0.065, 0.1555);
  EXPECT_NEAR(stat(c, "VAS_R.l_mtu", "min") - stat(b, "VAS_R.l_mtu", "min"), expected, 1e-4);
}

TEST(StudyBaseCase, StandsThirtySecondsOnTheStillPlatform) {
  // models/scenarios/standing.xml as it is (amplitude 0, 30 s): no fall, no guard stop.
  const std::string out = vibwalk::test::temp_dir("base_case") + "/out";
  const std::string scenario = std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/standing.xml";
  ASSERT_EQ(run(scenario + " --out " + out + " --set record.rate=10 --set record.channels=com.y",
                "base_case"),
            0);
  const auto j = nlohmann::json::parse(vibwalk::test::slurp(out + "/summary.json"));
  EXPECT_TRUE(j["complete"].get<bool>());
  const auto& m = j["measures"];
  EXPECT_FALSE(m["fell"].get<bool>());
  EXPECT_NEAR(m["duration"]["value"].get<double>(), 29, 0.02);
  // Standing still: the COM stays within 1 mm of its place, the margin near its 0.13 m (the
  // outer pads at +-0.13 m, hip joint centres 0.18 m apart; issue 18).
  EXPECT_LT(m["com_excursion"]["value"].get<double>(), 1e-3);
  EXPECT_GT(m["margin_of_stability"]["min"].get<double>(), 0.12);
  EXPECT_NEAR(stat(j, "com.y", "min"), stat(j, "com.y", "max"), 2e-3);
}

TEST(StudyMeasures, SummaryHoldsThemWithUnits) {
  const std::string out = vibwalk::test::temp_dir("measures") + "/out";
  const std::string scenario = std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/standing.xml";
  ASSERT_EQ(run(scenario + " --out " + out +
                    " --set duration=2 --set platform.amplitude=0.005 --set platform.frequency=1"
                    " --set platform.phase=90",
                "measures"),
            0);
  const auto m = nlohmann::json::parse(vibwalk::test::slurp(out + "/summary.json"))["measures"];
  ASSERT_EQ(m["segments"].size(), 3u);
  EXPECT_EQ(m["segments"][0]["name"], "sacrum");
  EXPECT_EQ(m["segments"][0]["acc_z"]["unit"], "m/s^2");
  EXPECT_EQ(m["units"]["transmissibility"], "-");  // the bare numbers' units
  EXPECT_EQ(m["units"]["response.displacement_phase_deg"], "deg");
  EXPECT_FALSE(m["fell"].get<bool>());
  // The first second is skipped, or the first quarter of a shorter run: here 0.5 s of 2 s.
  EXPECT_NEAR(m["duration"]["value"].get<double>(), 1.5, 0.02);
  // The platform: 5 mm at 1 Hz, so RMS(a_z) = A (2 pi f)^2 / sqrt(2).
  EXPECT_NEAR(m["platform_az"]["rms"].get<double>(), 0.005 * std::pow(2 * M_PI, 2) / std::sqrt(2),
              0.02 * 0.14);
  EXPECT_GT(m["margin_of_stability"]["min"].get<double>(), 0.05);
  ASSERT_EQ(m["segments"][0]["response"].size(), 1u);
  EXPECT_EQ(m["segments"][0]["response"][0]["frequency"], 1.0);
  ASSERT_EQ(m["apparent_mass"].size(), 1u);
  EXPECT_EQ(m["apparent_mass"][0]["frequency"]["value"], 1.0);
  EXPECT_EQ(m["apparent_mass"][0]["magnitude"]["unit"], "kg");
  EXPECT_GT(m["apparent_mass"][0]["normalized"]["value"].get<double>(), 0.1);
}

}  // namespace

namespace {

TEST(ReflexScenario, StandsOnAMovingPlatformWithNoPdOnTheLegs) {
  // models/scenarios/standing_reflex.xml: the muscles carry hip, knee and ankle flexion.
  const std::string out = vibwalk::test::temp_dir("reflex") + "/out";
  const std::string scenario =
      std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/standing_reflex.xml";
  ASSERT_EQ(run(scenario + " --out " + out +
                    " --set duration=4 --set platform.amplitude=0.01 --set platform.frequency=1"
                    " --set platform.phase=90 --set record.rate=50"
                    " --set 'record.channels=joint.*.flex.torque.* SOL_L.* com.y'",
                "reflex"),
            0);
  const auto j = nlohmann::json::parse(vibwalk::test::slurp(out + "/summary.json"));
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_FALSE(j["measures"]["fell"].get<bool>());
  // SOL works: its force is far above what its 0.01 prestim alone gives (about 40 N).
  EXPECT_GT(stat(j, "SOL_L.force", "min"), 100);
  EXPECT_GT(stat(j, "com.y", "min"), 0.97);
}

}  // namespace
