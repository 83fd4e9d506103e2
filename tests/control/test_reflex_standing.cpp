// The reflex controller (issue 8, muscle posture control) keeps the default model standing:
// the 16 sagittal leg muscles carry hip, knee and ankle flexion of both legs (no PD torque
// there), from the forward-leaning start pose of reflex_default_params().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "control_fixture.hpp"
#include "stand_runner.hpp"
#include "vibwalk/sim/control/reflex.hpp"

namespace vibwalk {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

/// A reflex case through setup::compile: `model_rel` standing free in the reflexes' default
/// start pose (reflex_default_params()), with more overrides (`more`).
std::shared_ptr<const setup::RunSetup> reflex_case(const std::string& model_rel, double duration,
                                                   const std::vector<std::string>& more = {}) {
  const bool hab_had = model_rel.find("hab_had") != std::string::npos;
  return test::compile_or_throw(
      model_rel, test::joined(test::joined(test::standing_sets("reflex", duration),
                                           test::start_pose_sets(reflex_default_params(hab_had))),
                              more));
}

// Steps like test::run_standing and also keeps SOL_L's excitation range after 2 s and the
// largest knee flexion [deg].
struct Trace {
  double sol_e_min = 1e9, sol_e_max = -1e9, knee_max_deg = 0;
};

test::StandResult run_reflex(setup::Run& run, measures::StandingMeasures& meas, double duration,
                             Trace* trace = nullptr) {
  const Model& m = run.simulation().model();
  const int sol = m.muscle_index("SOL_L");
  const int knees[2] = {m.joint_index("knee_l"), m.joint_index("knee_r")};
  return test::run_standing(run, meas, duration, [&](const setup::Run& r) {
    if (!trace || r.simulation().time() <= 2.0) return;
    const double e = r.muscles().excitation(sol);
    trace->sol_e_min = std::min(trace->sol_e_min, e);
    trace->sol_e_max = std::max(trace->sol_e_max, e);
    for (int k : knees)
      trace->knee_max_deg =
          std::max(trace->knee_max_deg,
                   r.simulation().state().joints[static_cast<size_t>(k)][0].angle * kRadToDeg);
  });
}

double rms_of(const measures::StandingSummary& s, const std::string& name) {
  for (size_t i = 0; i < s.muscle_names.size(); ++i)
    if (s.muscle_names[i] == name) return s.activation_rms[i];
  ADD_FAILURE() << "no muscle " << name;
  return 0;
}

TEST(ReflexStanding, NoPdTorqueOnTheSagittalLegCoordinates) {
  const Model& m = test::deleva();
  const ReflexParams p = reflex_default_params();
  for (const char* j : {"hip_l", "hip_r", "knee_l", "knee_r", "ankle_l", "ankle_r"})
    EXPECT_EQ(p.pd.exclude.count(std::string(j) + ".flex"), 1u) << j;
  EXPECT_FALSE(p.pd.balance.sagittal);
  // The controller's own commands (PD and all) on those coordinates are zero, while other
  // coordinates (lumbar, the frontal hip) do get PD torques in a displaced pose.
  // The body in the start pose, lumbar flexed and hip_l adducted (no controller in the
  // run: the test's own controller reads the first state).
  setup::Run run(test::compile_or_throw(
      "models/deleva_male.xml",
      test::joined(test::start_pose_sets(p),
                   {"root=free", "initial.lumbar.flex=" + format_double(0.1 * kRadToDeg),
                    "initial.hip_l.abd=" + format_double(-0.05 * kRadToDeg)})));
  Simulation& sim = run.simulation();
  ReflexController rc(m, p, &run.muscles(), simulation_mobility(sim));
  BodyCommands cmd;
  cmd.reset(m);
  rc.apply(0, sim.substep(), sim.state(), cmd);
  for (const char* j : {"hip_l", "hip_r", "knee_l", "knee_r", "ankle_l", "ankle_r"})
    EXPECT_EQ(cmd.joint_torques[static_cast<size_t>(m.joint_index(j))][0], 0.0) << j;
  EXPECT_LT(cmd.joint_torques[static_cast<size_t>(m.joint_index("lumbar"))][0], -10.0);
  EXPECT_GT(std::fabs(cmd.joint_torques[static_cast<size_t>(m.joint_index("hip_l"))][1]), 1.0);
}

TEST(ReflexStanding, StandsThirtySecondsOnAStillPlatform) {
  setup::Run c(reflex_case("models/deleva_male.xml", 30.0));
  const Model& m = c.simulation().model();
  measures::StandingMeasures meas(m);
  Trace tr;
  const test::StandResult r = run_reflex(c, meas, 30.0, &tr);
  const double sol_rms = rms_of(r.summary, "SOL_L"), glu_rms = rms_of(r.summary, "GLU_L");
  std::printf(
      "reflex, still platform: %.2f s simulated in %.2f s wall; COM height %.4f -> %.4f m, "
      "min MoS %.1f mm; RMS activation SOL %.3f GLU %.3f HAM %.3f TA %.3f; SOL_L excitation "
      "%.3f-%.3f after 2 s; knee flexion <= %.2f deg\n",
      r.end_time, r.wall_s, r.summary.com_height, c.simulation().state().com_W.y(),
      1e3 * r.summary.margin_of_stability.min, sol_rms, glu_rms, rms_of(r.summary, "HAM_L"),
      rms_of(r.summary, "TA_L"), tr.sol_e_min, tr.sol_e_max, tr.knee_max_deg);
  ASSERT_TRUE(r.stop_message.empty()) << r.stop_message;
  EXPECT_FALSE(r.summary.fell) << r.summary.fall_time << " s: " << r.summary.fall_reason;
  EXPECT_NEAR(r.end_time, 30.0, 1e-9);
  EXPECT_NEAR(c.simulation().state().com_W.y(), r.summary.com_height, 0.005);
  const double weight = m.total_mass() * m.simulation.gravity;
  EXPECT_NEAR(r.summary.feet[0].grf_y.mean + r.summary.feet[1].grf_y.mean, weight, 0.02 * weight);
  // The knees stay on their extension limit.
  EXPECT_LT(tr.knee_max_deg, 1.0);
  // The muscles carry the body: SOL and GLU well above their prestim (0.01, 0.02), which is
  // all a tone-only controller would give them, and SOL's excitation is modulated.
  EXPECT_GT(sol_rms, 0.05);
  EXPECT_GT(glu_rms, 0.1);
  EXPECT_GT(tr.sol_e_max - tr.sol_e_min, 0.01);
  const auto& sol_rec = c.muscles().records()[static_cast<size_t>(m.muscle_index("SOL_L"))];
  std::printf("SOL_L tendon force at 30 s: %.0f N\n", sol_rec.update.f_se);
  // [N]; at its prestim (a = 0.01) SOL's active force is at most 0.01 F_max = 40 N.
  EXPECT_GT(sol_rec.update.f_se, 150.0);
}

TEST(ReflexStanding, StandsOnAMovingPlatform) {
  // 10 mm at 1 Hz, starting at its turning point (phase 90 deg): no velocity jump at t = 0.
  setup::Run c(reflex_case("models/deleva_male.xml", 10.0, test::platform_sets(0.01, 1.0, 90.0)));
  const Model& m = c.simulation().model();
  measures::MeasureOptions mo;
  mo.frequencies = {1.0};
  mo.start_time = 2.0;
  measures::StandingMeasures meas(m, mo);
  const test::StandResult r = run_reflex(c, meas, 10.0);
  std::printf("reflex, 10 mm at 1 Hz: %.2f s simulated; COM excursion %.1f mm, min MoS %.1f mm\n",
              r.end_time, 1e3 * r.summary.com_excursion, 1e3 * r.summary.margin_of_stability.min);
  ASSERT_TRUE(r.stop_message.empty()) << r.stop_message;
  EXPECT_FALSE(r.summary.fell) << r.summary.fall_time << " s: " << r.summary.fall_reason;
  // Half-width 0.13 m (issue 18's stance); measured 94 mm (reflex), 98 mm (HAB/HAD).
  EXPECT_GT(r.summary.margin_of_stability.min, 0.08);
  EXPECT_GT(r.summary.com_excursion, 0.005);  // the body does move with the platform
}

TEST(ReflexStanding, HabHadModelStandsOnAMovingPlatform) {
  // The HAB/HAD model (hip abduction by HAB and HAD, no PD) on 10 mm at 1 Hz, near its
  // frontal resonance. Before the frontal COM loop on HAB (and with the roll PD also on
  // HAD) it fell at 5.5 s here; HabHadOldFrontalLawFalls keeps that contrast.
  setup::Run c(
      reflex_case("models/deleva_male_hab_had.xml", 8.0, test::platform_sets(0.01, 1.0, 90.0)));
  const Model& m = c.simulation().model();
  measures::MeasureOptions mo;
  mo.frequencies = {1.0};
  mo.start_time = 2.0;
  measures::StandingMeasures meas(m, mo);
  const test::StandResult r = run_reflex(c, meas, 8.0);
  std::printf(
      "HAB/HAD reflex, 10 mm at 1 Hz: %.2f s simulated in %.2f s wall; COM excursion %.1f mm, "
      "min MoS %.1f mm\n",
      r.end_time, r.wall_s, 1e3 * r.summary.com_excursion, 1e3 * r.summary.margin_of_stability.min);
  ASSERT_TRUE(r.stop_message.empty()) << r.stop_message;
  EXPECT_FALSE(r.summary.fell) << r.summary.fall_time << " s: " << r.summary.fall_reason;
  EXPECT_NEAR(r.end_time, 8.0, 1e-9);
  // Half-width 0.13 m (issue 18's stance); measured 94 mm (reflex), 98 mm (HAB/HAD).
  EXPECT_GT(r.summary.margin_of_stability.min, 0.08);  // [m] (measured 169 mm over 10 s)
  EXPECT_GT(r.summary.com_excursion, 0.005);
  EXPECT_GT(rms_of(r.summary, "HAB_R"), 0.03);  // the frontal loop works HAB
}

TEST(ReflexStanding, HabHadOldFrontalLawFalls) {
  // The same case with the frontal COM loop off and the roll PD on HAD too (the earlier
  // HAB/HAD law): it falls (the knees buckle).
  setup::Run c(reflex_case("models/deleva_male_hab_had.xml", 8.0,
                           test::joined(test::platform_sets(0.01, 1.0, 90.0),
                                        {"controller.reflex.frontal_balance.kd=0",
                                         "controller.reflex.frontal_balance.had_share=1"})));
  measures::StandingMeasures meas(c.simulation().model());
  const test::StandResult r = run_reflex(c, meas, 8.0);
  EXPECT_TRUE(r.summary.fell);
  EXPECT_LT(r.end_time, 8.0);
}

TEST(ReflexStanding, FallsWithoutTheBalanceLoop) {
  // The COM loop on SOL/TA is what holds the ankles: without it the same reflexes fall.
  setup::Run c(
      reflex_case("models/deleva_male.xml", 6.0,
                  {"controller.reflex.com_balance.kp=0", "controller.reflex.com_balance.kd=0"}));
  measures::StandingMeasures meas(c.simulation().model());
  const test::StandResult r = run_reflex(c, meas, 6.0);
  EXPECT_TRUE(r.summary.fell);
  EXPECT_LT(r.end_time, 6.0);
}

TEST(ReflexStanding, RejectsAnUnknownStartPoseCoordinate) {
  const Model& m = test::deleva();
  ReflexParams p = reflex_default_params();
  p.start_pose_deg["knee_x.flex"] = 3;
  try {
    reflex_initial_angles(m, p);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "reflex: unknown coordinate 'knee_x.flex' in start_pose_deg");
  }
}

TEST(ReflexStanding, StartPoseIsTheDefaultsForwardLean) {
  const Model& m = test::deleva();
  const JointAngles q = reflex_initial_angles(m, reflex_default_params());
  auto deg = [&](const char* j, int k) {
    return q[static_cast<size_t>(m.joint_index(j))][static_cast<size_t>(k)] * kRadToDeg;
  };
  EXPECT_NEAR(deg("ankle_l", 0), 4.0, 1e-12);
  EXPECT_NEAR(deg("ankle_r", 0), 4.0, 1e-12);
  EXPECT_NEAR(deg("hip_l", 0), -4.0, 1e-12);
  EXPECT_NEAR(deg("hip_r", 0), -4.0, 1e-12);
  EXPECT_EQ(deg("knee_l", 0), 0.0);
}

}  // namespace
}  // namespace vibwalk
