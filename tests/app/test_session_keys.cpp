// Every kind of key (model, muscle, controller, initial pose, excitation, platform) works
// the same from a scenario's <set>, from --set and from the window, because all three go
// through setup::compile. Also the window's former gaps: <set> of initial.* and
// excitation.* keys, activation_integrator, guard bounds, motion="none" and schedules.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_files.hpp"
#include "session.hpp"
#include "vibwalk/setup/run_setup.hpp"

namespace vibwalk::app {
namespace {

struct Kind {
  const char* name;
  const char* key;
  const char* value;
  std::function<void(const setup::RunSetup&)> check;
};

const Model& m_of(const setup::RunSetup& r) {
  return *r.model;
}

std::vector<Kind> kinds() {
  return {
      {"model", "subject.mass", "60",
       [](const setup::RunSetup& r) { EXPECT_NEAR(m_of(r).total_mass(), 60, 1e-9); }},
      {"muscle", "muscle.VAS_L.f_max", "5000",
       [](const setup::RunSetup& r) {
         EXPECT_EQ(m_of(r).muscles[size_t(m_of(r).muscle_index("VAS_L"))].f_max_ref, 5000);
       }},
      {"controller", "controller.kind.knee.kp", "123",
       [](const setup::RunSetup& r) { EXPECT_EQ(r.pd.kind_gains.at("knee").kp, 123); }},
      {"initial pose", "initial.knee_l.flex", "10",
       [](const setup::RunSetup& r) {
         const int k = m_of(r).joint_index("knee_l");
         EXPECT_NEAR(r.options.initial_angles[size_t(k)][0], 10 * M_PI / 180, 1e-15);
       }},
      {"excitation", "excitation.VAS_L", "0.4",
       [](const setup::RunSetup& r) {
         EXPECT_EQ(r.schedules[size_t(m_of(r).muscle_index("VAS_L"))].at_time(0.3), 0.4);
       }},
      {"platform", "platform.amplitude", "0.004",
       [](const setup::RunSetup& r) {
         EXPECT_NEAR(r.options.platform_motion.at(0.125).z, 0.004 * std::sin(2 * M_PI * 2 * 0.125),
                     1e-15);
       }},
  };
}

std::string scenario(const std::string& dir, const std::string& sets) {
  return test::write_file(
      dir + "/s.xml",
      test::scenario_xml("duration=\"1\"",
                         "  <controller kind=\"pd_posture\"/>\n"
                         "  <platform motion=\"sine\" amplitude=\"0.001\" frequency=\"2\"/>\n" +
                             sets));
}

TEST(EveryKindOfKey, WorksFromTheFileFromSetAndFromTheWindow) {
  for (const Kind& k : kinds()) {
    SCOPED_TRACE(k.name);
    const std::string dir = test::temp_dir(std::string("kind_") + k.name);
    // 1. a scenario's <set>
    const std::string with_set =
        scenario(dir, std::string("  <set key=\"") + k.key + "\" value=\"" + k.value + "\"/>\n");
    Diagnostics d;
    auto a = setup::compile(setup::SetupRequest{with_set, {}, {}}, d);
    ASSERT_TRUE(a) << d.format();
    k.check(*a);
    // 2. --set
    const std::string plain = scenario(dir + "/..", "");
    auto b = setup::compile(setup::SetupRequest{plain, {{k.key, k.value, "--set"}}, {}}, d);
    ASSERT_TRUE(b) << d.format();
    k.check(*b);
    // 3. the window, on the file with the <set> and on the plain file
    Session s;
    ASSERT_TRUE(s.open(with_set)) << s.errors();
    k.check(s.run_setup());
    Session w;
    ASSERT_TRUE(w.open(plain)) << w.errors();
    ASSERT_TRUE(w.set_key(k.key, k.value)) << w.errors();
    k.check(w.run_setup());
    EXPECT_EQ(w.simulation().time(), 0.0);
  }
}

TEST(EveryKindOfKey, TheWindowRefusesABadValueWithTheSetMessageAndKeepsRunning) {
  const std::string dir = test::temp_dir("kind_bad");
  Session s;
  ASSERT_TRUE(s.open(scenario(dir, ""))) << s.errors();
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(s.step_once());
  EXPECT_FALSE(s.set_key("excitation.VAS_L", "1.5"));
  EXPECT_EQ(s.errors(), "window: error: key 'excitation.VAS_L': must be in [0, 1], got 1.5");
  EXPECT_NEAR(s.simulation().time(), 0.01, 1e-12);  // what ran goes on
  EXPECT_FALSE(s.set_key("platform.amplitud", "0.01"));
  EXPECT_EQ(s.errors(),
            "window: error: unknown key 'platform.amplitud' (did you mean 'platform.amplitude'?)");
}

TEST(TheWindow, RunsWhatTheScenarioSaysNotItsOwnDefaults) {
  const std::string dir = test::temp_dir("window_scenario");
  const std::string path = test::write_file(
      dir + "/s.xml", test::scenario_xml("duration=\"1\" activation_integrator=\"forward_euler\"",
                                         "  <root mode=\"held\" segment=\"sacrum\"/>\n"
                                         "  <excitations default=\"0\">\n"
                                         "    <excitation muscle=\"SOL_L\" kind=\"step\" "
                                         "before=\"0.1\" after=\"0.7\" at=\"0.05\"/>\n"
                                         "  </excitations>\n"
                                         "  <platform motion=\"none\"/>\n"
                                         "  <guard max_speed=\"7\"/>\n"));
  Session s;
  ASSERT_TRUE(s.open(path)) << s.errors();
  EXPECT_EQ(s.model().constants.integrator, ActivationIntegrator::forward_euler);
  EXPECT_EQ(s.simulation().options().guard.max_speed, 7);
  EXPECT_FALSE(s.simulation().options().build_platform);
  const int sol = s.model().muscle_index("SOL_L");
  for (int i = 0; i < 40; ++i) ASSERT_TRUE(s.step_once());
  EXPECT_EQ(s.muscles().excitation(sol), 0.1);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(s.step_once());
  EXPECT_EQ(s.muscles().excitation(sol), 0.7);  // the step schedule plays in the window
  // A slider moved by the user overrides the schedule from the next substep.
  s.excitations().set_link(false);
  s.excitations().set("SOL_L", 0.25);
  ASSERT_TRUE(s.step_once());
  EXPECT_EQ(s.muscles().excitation(sol), 0.25);
}

TEST(TheWindow, APlatformChangeAppliesFromNowUnlessARestartIsAsked) {
  const std::string dir = test::temp_dir("window_platform");
  Session s;
  ASSERT_TRUE(s.open(scenario(dir, ""))) << s.errors();
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(s.step_once());
  s.platform().amplitude_mm = 3;
  ASSERT_TRUE(s.apply_platform());
  EXPECT_NEAR(s.simulation().time(), 0.1, 1e-12);  // no restart
  ASSERT_TRUE(s.step_once());
  EXPECT_NEAR(s.simulation().state().platform.z, 0.003 * std::sin(2 * M_PI * 2 * 0.101), 1e-12);
  s.platform().amplitude_mm = 2;
  ASSERT_TRUE(s.apply_platform(true));
  EXPECT_EQ(s.simulation().time(), 0.0);  // restart asked
  EXPECT_EQ(s.run_setup().scenario.platform.sine.amplitude, 0.002);
}

}  // namespace
}  // namespace vibwalk::app
