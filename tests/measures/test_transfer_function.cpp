// Anti-aliasing low-pass, Welch transfer function and coherence, and the frontal mode fit,
// against closed forms (issue 18).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "vibwalk/sim/measures/frontal_mode.hpp"
#include "vibwalk/sim/measures/transfer_function.hpp"

namespace vibwalk::measures {
namespace {

/// Steady-state gain of the filter at f [Hz]: amplitude of the last second's output over 1.
double gain_at(double f, double cutoff, double fs) {
  LowPass4 lp(cutoff, fs);
  double peak = 0;
  const int n = static_cast<int>(20 * fs);
  for (int i = 0; i < n; ++i) {
    const double y = lp.filter(std::sin(2 * M_PI * f * i / fs));
    if (i > n - static_cast<int>(fs)) peak = std::max(peak, std::fabs(y));
  }
  return peak;
}

TEST(LowPass4, ButterworthGainsByHand) {
  // |H(f)|^2 = 1 / (1 + (f / fc)^8) for the analog prototype; the bilinear transform
  // prewarped at fc keeps 1/sqrt(2) at fc exactly. At 1 kHz, fc = 40 Hz.
  EXPECT_NEAR(gain_at(40, 40, 1000), 1 / std::sqrt(2.0), 2e-3);
  EXPECT_NEAR(gain_at(2, 40, 1000), 1.0, 1e-4);
  // At 90 and 100 Hz (what a 100 Hz record aliases into 0-10 Hz): below the analog
  // prototype's 1 / sqrt(1 + 2.25^8) = 0.0390 and 1 / sqrt(1 + 2.5^8) = 0.0256 (the
  // bilinear map only steepens it).
  EXPECT_LT(gain_at(90, 40, 1000), 0.0390);
  EXPECT_LT(gain_at(100, 40, 1000), 0.0256);
  LowPass4 dc(40, 1000);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(dc.filter(3.5), 3.5, 1e-13);  // starts at rest
  LowPass4 pass(600, 1000);  // above fs / 2: passes through
  EXPECT_EQ(pass.filter(1.25), 1.25);
}

TEST(Decimator, KeepsEveryTenthSample) {
  Decimator d(1000, 10);
  double out = -1;
  int kept = 0;
  for (int i = 0; i < 100; ++i)
    if (d.push(2.0, out)) {
      ++kept;
      EXPECT_DOUBLE_EQ(out, 2.0);
    }
  EXPECT_EQ(kept, 10);
}

TEST(WelchSegment, WholePeriodsNearFourSeconds) {
  EXPECT_EQ(welch_segment(1900, 100, 1.0), 400u);   // 4 periods
  EXPECT_EQ(welch_segment(1900, 100, 0.75), 400u);  // 3 periods
  EXPECT_EQ(welch_segment(500, 100, 1.0), 200u);    // 2 periods <= 250 samples
  EXPECT_EQ(welch_segment(500, 100, 0.0), 250u);    // no drive: n / 2
  EXPECT_EQ(welch_segment(10, 100, 1.0), 0u);
}

TEST(WelchTransfer, GainAndDelayOfALinearSystem) {
  // y(t) = 2.5 x(t - 0.03 s), x a sum of sines at 1, 2.5 and 4 Hz (bins of 4 s segments at
  // 100 Hz). H(f) = 2.5 exp(-i 2 pi f 0.03), coherence 1 at those bins; at 3 Hz (two bins
  // from 2.5 Hz, beyond the Hann window's leakage) the input has no power: H and coherence
  // are 0 there by definition.
  const double fs = 100, delay = 0.03;
  auto x_of = [](double t) {
    return std::sin(2 * M_PI * t) + 0.5 * std::cos(2 * M_PI * 2.5 * t) +
           0.2 * std::sin(2 * M_PI * 4 * t + 1);
  };
  std::vector<double> x, y;
  for (int i = 0; i < 2000; ++i) {
    const double t = i / fs;
    x.push_back(x_of(t));
    y.push_back(2.5 * x_of(t - delay));
  }
  int used = 0;
  const auto bins = welch_transfer(x, y, fs, 400, 10, &used);
  EXPECT_EQ(used, 9);           // (2000 - 400) / 200 + 1
  ASSERT_EQ(bins.size(), 40u);  // 0.25 ... 10 Hz
  for (double f : {1.0, 2.5, 4.0}) {
    const TransferBin& b = bins[static_cast<size_t>(std::lround(f / 0.25)) - 1];
    EXPECT_DOUBLE_EQ(b.frequency, f);
    const std::complex<double> want = std::polar(2.5, -2 * M_PI * f * delay);
    EXPECT_LT(std::abs(b.h - want), 1e-9 * 2.5) << f;
    EXPECT_NEAR(b.coherence, 1.0, 1e-9) << f;
  }
  const TransferBin& b3 = bins[11];  // 3 Hz: leakage of 2.5 and 4 Hz is 0 two bins away
  EXPECT_DOUBLE_EQ(b3.frequency, 3.0);
  EXPECT_EQ(b3.h, std::complex<double>(0, 0));
  EXPECT_EQ(b3.coherence, 0.0);
}

TEST(WelchTransfer, OutputWhoseSignFlipsHasNoCoherence) {
  // x = sin(2 pi t); y = +-x with the sign + on 2 s blocks 0, 1, then - on 2, 3, and so on.
  // The input repeats every hop (2 s), so each segment's X is the same; segment k spans
  // blocks k and k+1, signs (+,+) (+,-) (-,-) (-,+) (+,+) (+,-) (-,-) (-,+) for k = 0..7:
  // their Y cancel in pairs, S_xy = 0 while S_yy > 0: coherence 0 (and H 0).
  const double fs = 100;
  std::vector<double> x, y;
  for (int i = 0; i < 1800; ++i) {
    const double t = i / fs;
    x.push_back(std::sin(2 * M_PI * t));
    y.push_back((i / 200) % 4 < 2 ? x.back() : -x.back());
  }
  int used = 0;
  const auto bins = welch_transfer(x, y, fs, 400, 2, &used);
  EXPECT_EQ(used, 8);
  ASSERT_EQ(bins.size(), 8u);
  EXPECT_DOUBLE_EQ(bins[3].frequency, 1.0);
  EXPECT_LT(bins[3].coherence, 1e-20);
  EXPECT_LT(std::abs(bins[3].h), 1e-10);
}

TEST(FrontalMode, RecoversTheModelsFrequencyAndDamping) {
  const double m = 75, fn = 1.2, zeta = 0.5;
  const std::complex<double> m1 = sdof_apparent_mass(m, fn, zeta, 1.0);
  // One frequency: exact.
  FrontalMode a = fit_frontal_mode({1.0}, {m1}, m);
  ASSERT_TRUE(a.fitted);
  EXPECT_NEAR(a.natural_frequency, fn, 1e-12);
  EXPECT_NEAR(a.damping_ratio, zeta, 1e-12);
  // Several: least squares, exact on model data.
  std::vector<double> f = {0.5, 1.0, 2.0, 4.0};
  std::vector<std::complex<double>> am;
  for (double x : f) am.push_back(sdof_apparent_mass(m, fn, zeta, x));
  FrontalMode b = fit_frontal_mode(f, am, m);
  EXPECT_NEAR(b.natural_frequency, fn, 1e-12);
  EXPECT_NEAR(b.damping_ratio, zeta, 1e-12);
}

TEST(FrontalMode, IssueEighteensReadingByHand) {
  // T = M / m = 1.35 at -32 deg, 1 Hz: T w^2 / (T - 1) = p + i q w with p = 50.21 s^-2,
  // q w = 53.05 s^-2: f_n = sqrt(p) / 2 pi = 1.1278 Hz, zeta = q / (2 sqrt p) = 0.5953.
  const FrontalMode r = fit_frontal_mode({1.0}, {std::polar(1.35 * 80, -32 * M_PI / 180)}, 80);
  ASSERT_TRUE(r.fitted);
  EXPECT_NEAR(r.natural_frequency, 1.12779, 1e-5);
  EXPECT_NEAR(r.damping_ratio, 0.59531, 1e-5);
}

TEST(FrontalMode, RigidBodyOrNoDataIsNotFitted) {
  EXPECT_FALSE(fit_frontal_mode({1.0}, {70.0}, 70).fitted);  // T = 1: moves with the platform
  EXPECT_FALSE(fit_frontal_mode({}, {}, 70).fitted);
  EXPECT_FALSE(fit_frontal_mode({1.0}, {70.0}, 0).fitted);
}

}  // namespace
}  // namespace vibwalk::measures
