// Margin of stability, base of support, clearance and fall detection on synthetic states
// (the standing pose of the default model, moved by hand), against numbers worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "model_files.hpp"
#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/sim/measures/balance.hpp"
#include "vibwalk/sim/measures/standing_measures.hpp"

namespace vibwalk::measures {
namespace {

using test::deleva;

BodyState standing_state(const Model& m) {
  BodyState s = BodyState::zeros(m);
  const auto pose = standing_pose(m, zero_angles(m));
  for (size_t i = 0; i < pose.size(); ++i) s.segments[i].pose = pose[i];
  s.com_W = centre_of_mass(m, pose);
  return s;
}

void shift(BodyState& s, const Eigen::Vector3d& d) {
  for (auto& g : s.segments) g.pose.p_W += d;
  s.com_W += d;
}

/// `s0` at time t on a platform moving z = A sin(w t) (its velocity and acceleration too).
BodyState on_sine_platform(const BodyState& s0, double t, double A, double w) {
  BodyState s = s0;
  s.time = t;
  s.platform.z = A * std::sin(w * t);
  s.platform.vz = A * w * std::cos(w * t);
  s.platform.az = -A * w * w * std::sin(w * t);
  return s;
}

TEST(Xcom, HofsFormulaByHand) {
  // l = 1 m, g = 9.81: sqrt(g / l) = 3.1321; COM 0.03 m right of a platform at -0.01 m,
  // moving 0.2 m/s right while the platform moves at -0.1 m/s: relative 0.3 m/s.
  // XcoM = 0.04 + 0.3 / 3.132092 = 0.04 + 0.0957826 = 0.1357826 m.
  EXPECT_NEAR(xcom_z(0.03, 0.2, -0.01, -0.1, 1.0, 9.81), 0.1357826, 1e-7);
  EXPECT_DOUBLE_EQ(xcom_z(0.01, 0.0, 0.01, 0.0, 1.0, 9.81), 0.0);
}

TEST(MarginOfStability, DefaultModelStandingByHand) {
  const Model& m = deleva();
  BodyState s = standing_state(m);
  // The lateral contact spheres: pads at foot z +-0.04 m; the feet sit under the hip
  // joints, 0.045 m + 0.045 m from the sacrum's axis (hip halves of 0.09 m whose joint is at
  // their distal end, 0.045 m from their COM at 0.045 m; issue 18): outer pads at z = +-0.13 m.
  const BaseOfSupport bos = base_of_support(m, s);
  ASSERT_EQ(bos.points_xz.size(), 6u);
  EXPECT_NEAR(bos.z_min, -0.13, 1e-9);
  EXPECT_NEAR(bos.z_max, 0.13, 1e-9);
  // At rest with the COM on the midline: MoS = 0.13 m.
  const double l = s.com_W.y();
  EXPECT_NEAR(margin_of_stability(xcom_z(s.com_W.z(), 0, 0, 0, l, 9.81), bos), 0.13, 1e-9);
  // Body and platform 0.05 m to the right, COM 0.1 m/s left relative to the platform:
  // XcoM = 0 - 0.1 / sqrt(9.81 / l); the nearest edge is the left one (-0.13 m).
  shift(s, Eigen::Vector3d(0, 0, 0.05));
  s.platform.z = 0.05;
  s.com_v_W.z() = 0.3;
  s.platform.vz = 0.4;
  const double xi = xcom_z(s.com_W.z(), s.com_v_W.z(), s.platform.z, s.platform.vz, l, 9.81);
  EXPECT_NEAR(xi, -0.1 / std::sqrt(9.81 / l), 1e-12);
  const BaseOfSupport b2 = base_of_support(m, s);
  EXPECT_NEAR(b2.z_min, -0.13, 1e-9);
  EXPECT_NEAR(margin_of_stability(xi, b2), 0.13 - 0.1 / std::sqrt(9.81 / l), 1e-12);
}

TEST(MarginOfStability, OnlySpheresInContactCount) {
  const Model& m = deleva();
  BodyState s = standing_state(m);
  // Lift the left foot's spheres by 1 cm: the base of support is the right foot alone,
  // z in [0.05, 0.13]; a COM on the midline is 0.05 m outside it.
  for (const char* n : {"heel_l", "pad1_l", "pad2_l"})
    s.segments[m.segment_index(n)].pose.p_W.y() += 0.01;
  const BaseOfSupport bos = base_of_support(m, s);
  EXPECT_EQ(bos.points_xz.size(), 3u);
  EXPECT_NEAR(bos.z_min, 0.05, 1e-9);
  EXPECT_NEAR(margin_of_stability(0.0, bos), -0.05, 1e-9);
}

TEST(FallDetection, StandingIsNotAFall) {
  const Model& m = deleva();
  const BodyState s = standing_state(m);
  const FallCheck f = check_fall(m, s, s.com_W.y());
  EXPECT_FALSE(f.fallen) << f.reason;
  // The heel's sphere touches; the shank is 0.1 m - radius above the top.
  EXPECT_NEAR(segment_clearance(m, s, m.segment_index("heel_l")), 0.0, 1e-9);
  EXPECT_GT(segment_clearance(m, s, m.segment_index("shank_l")), 0.03);
}

TEST(FallDetection, LowComIsAFall) {
  const Model& m = deleva();
  BodyState s = standing_state(m);
  const double l = s.com_W.y();
  s.com_W.y() = 0.69 * l;
  const FallCheck f = check_fall(m, s, l);
  EXPECT_TRUE(f.fallen);
  char want[128];
  std::snprintf(want, sizeof want, "COM at %.3f m, below 70%% of %.3f m", 0.69 * l, l);
  EXPECT_EQ(f.reason, want);
  s.com_W.y() = 0.71 * l;
  EXPECT_FALSE(check_fall(m, s, l).fallen);
}

TEST(FallDetection, AHandOnThePlatformIsAFall) {
  const Model& m = deleva();
  BodyState s = standing_state(m);
  const int hand = m.segment_index("hand_r");
  // Put the hand's capsule so that its distal end centre is 1 mm above the top: clearance
  // 1 mm - radius < 0: touching.
  const Segment& g = m.segments[hand];
  const double low = s.segments[hand].pose.point_W(g.distal()).y();
  s.segments[hand].pose.p_W.y() -= low - 0.001;
  EXPECT_NEAR(segment_clearance(m, s, hand), 0.001 - g.radius, 1e-12);
  const FallCheck f = check_fall(m, s, s.com_W.y());
  EXPECT_TRUE(f.fallen);
  EXPECT_EQ(f.reason, "segment hand_r touches the platform");
}

TEST(FallDetection, RollTiltsThePlatformTop) {
  const Model& m = deleva();
  BodyState s = standing_state(m);
  // A sphere 0.3 m to the right of the platform's centre line, platform rolled by 2 deg
  // about +X: the top there is 0.3 sin(2 deg) higher (the right side rises for +roll, the
  // top's normal being R_x(roll) (0, 1, 0) = (0, cos, sin)).
  const int heel = m.segment_index("heel_r");
  s.segments[heel].pose.p_W = Eigen::Vector3d(0, 0.02, 0.3);
  s.platform.roll = 2 * M_PI / 180;
  const double r = m.segments[heel].radius;
  EXPECT_NEAR(segment_clearance(m, s, heel),
              std::cos(s.platform.roll) * 0.02 + std::sin(s.platform.roll) * 0.3 - r, 1e-12);
}

TEST(StandingMeasures, AccumulatesASyntheticSway) {
  const Model& m = deleva();
  MeasureOptions o;
  o.frequencies = {1.0};
  o.segments = {"sacrum", "head"};
  StandingMeasures meas(m, o);
  const BodyState s0 = standing_state(m);
  // Platform z = A sin(w t); the body rigidly follows at half the amplitude, in phase.
  const double A = 0.02, w = 2 * M_PI;
  for (int i = 0; i < 2000; ++i) {  // two whole periods
    const double t = i * 1e-3;
    BodyState s = on_sine_platform(s0, t, A, w);
    shift(s, Eigen::Vector3d(0, 0, 0.5 * s.platform.z));
    for (auto& g : s.segments) g.a_W.z() = 0.5 * s.platform.az;
    s.com_v_W.z() = 0.5 * s.platform.vz;
    s.feet[0].force_W.y() = 300;
    s.feet[1].force_W.y() = 400;
    meas.add(s, std::vector<double>(m.muscles.size(), 0.1));
  }
  const StandingSummary r = meas.summary();
  EXPECT_FALSE(r.fell);
  ASSERT_EQ(r.segments.size(), 2u);
  EXPECT_NEAR(r.segments[0].response[0].displacement_ratio, 0.5, 1e-9);
  EXPECT_NEAR(r.segments[0].response[0].acceleration_ratio, 0.5, 1e-9);
  EXPECT_NEAR(r.segments[0].response[0].displacement_phase_deg, 0.0, 1e-6);
  EXPECT_NEAR(r.segments[1].transmissibility, 0.5, 1e-9);
  // Relative to the platform the body moves by -0.5 A sin: excursion A.
  EXPECT_NEAR(r.com_excursion, A, 1e-6);
  EXPECT_NEAR(r.segments[0].z_relative.std, 0.5 * A / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(r.feet[0].grf_y.mean, 300, 1e-9);
  EXPECT_DOUBLE_EQ(r.feet[1].contact_fraction, 1.0);
  EXPECT_NEAR(r.activation_rms[3], 0.1, 1e-12);
  // MoS by hand: in platform coordinates the feet (moving with the body) put the edges at
  // +-0.13 - 0.5 A sin, and XcoM = -0.5 A sin - 0.5 A w cos / sqrt(g / l), so the right
  // margin is 0.13 + 0.5 A w k cos and the left 0.13 - 0.5 A w k cos, k = 1 / sqrt(g / l):
  // min over time 0.13 - 0.5 A w k (at t = 0 and 1 s).
  // Hof's l: the COM's height above the ankle joints' centres (issue 18).
  const double k = 1 / std::sqrt(9.81 / r.pendulum_length);
  EXPECT_NEAR(r.margin_of_stability.min, 0.13 - 0.5 * A * w * k, 1e-9);
}

TEST(StandingMeasures, PendulumLengthIsTheComHeightAboveTheAnkles) {
  const Model& m = deleva();
  const BodyState s0 = standing_state(m);
  // The ankle joint centres by hand: ankle_l/_r at child_position of foot_l/_r, both at the
  // same height in the standing pose.
  const Joint& ankle = m.joints[static_cast<size_t>(m.joint_index("ankle_l"))];
  const double y_ankle =
      s0.segments[static_cast<size_t>(ankle.child_index)].pose.point_W(ankle.child_position).y();
  StandingMeasures meas(m);
  meas.add(s0);
  const StandingSummary r = meas.summary();
  EXPECT_EQ(r.pendulum_from, "ankle");
  EXPECT_NEAR(r.pendulum_length, s0.com_W.y() - y_ankle, 1e-12);
  EXPECT_DOUBLE_EQ(r.com_height, s0.com_W.y());
  MeasureOptions o;
  o.pendulum_length = 0.9;
  StandingMeasures given(m, o);
  given.add(s0);
  EXPECT_EQ(given.summary().pendulum_from, "option");
  EXPECT_EQ(given.summary().pendulum_length, 0.9);
}

TEST(StandingMeasures, ApparentMassOfAForceLaggingThePlatform) {
  // The feet's lateral force is 50 kg times the platform's acceleration, 30 deg late,
  // split 0.6 / 0.4 between the feet: magnitude 50 kg, phase -30 deg.
  const Model& m = deleva();
  MeasureOptions o;
  o.frequencies = {2.0};
  StandingMeasures meas(m, o);
  const BodyState s0 = standing_state(m);
  const double A = 0.005, w = 2 * M_PI * 2.0, M0 = 50, lag = 30 * M_PI / 180;
  for (int i = 0; i < 1500; ++i) {  // three whole periods
    const double t = i * 1e-3;
    BodyState s = on_sine_platform(s0, t, A, w);
    const double force = -M0 * A * w * w * std::sin(w * t - lag);
    s.feet[0].force_W = Eigen::Vector3d(0, 300, 0.6 * force);
    s.feet[1].force_W = Eigen::Vector3d(0, 400, 0.4 * force);
    meas.add(s);
  }
  const StandingSummary r = meas.summary();
  ASSERT_EQ(r.apparent_mass.size(), 1u);
  EXPECT_EQ(r.apparent_mass[0].frequency, 2.0);
  EXPECT_NEAR(r.apparent_mass[0].magnitude, M0, 1e-9);
  EXPECT_NEAR(r.apparent_mass[0].normalized, M0 / m.total_mass(), 1e-12);
  EXPECT_NEAR(r.apparent_mass[0].phase_deg, -30, 1e-7);
}

TEST(StandingMeasures, UnknownSegmentIsSkippedAndNamed) {
  MeasureOptions o;
  o.segments = {"pelvis", "head", "neck_x"};
  StandingMeasures meas(deleva(), o);
  const StandingSummary r = meas.summary();
  ASSERT_EQ(r.segments.size(), 1u);
  EXPECT_EQ(r.segments[0].name, "head");
  EXPECT_EQ(r.missing_segments, (std::vector<std::string>{"pelvis", "neck_x"}));
}

}  // namespace
}  // namespace vibwalk::measures
