// Issue 18: the exact-damping law decays a lone inertia exactly as the continuous damper, and
// the PD and reflex gains follow the subject by geometric similarity (pd_subject_scaling.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "control_fixture.hpp"
#include "vibwalk/sim/control/pd_posture.hpp"
#include "vibwalk/sim/control/pd_subject_scaling.hpp"
#include "vibwalk/sim/control/reflex.hpp"

namespace vibwalk {
namespace {

TEST(PdExactDamping, OneStepDecaysALoneInertiaByExpOfMinusHKdM) {
  // A lone inertia I = 1/m, symplectic Euler: qdot' = qdot + h m tau. With kp = 0 the exact
  // law must give qdot' = qdot exp(-h kd m) for every x = h kd m, even far past the explicit
  // law's limit x = 2 (where the explicit damper reverses the velocity and grows).
  const double h = 1e-3, qd = 0.7;
  for (double x : {1e-9, 0.01, 0.5, 2.0, 10.0, 300.0}) {
    const double m = 400, kd = x / (h * m);
    const double tau = PdPostureController::torque(PdLaw::exact_damping, {0, kd}, 0, qd, 0, h, m);
    EXPECT_NEAR(qd + h * m * tau, qd * std::exp(-x), 1e-12) << x;
  }
  const double explicit_next =
      qd +
      h * 400 *
          PdPostureController::torque(PdLaw::explicit_pd, {0, 10 / (h * 400)}, 0, qd, 0, h, 400);
  EXPECT_LT(explicit_next, -qd);  // |qdot| grows: the explicit damper is unstable there
  // The stiffness part is the explicit one; without a mobility the law is explicit.
  EXPECT_DOUBLE_EQ(
      PdPostureController::torque(PdLaw::exact_damping, {1000, 0}, 0.1, 0, 0.02, h, 50), -80);
  EXPECT_DOUBLE_EQ(
      PdPostureController::torque(PdLaw::exact_damping, {1000, 20}, 0.1, -0.5, 0.02, h, 0),
      -80 + 10);
}

TEST(PdLimitedDamping, ExplicitBelowTheLimitBoundedAboveIt) {
  // Below h kd m = kPdDampingLimit the explicit law exactly; above it the damping is
  // kPdDampingLimit / (h m): one step of a lone inertia keeps half its velocity, whatever kd.
  const double h = 1e-3, m = 400, qd = 0.7;
  for (double x : {0.0, 0.1, 0.49}) {
    const PdGains g{1000, x / (h * m)};
    EXPECT_DOUBLE_EQ(PdPostureController::torque(PdLaw::limited_damping, g, 0.1, qd, 0.02, h, m),
                     PdPostureController::torque(PdLaw::explicit_pd, g, 0.1, qd, 0.02, h, m));
  }
  for (double x : {0.5, 2.0, 1e6}) {
    const double tau =
        PdPostureController::torque(PdLaw::limited_damping, {0, x / (h * m)}, 0, qd, 0, h, m);
    EXPECT_NEAR(qd + h * m * tau, qd * (1 - kPdDampingLimit), 1e-12) << x;
  }
}

TEST(PdSubjectScaling, FactorsFollowGeometricSimilarity) {
  const PdGainFactors one = pd_gain_factors(73, 1.741, 73, 1.741);
  EXPECT_DOUBLE_EQ(one.joint_kp, 1);
  EXPECT_DOUBLE_EQ(one.joint_kd, 1);
  EXPECT_DOUBLE_EQ(one.balance_kp, 1);
  EXPECT_DOUBLE_EQ(one.balance_kd, 1);
  // Twice the mass, four times the height: kp ~ M H, kd ~ M H^1.5, balance M and M H^0.5.
  const PdGainFactors f = pd_gain_factors(146, 4 * 1.741, 73, 1.741);
  EXPECT_DOUBLE_EQ(f.joint_kp, 8);
  EXPECT_DOUBLE_EQ(f.joint_kd, 16);
  EXPECT_DOUBLE_EQ(f.balance_kp, 2);
  EXPECT_DOUBLE_EQ(f.balance_kd, 4);
}

TEST(PdSubjectScaling, TheControllerScalesItsGainsOnlyWhenAsked) {
  Model m = test::deleva();
  m.subject.mass = 36.5;  // half the reference mass, same height
  PdPostureParams p = pd_default_params();
  const PdPostureController off(m, p);
  EXPECT_DOUBLE_EQ(off.gains()[static_cast<size_t>(m.joint_index("knee_l"))][0].kp, 1500);
  p.scale_with_subject = true;
  const PdPostureController on(m, p);
  const auto& knee = on.gains()[static_cast<size_t>(m.joint_index("knee_l"))][0];
  EXPECT_DOUBLE_EQ(knee.kp, 750);
  EXPECT_DOUBLE_EQ(knee.kd, 15);
  const auto& abd = on.gains()[static_cast<size_t>(m.joint_index("hip_r"))][1];
  EXPECT_DOUBLE_EQ(abd.kp, 150);
  EXPECT_DOUBLE_EQ(abd.kd, 100);
  EXPECT_DOUBLE_EQ(on.params().balance.kp_x, 1000);
  EXPECT_DOUBLE_EQ(on.params().balance.kd_z, 100);
}

TEST(ReflexSubjectScaling, FactorsAreOneForTheReferenceAndFollowTheRulesPowers) {
  const ReflexGainFactors one = reflex_gain_factors(73, 1.741, 73, 1.741);
  // Exactly 1 (not nearly): the default subject's runs stay byte-identical.
  for (double x :
       {one.excitation, one.force, one.position, one.rate, one.com_offset, one.com_velocity})
    EXPECT_EQ(x, 1.0);
  // mu = 8, eta = 4: rho = mu^(1/3) = 2, the time scale eta^0.5 = 2.
  const ReflexGainFactors f = reflex_gain_factors(8 * 73, 4 * 1.741, 73, 1.741);
  EXPECT_DOUBLE_EQ(f.excitation, 2);    // rho
  EXPECT_DOUBLE_EQ(f.force, 1);         // 1
  EXPECT_DOUBLE_EQ(f.position, 2);      // rho
  EXPECT_DOUBLE_EQ(f.rate, 4);          // rho eta^0.5
  EXPECT_DOUBLE_EQ(f.com_offset, 0.5);  // rho / eta
  EXPECT_DOUBLE_EQ(f.com_velocity, 1);  // rho eta^-0.5
  // The small corner, 1.45 m and BMI 18, in closed form.
  const double mu = 18 * 1.45 * 1.45 / 73, eta = 1.45 / 1.741;
  const ReflexGainFactors s = reflex_gain_factors(18 * 1.45 * 1.45, 1.45, 73, 1.741);
  EXPECT_DOUBLE_EQ(s.excitation, std::pow(mu, 1.0 / 3));
  EXPECT_DOUBLE_EQ(s.rate, std::pow(mu, 1.0 / 3) * std::pow(eta, 0.5));
  EXPECT_DOUBLE_EQ(s.com_offset, std::pow(mu, 1.0 / 3) / eta);
  EXPECT_DOUBLE_EQ(s.com_velocity, std::pow(mu, 1.0 / 3) * std::pow(eta, -0.5));
}

TEST(ReflexSubjectScaling, TheLawScalesItsGainsOnlyWhenAsked) {
  Model m = test::deleva();
  m.subject.mass = 8 * 73.0;     // rho = 2
  m.subject.height = 4 * 1.741;  // eta = 4
  ReflexParams p = reflex_default_params();
  const ReflexParams off = reflex_scaled_to_subject(p, m.subject);
  EXPECT_DOUBLE_EQ(off.muscles.at("TA").length_gain, 1.1);
  EXPECT_DOUBLE_EQ(off.balance_kp, 10);
  p.pd.scale_with_subject = true;
  const ReflexParams on = reflex_scaled_to_subject(p, m.subject);
  EXPECT_DOUBLE_EQ(on.muscles.at("SOL").prestim, 0.02);
  EXPECT_DOUBLE_EQ(on.muscles.at("VAS").force_gain, 1.15);
  EXPECT_DOUBLE_EQ(on.muscles.at("TA").length_gain, 2.2);
  EXPECT_DOUBLE_EQ(on.muscles.at("TA").length_offset, 0.71);
  EXPECT_DOUBLE_EQ(on.muscles.at("GLU").velocity_gain, 2.0);
  EXPECT_DOUBLE_EQ(on.sol_ta_gain, 0.3);
  EXPECT_DOUBLE_EQ(on.lean_kp, 3.82);
  EXPECT_DOUBLE_EQ(on.lean_kd, 0.8);
  EXPECT_DOUBLE_EQ(on.balance_kp, 5);
  EXPECT_DOUBLE_EQ(on.balance_kd, 3);
  EXPECT_DOUBLE_EQ(on.balance_inhibition, 1);
  EXPECT_DOUBLE_EQ(on.muscles.at("SOL").delay, 0.02);  // delays are not scaled
  // The PD part is the PdPostureController's to scale: left as it was.
  EXPECT_TRUE(on.pd.scale_with_subject);
  EXPECT_DOUBLE_EQ(on.pd.kind_gains.at("knee").kp, p.pd.kind_gains.at("knee").kp);
  // And the law the ReflexController builds uses them.
  const ReflexLaw law(m, p);
  EXPECT_DOUBLE_EQ(law.params().balance_kp, 5);
}

}  // namespace
}  // namespace vibwalk
