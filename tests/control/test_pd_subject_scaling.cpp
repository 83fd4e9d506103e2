// Issue 18: the exact-damping law decays a lone inertia exactly as the continuous damper, and
// the PD gains follow the subject by geometric similarity (pd_subject_scaling.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "control_fixture.hpp"
#include "vibwalk/sim/control/pd_posture.hpp"
#include "vibwalk/sim/control/pd_subject_scaling.hpp"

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

}  // namespace
}  // namespace vibwalk
