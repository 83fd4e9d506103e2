#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "test_models.hpp"
#include "vibwalk/sim/channels.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

TEST(Channels, NamesUnitsAndValuesAgree) {
  const Model m = test::knee();
  const StateChannels ch(m);
  std::set<std::string> names;
  for (const Channel& c : ch.channels()) {
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate " << c.name;
    EXPECT_FALSE(c.unit.empty()) << c.name;
  }
  auto index = [&](const std::string& n) {
    for (size_t i = 0; i < ch.size(); ++i)
      if (ch.channels()[i].name == n) return static_cast<int>(i);
    return -1;
  };
  ASSERT_GE(index("joint.knee.flex.angle"), 0);
  EXPECT_EQ(ch.channels()[static_cast<size_t>(index("joint.knee.flex.angle"))].unit, "deg");
  EXPECT_EQ(ch.channels()[static_cast<size_t>(index("joint.knee.flex.torque.limit"))].unit, "N m");
  EXPECT_EQ(ch.channels()[static_cast<size_t>(index("seg.shank.acc.z"))].unit, "m/s^2");
  for (const char* n : {"com.x", "com.vz", "platform.z", "platform.vz", "platform.az", "grf.L.y",
                        "grf.R.x", "cop.L.x", "cop.R.z", "seg.thigh.pos.y", "time"})
    EXPECT_GE(index(n), 0) << n;

  SimulationOptions o;
  o.root_held = true;
  o.build_platform = false;
  o.initial_angles = zero_angles(m);
  o.initial_angles[0][0] = 0.5;
  Simulation sim(m, o);
  ASSERT_TRUE(sim.run_until(0.1));
  std::vector<double> row;
  ch.fill(sim.state(), row);
  ASSERT_EQ(row.size(), ch.size());
  EXPECT_DOUBLE_EQ(row[static_cast<size_t>(index("joint.knee.flex.angle"))],
                   sim.state().joints[0][0].angle * 180 / M_PI);
  EXPECT_DOUBLE_EQ(row[static_cast<size_t>(index("seg.shank.pos.x"))],
                   sim.state().segments[1].pose.p_W.x());
  EXPECT_DOUBLE_EQ(row[static_cast<size_t>(index("time"))], sim.time());
}
