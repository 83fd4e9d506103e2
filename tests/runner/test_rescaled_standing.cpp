// Issue 18: every subject of the documented range stands in the standing scenarios at the
// default substep (short runs at the corners of the range: height 1.45-2.05 m, body-mass index
// 18-35), with the scenario's gains following the subject (controller.gain_scaling=subject)
// and the limited-damping law.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scenario_files.hpp"
#include "vibwalk/runner/run.hpp"

using namespace vibwalk;
using namespace vibwalk::runner;

namespace {

struct Case {
  const char* scenario;
  double height, bmi;
};

RunResult stand(const Case& c, const std::string& name, const std::vector<std::string>& more) {
  const std::string dir = test::temp_dir(name);
  RunRequest req;
  req.scenario_path = std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/" + c.scenario;
  req.out_dir = dir + "/out";
  const double mass = c.bmi * c.height * c.height;
  req.sets = {"subject.height=" + std::to_string(c.height), "subject.mass=" + std::to_string(mass),
              "duration=2", "record.rate=20", "record.channels=com.*"};
  req.sets.insert(req.sets.end(), more.begin(), more.end());
  Diagnostics d;
  auto run = prepare_run(req, d);
  if (!run) throw std::runtime_error(d.format());
  return execute_run(run, req, {});
}

}  // namespace

TEST(RescaledStanding, CornersOfTheRangeStandTwoSeconds) {
  // The muscle scenarios' small, light corner: TheSmallLightCornerStandsInTheMuscleScenarios.
  const Case cases[] = {{"standing.xml", 1.45, 18},
                        {"standing.xml", 2.05, 35},
                        {"standing_hab_had.xml", 2.05, 35},
                        {"standing_reflex.xml", 2.05, 35}};
  int i = 0;
  for (const Case& c : cases) {
    const RunResult r = stand(c, "rescaled_" + std::to_string(i++), {});
    EXPECT_EQ(r.exit_code, kExitOk)
        << c.scenario << " " << c.height << " m, BMI " << c.bmi << ": " << r.message;
    EXPECT_EQ(r.end, RunEnd::finished) << c.scenario;
  }
}

TEST(RescaledStanding, TheSmallLightCornerStandsInTheMuscleScenarios) {
  // 1.45 m, BMI 18 (37.8 kg) with the reflex gains following the subject
  // (reflex_gain_factors): before they did (commit 2ff9c2d) this subject fell at 7.82 s in
  // standing_reflex.xml and at 2.55 s in standing_hab_had.xml; each run goes past that time.
  const struct {
    Case c;
    const char* duration;
  } cases[] = {{{"standing_reflex.xml", 1.45, 18}, "duration=9"},
               {{"standing_hab_had.xml", 1.45, 18}, "duration=4"}};
  int i = 0;
  for (const auto& k : cases) {
    const RunResult r = stand(k.c, "rescaled_small_" + std::to_string(i++), {k.duration});
    EXPECT_EQ(r.exit_code, kExitOk) << k.c.scenario << ": " << r.message;
    EXPECT_EQ(r.end, RunEnd::finished) << k.c.scenario;
  }
}

TEST(RescaledStanding, TheOldExplicitLawWithoutScalingFailsThere) {
  // The report, kept as a check that the case above is a real one: 1.45 m, BMI 18
  // with the explicit law and unscaled gains is stopped by the divergence guard (exit 3).
  const RunResult r = stand({"standing.xml", 1.45, 18}, "rescaled_old",
                            {"controller.law=explicit_pd", "controller.gain_scaling=none"});
  EXPECT_EQ(r.exit_code, kExitDiverged) << r.message;
}
