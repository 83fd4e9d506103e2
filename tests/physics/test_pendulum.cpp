#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_models.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

namespace {

/// Mean period from the upward zero crossings of the hinge angle over `duration`.
double measured_period(double h, double duration) {
  const Model m = test::pendulum();
  SimulationOptions o;
  o.root_held = true;
  o.build_platform = false;
  o.substep = h;
  o.initial_angles = zero_angles(m);
  o.initial_angles[0][0] = 1.0 * M_PI / 180.0;
  Simulation sim(m, o);
  std::vector<double> crossings;
  double prev = sim.state().joints[0][0].angle, prev_t = 0;
  while (sim.time() < duration) {
    EXPECT_TRUE(sim.step());
    const double a = sim.state().joints[0][0].angle;
    if (prev < 0 && a >= 0)
      crossings.push_back(prev_t + (sim.time() - prev_t) * (-prev) / (a - prev));
    prev = a;
    prev_t = sim.time();
  }
  EXPECT_GE(crossings.size(), 3u);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

}  // namespace

TEST(Pendulum, SmallAnglePeriodMatchesThePhysicalPendulum) {
  const Model m = test::pendulum();
  const Segment& rod = m.segments[1];
  const double d = 0.5 * rod.length;
  const double I_pivot = rod.inertia.z() + rod.mass * d * d;
  const double expected = 2 * M_PI * std::sqrt(I_pivot / (rod.mass * 9.81 * d));
  const double T = measured_period(1e-3, 6.0);
  std::printf("pendulum: T = %.6f s, analytic %.6f s, ratio %.6f\n", T, expected, T / expected);
  EXPECT_NEAR(T / expected, 1.0, 0.005) << "T = " << T << " s, expected " << expected << " s";
}
