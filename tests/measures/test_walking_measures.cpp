// The walking measures (walking_measures.hpp) on a gait worked by hand: 1 kHz samples, each
// foot 0.6 s in stance and 0.4 s in swing (stride 1 s), loads 0 or 400 N against a 200 N
// threshold, so each heel strike is 0.5 ms before its stance's first sample. The COM moves
// forward at 1.2 m/s; the feet land 0.6 m apart; the right foot lands 5 cm right of the
// midline, then 7 cm, then 5 cm again; the left foot 5 cm left. The bouncing variant: each
// foot lifts off again 20 ms after each heel strike for 10 ms (loaded [s, s + 0.02) and
// [s + 0.03, e) for a stance [s, e)), as the planar walker's feet do (docs/walking.md).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "vibwalk/sim/measures/walking_measures.hpp"

using namespace vibwalk::measures;

namespace {

bool in(double t, double start, double end) {
  return t >= start - 1e-9 && t < end - 1e-9;
}

// A stance [start, end) whose foot bounces 10 ms after 20 ms (none in the stance at t = 0).
bool bouncing(double t, double start, double end) {
  return in(t, start, end) && (start == 0 || !in(t, start + 0.02, start + 0.03));
}

// The gait above, the walkway at z(t) (its velocity vz(t)); everything lateral rides on it.
WalkingMeasures gait(double (*wz)(double), double (*wvz)(double), bool bounce = false,
                     GaitDebounce db = {}) {
  WalkingMeasures m(200.0, 0.981, 9.81, 70.0, db);  // omega_0 = sqrt(10) 1/s
  bool (*st)(double, double, double) = bounce ? bouncing : in;
  for (int i = 0; i <= 2600; ++i) {
    const double t = i * 1e-3;
    WalkingSample s;
    s.t = t;
    const bool left = st(t, 0, 0.6) || st(t, 1.0, 1.6) || st(t, 2.0, 2.7);
    const bool right = st(t, 0.5, 1.1) || st(t, 1.5, 2.1) || st(t, 2.5, 2.7);
    s.load = {left ? 400.0 : 0.0, right ? 400.0 : 0.0};
    // Each foot is at its landing spot from its heel strike on (its swing is not measured).
    s.foot_x = {t < 0.9995   ? 0.0
                : t < 1.9995 ? 1.2
                             : 2.4,
                t < 1.4995   ? 0.6
                : t < 2.4995 ? 1.8
                             : 3.0};
    s.foot_z = {-0.05 + wz(t), (t >= 1.4995 && t < 2.4995 ? 0.07 : 0.05) + wz(t)};
    s.com_x = 1.2 * t;
    s.com_z = wz(t);
    s.com_vz = 0.1 + wvz(t);
    s.trunk_z = 0.01 * std::sin(2 * M_PI * t) + wz(t);
    s.walkway_z = wz(t);
    s.walkway_vz = wvz(t);
    m.add(s);
  }
  return m;
}

double still(double) {
  return 0;
}
double sway_z(double t) {
  return 0.02 * std::sin(2 * M_PI * 0.7 * t);
}
double sway_vz(double t) {
  return 0.02 * 2 * M_PI * 0.7 * std::cos(2 * M_PI * 0.7 * t);
}

void expect_hand_values(const WalkingSummary& w) {
  // Heel strikes R 0.4995, L 0.9995, R 1.4995, L 1.9995, R 2.4995: four steps, ending at
  // L 0.9995, R 1.4995, L 1.9995 and R 2.4995.
  ASSERT_EQ(w.steps, 4);
  EXPECT_NEAR(w.step_time.mean, 0.5, 1e-12);
  EXPECT_NEAR(w.step_time.std, 0.0, 1e-12);
  EXPECT_EQ(w.step_time.unit, "s");
  EXPECT_NEAR(w.cadence.mean, 120.0, 1e-9);
  EXPECT_EQ(w.cadence.unit, "steps/min");
  EXPECT_NEAR(w.step_length.mean, 0.6, 1e-12);
  EXPECT_NEAR(w.step_length.std, 0.0, 1e-12);
  EXPECT_NEAR(w.speed.mean, 1.2, 1e-9);
  // Widths at the steps' ends 0.10, 0.12, 0.12, 0.10: mean 0.11, std 0.01.
  EXPECT_NEAR(w.step_width.mean, 0.11, 1e-12);
  EXPECT_NEAR(w.step_width.std, 0.01, 1e-12);
  EXPECT_NEAR(w.step_width.cv, 0.01 / 0.11, 1e-10);
  EXPECT_EQ(w.step_width.n, 4);
  // Both feet loaded for 0.1 s of each 0.5 s step.
  EXPECT_NEAR(w.double_support_fraction.mean, 0.2, 1e-9);
  // XcoM = 0.1 / sqrt(10) = 0.0316228 m right of the midline: the right strikes give
  // 0.07 - XcoM and 0.05 - XcoM, the left ones XcoM + 0.05 twice.
  const double x = 0.1 / std::sqrt(10.0);
  const double mean = ((0.07 - x) + (0.05 - x) + 2 * (x + 0.05)) / 4;  // 0.055 m
  EXPECT_NEAR(mean, 0.055, 1e-15);
  EXPECT_NEAR(w.mos_ml_heel_strike.mean, mean, 1e-9);
  EXPECT_EQ(w.mos_ml_heel_strike.unit, "m");
  // The trunk's 1 cm sine at 1 Hz: each half period spans 0 to +-1 cm.
  EXPECT_NEAR(w.trunk_ml_sway.mean, 0.01, 1e-6);
  EXPECT_NEAR(w.trunk_ml_sway.std, 0.0, 1e-6);
}

}  // namespace

TEST(WalkingMeasures, AGaitWorkedByHand) {
  const WalkingSummary w = gait(still, still).summary();
  expect_hand_values(w);
  // Events: 5 heel strikes and 5 toe-offs (L 0.5995, R 1.0995, L 1.5995, R 2.0995 and the
  // last samples' none), in time order.
  int strikes = 0, offs = 0;
  for (const GaitEvent& e : w.events) (e.kind == GaitEventKind::heel_strike ? strikes : offs)++;
  EXPECT_EQ(strikes, 5);
  EXPECT_EQ(offs, 4);
  EXPECT_NEAR(w.events.front().t, 0.4995, 1e-12);
  EXPECT_EQ(w.events.front().side, 1);
}

// summary(until): the steps closing at or before `until` (the runner's cut of a fall's
// stumbling steps). The steps close at 0.9995, 1.4995, 1.9995 and 2.4995 s; widths 0.10,
// 0.12, 0.12, 0.10 m.
TEST(WalkingMeasures, UntilKeepsTheStepsClosedByThen) {
  const WalkingMeasures m = gait(still, still);
  const WalkingSummary all = m.summary();
  EXPECT_TRUE(std::isinf(all.until));
  const WalkingSummary two = m.summary(1.4995);  // exactly a closing heel strike: kept
  EXPECT_EQ(two.until, 1.4995);
  ASSERT_EQ(two.steps, 2);
  EXPECT_NEAR(two.step_width.mean, 0.11, 1e-12);
  EXPECT_NEAR(two.step_width.std, 0.01, 1e-12);
  EXPECT_EQ(two.cost_of_transport.n, 2);
  EXPECT_EQ(two.events.size(), all.events.size());  // every event, whatever `until`
  const WalkingSummary three = m.summary(2.2);
  ASSERT_EQ(three.steps, 3);
  EXPECT_NEAR(three.step_width.mean, (0.10 + 0.12 + 0.12) / 3, 1e-12);
  EXPECT_EQ(m.summary(0.9).steps, 0);
  EXPECT_EQ(m.summary(0.9).step_time.n, 0);
  EXPECT_EQ(m.summary(10.0).steps, 4);
}

int count(const WalkingSummary& w, GaitEventKind kind) {
  int n = 0;
  for (const GaitEvent& e : w.events) n += e.kind == kind;
  return n;
}

TEST(WalkingMeasures, ABouncingFootIsDebounced) {
  // The bounces last 10 ms after 20 ms of stance: under the default 0.05 s minimum stance
  // they are no events, and every value is the gait's without them, the events included.
  const WalkingSummary w = gait(still, still, true).summary();
  expect_hand_values(w);
  const WalkingSummary plain = gait(still, still).summary();
  ASSERT_EQ(w.events.size(), plain.events.size());
  for (size_t i = 0; i < w.events.size(); ++i) {
    EXPECT_EQ(w.events[i].t, plain.events[i].t) << i;
    EXPECT_EQ(w.events[i].side, plain.events[i].side) << i;
    EXPECT_EQ(w.events[i].kind, plain.events[i].kind) << i;
  }
  EXPECT_EQ(kDefaultMinPhaseTime, 0.05);
}

TEST(WalkingMeasures, WithoutDebounceEachBounceIsAnEvent) {
  // No minimum: each of the 5 heel strikes (R 0.4995, L 0.9995, R 1.4995, L 1.9995,
  // R 2.4995) gets a toe-off 19.5 + 0.5 = 20 ms later (t + 0.02) and a second heel strike at
  // t + 0.03: 10 heel strikes, 4 + 5 = 9 toe-offs. The second strike is the same foot's, so
  // it restarts the step: each of the 4 steps runs from t + 0.03 to the other foot's next
  // first strike 0.5 s after t: 0.47 s (cadence 60 / 0.47).
  const WalkingSummary w = gait(still, still, true, GaitDebounce{0, 0}).summary();
  EXPECT_EQ(count(w, GaitEventKind::heel_strike), 10);
  EXPECT_EQ(count(w, GaitEventKind::toe_off), 9);
  ASSERT_EQ(w.steps, 4);
  EXPECT_NEAR(w.step_time.mean, 0.47, 1e-12);
  EXPECT_NEAR(w.cadence.mean, 60.0 / 0.47, 1e-9);
  EXPECT_NEAR(w.events[1].t, 0.5195, 1e-12);  // R's bounce off: load 0 from t = 0.520
  EXPECT_EQ(w.events[1].kind, GaitEventKind::toe_off);
  EXPECT_NEAR(w.events[2].t, 0.5295, 1e-12);
  EXPECT_EQ(w.events[2].kind, GaitEventKind::heel_strike);
}

TEST(WalkingMeasures, AChangeThatLastsWaitsForTheMinimum) {
  // The right foot lands at 0.0995 (loaded from the 0.100 sample) and leaves for good at
  // 0.1195: its toe-off is taken when its stance has lasted 0.05 s, at 0.1495; the left
  // foot stays loaded throughout.
  WalkingMeasures m(200.0, 1.0, 9.81, 70.0);
  for (int i = 0; i <= 300; ++i) {
    WalkingSample s;
    s.t = i * 1e-3;
    s.load = {400.0, in(s.t, 0.1, 0.12) ? 400.0 : 0.0};
    m.add(s);
  }
  const WalkingSummary w = m.summary();
  ASSERT_EQ(w.events.size(), 2u);
  EXPECT_EQ(w.events[0].kind, GaitEventKind::heel_strike);
  EXPECT_NEAR(w.events[0].t, 0.0995, 1e-12);
  EXPECT_EQ(w.events[1].kind, GaitEventKind::toe_off);
  EXPECT_EQ(w.events[1].side, 1);
  EXPECT_NEAR(w.events[1].t, 0.0995 + 0.05, 1e-12);
}

TEST(WalkingMeasures, RelativeToAMovingWalkway) {
  // The same gait on a walkway swaying 2 cm at 0.7 Hz, everything lateral carried along.
  expect_hand_values(gait(sway_z, sway_vz).summary());
}

TEST(WalkingMeasures, NoStepsWithoutAlternatingHeelStrikes) {
  WalkingMeasures m(200.0, 1.0, 9.81, 70.0);
  for (int i = 0; i < 1000; ++i) {
    WalkingSample s;
    s.t = i * 1e-3;
    s.load = {400.0, 400.0};  // standing: both feet loaded throughout
    m.add(s);
  }
  const WalkingSummary w = m.summary();
  EXPECT_EQ(w.steps, 0);
  EXPECT_EQ(w.events.size(), 0u);
  EXPECT_EQ(w.speed.n, 0);
  EXPECT_EQ(w.speed.unit, "m/s");
}

TEST(WalkingMeasures, BadLegLengthAndGravityAreNamed) {
  try {
    WalkingMeasures(200.0, -1.0, 9.81, 70.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "walking measures: leg length must be > 0, got -1");
  }
  try {
    WalkingMeasures(200.0, 1.0, 0.0, 70.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "walking measures: g must be > 0, got 0");
  }
  try {
    WalkingMeasures(200.0, 1.0, 9.81, 70.0, GaitDebounce{-1, 0.05});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "walking measures: min_stance must be >= 0, got -1");
  }
  try {
    WalkingMeasures(200.0, 1.0, 9.81, 70.0, GaitDebounce{0.05, -0.5});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "walking measures: min_swing must be >= 0, got -0.5");
  }
}
