// The analytic check of issue 18, end to end through the physics: a body of mass m on a
// spring k and damper c to the platform, shaken sideways. Its transmissibility and lateral
// apparent mass have the closed form
//   T(w) = (k + i c w) / (k - m w^2 + i c w),   M(w) = m T(w),
// and the measures (sine fits, Welch H(f), the frontal mode fit) must reproduce magnitude
// and phase within 1% (phase: 0.01 rad). The model format has no spring to the platform
// (its joints are rotational and the body stands on contacts), so the body is built in
// code: one sphere, gravity 0, no platform box, the spring-damper an Actuator on the
// platform's prescribed motion. Its force is the platform's only force on the body, so the
// test writes it where the feet's ground reaction goes (BodyState::feet) for the apparent
// mass.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "vibwalk/sim/measures/standing_measures.hpp"
#include "vibwalk/sim/simulation.hpp"

namespace vibwalk::measures {
namespace {

constexpr double kMass = 10;                            // [kg]
constexpr double kFn = 1.2, kZeta = 0.3;                // [Hz], [-]
const double kK = kMass * std::pow(2 * M_PI * kFn, 2);  // 568.5 N/m
const double kC = 2 * kZeta * std::sqrt(kK * kMass);    // 45.2 N s/m

Model sphere_body() {
  Model m;
  m.name = "sdof";
  m.subject.height = m.subject.mass = 1.0;
  m.simulation.gravity = 0;
  Segment s;
  s.name = "body";
  s.shape = ShapeKind::sphere;
  s.radius = s.radius_ref = 0.1;
  s.length = s.length_ref = 0.2;
  s.mass = kMass;
  s.inertia = Eigen::Vector3d::Constant(0.4 * kMass * 0.01);
  m.segments.push_back(s);
  return m;
}

/// Lateral spring and damper between the platform and the body's COM.
double spring_force(const BodyState& s) {
  return kK * (s.platform.z - s.segments[0].pose.p_W.z()) +
         kC * (s.platform.vz - s.segments[0].v_W.z());
}

class SpringDamper : public Actuator {
 public:
  void apply(double, double, const BodyState& s, BodyCommands& c) override {
    c.add_force(0, s.segments[0].pose.p_W, Eigen::Vector3d(0, 0, spring_force(s)));
  }
};

std::complex<double> closed_form_t(double f) {
  const double w = 2 * M_PI * f;
  const std::complex<double> num(kK, kC * w);
  return num / (num - kMass * w * w);
}

double phase_error(double got, double want) {  // [rad]
  return std::fabs(std::remainder(got - want, 2 * M_PI));
}

void check_frequency(double f) {
  SCOPED_TRACE("drive " + std::to_string(f) + " Hz");
  const Model model = sphere_body();
  SimulationOptions o;
  // [s]. The physics reports a segment's a_z at t as (v(t) - v(t - h)) / h, the
  // acceleration of the forces at t - h for an explicit force like this spring's: H(f) of
  // the accelerations lags the closed form by w h (0.0094 rad at 3 Hz with h = 0.5 ms,
  // 0.0047 rad at 0.25 ms; the displacement fits have no such lag).
  o.substep = 2.5e-4;
  o.build_platform = false;
  o.platform_motion = PlatformMotion::sine(0.01, f);
  Simulation sim(model, o);
  SpringDamper spring;
  sim.add_actuator(&spring);
  MeasureOptions mo;
  mo.segments = {"body"};
  mo.frequencies = {f};
  mo.start_time = 6;  // the transient decays as exp(-zeta w_n t) = exp(-2.26 t): 1e-6 at 6 s
  mo.gravity = 9.81;  // only the fall and slip thresholds use it
  mo.fall.contact_tolerance = -1;  // the sphere rests on the (absent) platform's top
  mo.substep = o.substep;
  mo.decimation = 20;  // 200 Hz
  StandingMeasures sm(sim.model(), mo);
  auto sample = [&] {
    BodyState s = sim.state();
    s.feet[kLeft].force_W = Eigen::Vector3d(0, 0, spring_force(s));
    sm.add(s);
  };
  sm.add_substep(sim.state());
  sample();
  for (long n = 1; n <= 56000; ++n) {  // 14 s
    ASSERT_TRUE(sim.step()) << sim.stop_message();
    sm.add_substep(sim.state());
    if (n % 20 == 0) sample();
  }
  const StandingSummary r = sm.summary();
  ASSERT_FALSE(r.fell) << r.fall_reason;
  const std::complex<double> t = closed_form_t(f);
  const SegmentSummary& g = r.segments[0];
  ASSERT_EQ(g.response.size(), 1u);
  EXPECT_NEAR(g.response[0].acceleration_ratio / std::abs(t), 1, 0.01);
  EXPECT_NEAR(g.response[0].displacement_ratio / std::abs(t), 1, 0.01);
  EXPECT_LT(phase_error(g.response[0].displacement_phase_deg * M_PI / 180, std::arg(t)), 0.01);
  // H(f) from the anti-aliased accelerations at the drive frequency, coherence ~1.
  ASSERT_DOUBLE_EQ(g.transfer_at_drive.frequency, f);
  EXPECT_NEAR(std::abs(g.transfer_at_drive.h) / std::abs(t), 1, 0.01);
  EXPECT_LT(phase_error(std::arg(g.transfer_at_drive.h), std::arg(t)), 0.01);
  EXPECT_GT(g.transfer_at_drive.coherence, 0.999);
  // Apparent mass m T.
  ASSERT_EQ(r.apparent_mass.size(), 1u);
  EXPECT_NEAR(r.apparent_mass[0].magnitude / (kMass * std::abs(t)), 1, 0.01);
  EXPECT_LT(phase_error(r.apparent_mass[0].phase_deg * M_PI / 180, std::arg(t)), 0.01);
  // The frontal mode fit recovers the spring's natural frequency and damping ratio.
  ASSERT_TRUE(r.frontal_mode.fitted);
  EXPECT_NEAR(r.frontal_mode.natural_frequency / kFn, 1, 0.01);
  EXPECT_NEAR(r.frontal_mode.damping_ratio / kZeta, 1, 0.01);
}

TEST(SdofPlatform, BelowResonance) {
  check_frequency(0.5);
}
TEST(SdofPlatform, NearResonance) {
  check_frequency(1.25);
}
TEST(SdofPlatform, AboveResonance) {
  check_frequency(3.0);
}

}  // namespace
}  // namespace vibwalk::measures
