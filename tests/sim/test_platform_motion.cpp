#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "vibwalk/sim/platform_motion.hpp"

using namespace vibwalk;

TEST(PlatformMotion, SineIsAnalytic) {
  const PlatformMotion m = PlatformMotion::sine(0.02, 1.5, 30);
  const double w = 2 * M_PI * 1.5;
  for (double t : {0.0, 0.1, 0.37, 2.0}) {
    const PlatformState s = m.at(t);
    const double arg = w * t + M_PI / 6;
    EXPECT_DOUBLE_EQ(s.z, 0.02 * std::sin(arg));
    EXPECT_DOUBLE_EQ(s.vz, 0.02 * w * std::cos(arg));
    EXPECT_DOUBLE_EQ(s.az, -0.02 * w * w * std::sin(arg));
  }
}

TEST(PlatformMotion, SumOfSinesAndRoll) {
  PlatformMotion m = PlatformMotion::sines({{0.01, 1.0, 0}, {0.005, 3.0, 90}});
  m.with_roll({{2.0, 0.5, 0}});
  const double t = 0.3;
  const PlatformState s = m.at(t);
  EXPECT_NEAR(s.z, 0.01 * std::sin(2 * M_PI * t) + 0.005 * std::cos(6 * M_PI * t), 1e-15);
  EXPECT_NEAR(s.roll, 2.0 * M_PI / 180 * std::sin(M_PI * t), 1e-15);
  EXPECT_NEAR(s.roll_rate, 2.0 * M_PI / 180 * M_PI * std::cos(M_PI * t), 1e-14);
}

TEST(PlatformMotion, SeriesPassesThroughItsSamplesAndIsSmooth) {
  const PlatformMotion m = PlatformMotion::series({0, 0.1, 0.3, 0.4}, {0, 0.01, -0.01, 0.0});
  EXPECT_DOUBLE_EQ(m.at(0.1).z, 0.01);
  EXPECT_DOUBLE_EQ(m.at(0.3).z, -0.01);
  // velocity continuous across a knot, equal to the central difference there
  EXPECT_NEAR(m.at(0.1 - 1e-9).vz, m.at(0.1 + 1e-9).vz, 1e-6);
  EXPECT_NEAR(m.at(0.1).vz, (-0.01 - 0.0) / 0.3, 1e-9);
  // velocity is the derivative of the position
  const double t = 0.2, e = 1e-6;
  EXPECT_NEAR(m.at(t).vz, (m.at(t + e).z - m.at(t - e).z) / (2 * e), 1e-6);
  EXPECT_NEAR(m.at(t).az, (m.at(t + e).vz - m.at(t - e).vz) / (2 * e), 1e-4);
  // held outside the samples
  EXPECT_DOUBLE_EQ(m.at(-1).z, 0.0);
  EXPECT_DOUBLE_EQ(m.at(5).z, 0.0);
  EXPECT_DOUBLE_EQ(m.at(5).vz, 0.0);
}

TEST(PlatformMotion, CsvFileIsRead) {
  const std::string path = ::testing::TempDir() + "vibwalk_platform_ok.csv";
  {
    std::ofstream f(path);
    f << "time,z\n# comment\n0,0\n0.5,0.01\n\n1.0,0\n";
  }
  std::string err;
  const auto m = PlatformMotion::from_csv(path, &err);
  ASSERT_TRUE(m) << err;
  EXPECT_DOUBLE_EQ(m->at(0.5).z, 0.01);
  std::remove(path.c_str());
}

TEST(PlatformMotion, BadCsvGivesFileAndLine) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"time,z\n0,0\n0.1,abc\n", "m.csv:3: error: z is not a number: 'abc'"},
      {"0,0\n0.1,0.2,0.3\n", "m.csv:2: error: expected 2 columns (time,z), found 3"},
      {"0,0\n\n0.2,0\n0.1,0\n", "m.csv:4: error: time 0.1 is not after the previous row's time"},
      {"0,0\nx,1\n", "m.csv:2: error: time is not a number: 'x'"},
      {"0,0\n0.1,\n", "m.csv:2: error: z is not a number: ''"},
      {"time,z\n0,0\n", "m.csv: error: platform motion needs at least two rows of time,z"},
      {"0,nan\n", "m.csv:1: error: z is not a number: 'nan'"},
  };
  for (const Case& c : cases) {
    std::string err;
    EXPECT_FALSE(PlatformMotion::from_csv_text(c.text, "m.csv", &err)) << c.text;
    EXPECT_EQ(err, c.message);
  }
  std::string err;
  EXPECT_FALSE(PlatformMotion::from_csv("/nonexistent/p.csv", &err));
  EXPECT_EQ(err,
            "/nonexistent/p.csv: error: cannot open the platform motion file: No such file or "
            "directory");
}
