#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "test_models.hpp"
#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/sim/channels.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

namespace {

std::string run(const Model& m, double duration = 0.5) {
  SimulationOptions o;
  o.platform_motion = PlatformMotion::sines({{0.02, 1.5, 0}, {0.005, 4.0, 30}});
  Simulation sim(m, o);
  const StateChannels ch(m);
  std::string out;
  std::vector<double> row;
  char buf[40];
  while (sim.time() < duration) {
    EXPECT_TRUE(sim.step());
    ch.fill(sim.state(), row);
    for (double v : row) {
      std::snprintf(buf, sizeof buf, "%.17g,", v);
      out += buf;
    }
    out += '\n';
  }
  return out;
}

}  // namespace

TEST(Determinism, TwoRunsGiveByteIdenticalRows) {
  const Model m = test::foot_block();
  const std::string a = run(m), b = run(m);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b);
}

TEST(Determinism, ResetRepeatsTheRun) {
  const Model m = test::foot_block();
  SimulationOptions o;
  o.platform_motion = PlatformMotion::sine(0.02, 1.5, 0);
  Simulation sim(m, o);
  ASSERT_TRUE(sim.run_until(0.3));
  const Eigen::Vector3d p = sim.state().segments[0].pose.p_W;
  sim.reset();
  EXPECT_EQ(sim.time(), 0.0);
  ASSERT_TRUE(sim.run_until(0.3));
  EXPECT_EQ(sim.state().segments[0].pose.p_W, p);
}

TEST(Determinism, FullModelRunsAreByteIdentical) {
  Diagnostics diag;
  const auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  const std::string a = run(*m, 0.3), b = run(*m, 0.3);
  EXPECT_TRUE(a == b);
}
