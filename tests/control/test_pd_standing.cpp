// The PD baseline (issue 8 "Standing", first item): joint PD torques toward the neutral
// posture, the ankle balance term, and a constant muscle tone of 0.05 keep the default
// model standing; at a very low platform frequency the sacrum follows the platform.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "control_fixture.hpp"
#include "stand_runner.hpp"
#include "vibwalk/sim/control/pd_posture.hpp"

namespace vibwalk {
namespace {

/// The default model standing under pd_default_params() (through setup::compile).
std::shared_ptr<const setup::RunSetup> pd_case(double duration,
                                               const std::vector<std::string>& more = {}) {
  return test::compile_or_throw("models/deleva_male.xml",
                                test::joined(test::standing_sets("pd_posture", duration), more));
}

TEST(PdStanding, StandsThirtySecondsOnAStillPlatform) {
  setup::Run run(pd_case(30.0));
  const Model& m = run.simulation().model();
  measures::StandingMeasures meas(m);
  const test::StandResult r = test::run_standing(run, meas, 30.0);
  std::printf(
      "PD, still platform: %.2f s simulated in %.2f s wall; COM height %.4f -> %.4f m, "
      "COM z excursion %.3g mm, min MoS %.1f mm, feet points >= %d/%d\n",
      r.end_time, r.wall_s, r.summary.com_height, run.simulation().state().com_W.y(),
      1e3 * r.summary.com_excursion, 1e3 * r.summary.margin_of_stability.min, r.min_points[0],
      r.min_points[1]);
  ASSERT_TRUE(r.stop_message.empty()) << r.stop_message;
  EXPECT_FALSE(r.summary.fell) << r.summary.fall_reason;
  EXPECT_NEAR(r.end_time, 30.0, 1e-9);
  EXPECT_GE(r.min_points[0], 1);
  EXPECT_GE(r.min_points[1], 1);
  EXPECT_NEAR(run.simulation().state().com_W.y(), r.summary.com_height, 0.01);
  // Both feet carry the body: the mean vertical GRFs sum to the weight.
  const double weight = m.total_mass() * m.simulation.gravity;
  EXPECT_NEAR(r.summary.feet[0].grf_y.mean + r.summary.feet[1].grf_y.mean, weight, 0.02 * weight);
  // The tone holds: every muscle's RMS activation is 0.05 once settled.
  for (size_t i = 0; i < r.summary.activation_rms.size(); ++i)
    EXPECT_NEAR(r.summary.activation_rms[i], 0.05, 1e-3) << r.summary.muscle_names[i];
}

TEST(PdStanding, SacrumFollowsAVerySlowPlatform) {
  setup::Run run(pd_case(12.0, test::platform_sets(0.02, 0.2, 0)));  // 20 mm at 0.2 Hz
  const Model& m = run.simulation().model();
  measures::MeasureOptions mo;
  mo.frequencies = {0.2};
  mo.start_time = 2.0;  // two periods (10 s) after the start transient
  measures::StandingMeasures meas(m, mo);
  const test::StandResult r = test::run_standing(run, meas, 12.0);
  ASSERT_TRUE(r.stop_message.empty()) << r.stop_message;
  ASSERT_FALSE(r.summary.fell) << r.summary.fall_reason;
  for (const auto& g : r.summary.segments) {
    std::printf("0.2 Hz, 20 mm: %s displacement ratio %.4f (phase %.2f deg), acc ratio %.4f\n",
                g.name.c_str(), g.response[0].displacement_ratio,
                g.response[0].displacement_phase_deg, g.response[0].acceleration_ratio);
    if (g.name == "sacrum") {
      EXPECT_NEAR(g.response[0].displacement_ratio, 1.0, 0.05);
      EXPECT_LT(std::fabs(g.response[0].displacement_phase_deg), 5.0);
    }
  }
}

TEST(PdStanding, RejectsUnknownNames) {
  const Model& m = test::deleva();
  PdPostureParams p = pd_default_params();
  p.targets_deg["knee_x.flex"] = 5;
  try {
    PdPostureController pd(m, p);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "pd posture: unknown coordinate 'knee_x.flex' in targets_deg");
  }
  p = pd_default_params();
  p.joint_gains["elbow"] = {1, 1};
  EXPECT_THROW(PdPostureController(m, p), std::invalid_argument);
}

TEST(PdStanding, TorqueLaws) {
  const PdGains g{1000, 20};
  const double q = 0.1, qd = -0.5, qt = 0.02, h = 1e-3, mob = 300;
  EXPECT_DOUBLE_EQ(PdPostureController::torque(PdLaw::explicit_pd, g, q, qd, qt, h, mob),
                   -1000 * 0.08 + 20 * 0.5);
  EXPECT_DOUBLE_EQ(PdPostureController::torque(PdLaw::implicit_damping, g, q, qd, qt, h, mob),
                   -1000 * 0.08 + 20 * 0.5 / (1 + h * 20 * mob));
  EXPECT_DOUBLE_EQ(PdPostureController::torque(PdLaw::implicit_pd, g, q, qd, qt, h, mob),
                   -(1000 * (0.08 + h * qd) + 20 * qd) / (1 + h * (20 + h * 1000) * mob));
  // Without a mobility every law is the explicit one.
  EXPECT_DOUBLE_EQ(PdPostureController::torque(PdLaw::implicit_pd, g, q, qd, qt, h, 0),
                   -1000 * 0.08 + 20 * 0.5);
}

TEST(PdStanding, GainsResolveCoordinateOverJointOverKind) {
  const Model& m = test::deleva();
  PdPostureParams p;
  p.kind_gains["knee"] = {1, 2};
  p.joint_gains["knee_l"] = {3, 4};
  p.coord_gains["hip_r.abd"] = {5, 6};
  p.kind_gains["hip"] = {7, 8};
  p.exclude = {"hip_l.flex"};
  p.targets_deg["knee_r.flex"] = 10;
  PdPostureController pd(m, p);
  auto g = [&](const char* j, int k) { return pd.gains()[m.joint_index(j)][k]; };
  EXPECT_EQ(g("knee_l", 0).kp, 3);
  EXPECT_EQ(g("knee_r", 0).kd, 2);
  EXPECT_EQ(g("hip_r", 1).kp, 5);
  EXPECT_EQ(g("hip_r", 0).kp, 7);
  EXPECT_EQ(g("hip_l", 0).kp, 0);  // excluded
  EXPECT_EQ(g("hip_l", 1).kp, 7);
  EXPECT_EQ(g("elbow_l", 0).kp, 0);  // no kind gains: the fallback
  EXPECT_NEAR(pd.targets()[m.joint_index("knee_r")][0], 10 * M_PI / 180, 1e-15);
}

}  // namespace
}  // namespace vibwalk
