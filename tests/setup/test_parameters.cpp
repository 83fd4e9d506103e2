// --set: every documented key reaches the resolved model or scenario; precedence
// model < scenario < --set; unknown keys name the nearest key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario_files.hpp"
#include "vibwalk/setup/parameters.hpp"
#include "vibwalk/setup/run_setup.hpp"

using namespace vibwalk;
using namespace vibwalk::setup;

namespace {

std::string write_scenario(const std::string& name, const std::string& simulation,
                           const std::string& body) {
  const std::string dir = test::temp_dir(name);
  return test::write_file(dir + "/s.xml", test::scenario_xml(simulation, body));
}

SetupRequest request(const std::string& scenario, const std::vector<std::string>& sets) {
  SetupRequest req;
  req.path = scenario;
  for (const std::string& a : sets) {
    std::string problem;
    const auto o = parse_assignment(a, &problem);
    if (!o) throw std::runtime_error(problem);
    req.overrides.push_back(*o);
  }
  return req;
}

/// Compiles the scenario with the given --set list; fails the test on errors.
RunSetup prepare(const std::string& scenario, const std::vector<std::string>& sets) {
  Diagnostics d;
  auto run = compile(request(scenario, sets), d);
  if (!run) throw std::runtime_error(d.format());
  return *run;
}

std::string prepare_error(const std::string& scenario, const std::vector<std::string>& sets) {
  for (const std::string& a : sets) {  // vibwalk-run's own check of the argument
    std::string problem;
    if (!parse_assignment(a, &problem)) return "--set: error: " + problem + "\n";
  }
  Diagnostics d;
  auto run = compile(request(scenario, sets), d);
  EXPECT_FALSE(run);
  return test::errors_only(d.format());
}

const Muscle& muscle_of(const Model& m, const char* name) {
  return m.muscles[static_cast<size_t>(m.muscle_index(name))];
}
const Joint& joint(const Model& m, const char* name) {
  return m.joints[static_cast<size_t>(m.joint_index(name))];
}

}  // namespace

TEST(Parameters, DocumentedScenarioKeysReachTheRun) {
  const std::string s = write_scenario("keys", "duration=\"1\"", "");
  const RunSetup r = prepare(
      s,
      {"solver=velocity_integration", "duration=0.25", "substep=0.0005", "platform.amplitude=0.003",
       "platform.frequency=4.5", "platform.phase=30", "activation.integrator=forward_euler",
       "root=held", "record.rate=500", "record.channels=com.* VAS_L.force", "record.exclude=com.vx",
       "initial.knee_l.flex=12", "excitation.VAS_L=0.3", "guard.max_speed=7",
       "guard.max_angular_speed=70", "guard.max_limit_excess=3", "controller=pd_posture"});
  EXPECT_EQ(*r.scenario.solver, SolverKind::velocity_integration);
  EXPECT_EQ(*r.muscle_options.solver, SolverKind::velocity_integration);
  EXPECT_EQ(r.scenario.duration, 0.25);
  EXPECT_EQ(r.substep, 0.0005);
  EXPECT_EQ(r.options.substep, 0.0005);
  EXPECT_EQ(r.total_steps, 500);
  EXPECT_EQ(r.record_every, 4);
  EXPECT_EQ(r.model->constants.integrator, ActivationIntegrator::forward_euler);
  EXPECT_TRUE(r.options.root_held);
  EXPECT_EQ(r.scenario.record.channels, (std::vector<std::string>{"com.*", "VAS_L.force"}));
  EXPECT_EQ(r.scenario.record.exclude, (std::vector<std::string>{"com.vx"}));
  EXPECT_EQ(r.options.guard.max_speed, 7);
  EXPECT_EQ(r.scenario.controller, "pd_posture");
  EXPECT_EQ(r.options.guard.max_angular_speed, 70);
  EXPECT_EQ(r.options.guard.max_limit_excess_deg, 3);
  // The platform motion itself, analytically: z = A sin(2 pi f t + phase).
  const double t = 0.1;
  EXPECT_NEAR(r.options.platform_motion.at(t).z, 0.003 * std::sin(2 * M_PI * 4.5 * t + M_PI / 6),
              1e-15);
  const int knee = r.model->joint_index("knee_l");
  EXPECT_NEAR(r.options.initial_angles[static_cast<size_t>(knee)][0], 12 * M_PI / 180, 1e-15);
  const int vas = r.model->muscle_index("VAS_L");
  EXPECT_EQ(r.muscle_options.initial_activations[static_cast<size_t>(vas)], 0.3);
  EXPECT_EQ(r.scenario.muscle_schedules[static_cast<size_t>(vas)].at_time(0.7), 0.3);
}

TEST(Parameters, SolverPathKeysReachTheSimulationOptions) {
  // The speed changes' keys (docs/performance.md): on by default, each one off on its own,
  // and a word that is not a boolean refused with the key's name.
  const std::string s = write_scenario("solverkeys", "duration=\"1\"", "");
  const std::vector<std::string> keys = {"row_space", "factored_contacts", "factored_limits",
                                         "factored_dynamics"};
  auto flags = [](const RunSetup& r) {
    return std::vector<bool>{r.options.row_space, r.options.factored_contacts,
                             r.options.factored_limits, r.options.factored_dynamics};
  };
  EXPECT_EQ(flags(prepare(s, {})), std::vector<bool>(keys.size(), true));
  for (size_t k = 0; k < keys.size(); ++k) {
    std::vector<bool> expected(keys.size(), true);
    expected[k] = false;
    EXPECT_EQ(flags(prepare(s, {"simulation." + keys[k] + "=false"})), expected) << keys[k];
  }
  EXPECT_EQ(prepare_error(s, {"simulation.row_space=maybe"}),
            "--set: error: key 'simulation.row_space': must be true or false, got 'maybe'\n");
  EXPECT_EQ(prepare_error(s, {"simulation.factored_dynamics=on"}),
            "--set: error: key 'simulation.factored_dynamics': must be true or false, got 'on'\n");
}

TEST(Parameters, ModelKeysReachTheResolvedModel) {
  const std::string s = write_scenario("modelkeys", "duration=\"1\"", "");
  const RunSetup base = prepare(s, {});
  const RunSetup r = prepare(s, {"subject.height=1.9",
                                 "subject.mass=80",
                                 "muscle.VAS_L.f_max=7000",
                                 "muscle.VAS_L.l_opt=0.1",
                                 "muscle.VAS_L.v_max=10",
                                 "muscle.VAS_L.l_slack=0.25",
                                 "muscle.SOL_R.solver=velocity_integration",
                                 "joint.knee_l.stiffness=123",
                                 "joint.knee_l.damping=4.5",
                                 "joint.knee_l.flex.hi=170",
                                 "joint.knee_l.flex.rest=5",
                                 "constants.fl_exponent=4",
                                 "constants.tau_act=0.02",
                                 "constants.a_min=0.02",
                                 "segment.thigh_l.length=0.45",
                                 "platform.friction=0.8",
                                 "simulation.gravity=9.8",
                                 "scale.mass=1.1",
                                 "platform.contact_stiffness=2e6",
                                 "platform.contact_damping=4000",
                                 "muscle.VAS_L.path=joint_angle",
                                 "root.segment=spine"});
  const Model& m = *r.model;
  EXPECT_EQ(m.subject.height, 1.9);
  EXPECT_EQ(m.subject.mass, 80);
  EXPECT_EQ(m.subject.scale_mass, 1.1);
  // Resolved: F_max scales with (M / reference_mass)^(2/3), lengths with the height ratio.
  const double kf = std::pow(80 * 1.1 / base.model->subject.reference_mass, 2.0 / 3.0);
  const double kl = 1.9 / base.model->subject.reference_height;
  EXPECT_NEAR(muscle_of(m, "VAS_L").f_max, 7000 * kf, 1e-9);
  EXPECT_NEAR(muscle_of(m, "VAS_L").l_opt, 0.1 * kl, 1e-12);
  EXPECT_NEAR(muscle_of(m, "VAS_L").l_slack, 0.25 * kl, 1e-12);
  EXPECT_EQ(muscle_of(m, "VAS_L").v_max, 10);
  EXPECT_EQ(muscle_of(m, "SOL_R").solver, SolverKind::velocity_integration);
  EXPECT_EQ(joint(m, "knee_l").stiffness, 123);
  EXPECT_EQ(joint(m, "knee_l").damping, 4.5);
  EXPECT_EQ(joint(m, "knee_l").coords[0].hi_deg, 170);
  EXPECT_EQ(joint(m, "knee_l").coords[0].rest_deg, 5);
  EXPECT_EQ(m.constants.fl_exponent, 4);
  EXPECT_EQ(m.constants.tau_act, 0.02);
  EXPECT_EQ(m.constants.a_min, 0.02);
  EXPECT_NEAR(m.segments[static_cast<size_t>(m.segment_index("thigh_l"))].length, 0.45 * kl, 1e-12);
  EXPECT_EQ(m.platform.friction, 0.8);
  EXPECT_EQ(m.simulation.gravity, 9.8);
  EXPECT_NEAR(m.total_mass(), 80 * 1.1, 1e-9);
  EXPECT_EQ(m.platform.contact_stiffness, 2e6);
  EXPECT_EQ(m.platform.contact_damping, 4000);
  EXPECT_EQ(muscle_of(m, "VAS_L").path_kind, PathKind::joint_angle);
  EXPECT_TRUE(r.options.root_held);
  EXPECT_EQ(r.options.held_segment, m.segment_index("spine"));
  // The summary's resolved parameters hold the new values.
  auto value_of = [&](const std::string& key) {
    for (const auto& [k, v] : r.parameters)
      if (k == key) return v;
    return std::string("<none>");
  };
  EXPECT_EQ(value_of("muscle.VAS_L.f_max"), "7000");
  EXPECT_EQ(value_of("subject.height"), "1.9");
}

TEST(Parameters, EveryKeyAcceptsItsOwnValue) {
  const std::string s = write_scenario("roundtrip", "duration=\"1\"", "");
  RunSetup run = prepare(s, {});
  Model model = *run.model;
  ParameterTable table(model, run.scenario);
  EXPECT_GT(table.all().size(), 500u);
  for (const auto& p : table.all()) {
    const std::string v = p.get();
    if (p.key.rfind("excitation.", 0) == 0) continue;  // checked above (constants only)
    EXPECT_EQ(table.set(p.key, v), "") << p.key << " = " << v;
    EXPECT_EQ(p.get(), v) << p.key;
  }
}

TEST(Parameters, PrecedenceModelScenarioCommandLine) {
  // The model file: knee_l damping 0.5. The scenario sets 7; --set sets 9.
  const std::string s = write_scenario(
      "precedence", "duration=\"1\" substep=\"0.002\" solver=\"velocity_integration\"",
      "  <set key=\"joint.knee_l.damping\" value=\"7\"/>\n"
      "  <set key=\"joint.*.stiffness\" value=\"11\"/>\n");
  const RunSetup model_only = prepare(write_scenario("precedence0", "duration=\"1\"", ""), {});
  EXPECT_EQ(joint(*model_only.model, "knee_l").damping, 0.5);
  EXPECT_EQ(model_only.substep, 0.001);
  EXPECT_FALSE(model_only.scenario.solver);
  const RunSetup scen = prepare(s, {});
  EXPECT_EQ(joint(*scen.model, "knee_l").damping, 7);
  EXPECT_EQ(joint(*scen.model, "hip_r").stiffness, 11);
  EXPECT_EQ(scen.substep, 0.002);
  EXPECT_EQ(*scen.muscle_options.solver, SolverKind::velocity_integration);
  const RunSetup cli =
      prepare(s, {"joint.knee_l.damping=9", "substep=0.0005", "solver=newton_raphson"});
  EXPECT_EQ(joint(*cli.model, "knee_l").damping, 9);
  EXPECT_EQ(joint(*cli.model, "hip_r").stiffness, 11);
  EXPECT_EQ(cli.substep, 0.0005);
  EXPECT_EQ(*cli.muscle_options.solver, SolverKind::newton_raphson);
}

TEST(Parameters, BadKeysAndValues) {
  const std::string s = write_scenario("badkeys", "duration=\"1\"",
                                       "  <platform motion=\"sines\">\n"
                                       "    <sine amplitude=\"0.01\" frequency=\"1\"/>\n"
                                       "  </platform>\n");
  EXPECT_EQ(prepare_error(s, {"platform.amplitud=0.01"}),
            "--set: error: unknown key 'platform.amplitud' (did you mean 'platform.amplitude'?)\n");
  EXPECT_EQ(
      prepare_error(s, {"muscle.VAS_X.f_max=1"}),
      "--set: error: unknown key 'muscle.VAS_X.f_max' (did you mean 'muscle.VAS_L.f_max'?)\n");
  EXPECT_EQ(prepare_error(s, {"joint.*.stifness=1"}),
            "--set: error: key 'joint.*.stifness' matches no key\n");
  EXPECT_EQ(prepare_error(s, {"duration"}), "--set: error: expected key=value, got 'duration'\n");
  EXPECT_EQ(prepare_error(s, {"duration=-1"}),
            "--set: error: key 'duration': must be > 0, got -1\n");
  EXPECT_EQ(prepare_error(s, {"substep=abc"}),
            "--set: error: key 'substep': not a number: 'abc'\n");
  EXPECT_EQ(prepare_error(s, {"solver=rk4"}),
            "--set: error: key 'solver': must be newton_raphson or velocity_integration, got "
            "'rk4'\n");
  EXPECT_EQ(prepare_error(s, {"activation.integrator=implicit"}),
            "--set: error: key 'activation.integrator': must be exact or forward_euler, got "
            "'implicit'\n");
  EXPECT_EQ(prepare_error(s, {"excitation.VAS_L=2"}),
            "--set: error: key 'excitation.VAS_L': must be in [0, 1], got 2\n");
  EXPECT_EQ(prepare_error(s, {"platform.amplitude=0.01"}),
            "--set: error: key 'platform.amplitude': applies to <platform motion=\"sine\"> or "
            "\"still\", this scenario's motion is sines\n");
  EXPECT_EQ(prepare_error(s, {"joint.knee_l.locked=maybe"}),
            "--set: error: key 'joint.knee_l.locked': must be true or false, got 'maybe'\n");
  // A model the overrides made that the model's own checks refuse: blamed on the
  // overrides, not on a line of the model file.
  EXPECT_EQ(prepare_error(s, {"joint.knee_l.flex.lo=200"}),
            "--set: error: the model after the overrides: joint 'knee_l': limit 'flex' has lo "
            "200 > hi 180\n");
  // Scenario <set> problems carry the scenario line.
  const std::string s2 = write_scenario("badset", "duration=\"1\"",
                                        "  <set key=\"joint.knee_l.stiffnes\" value=\"1\"/>\n");
  EXPECT_EQ(prepare_error(s2, {}),
            s2 + ":4: error: <set>: unknown key 'joint.knee_l.stiffnes' (did you mean "
                 "'joint.knee_l.stiffness'?)\n");
}

TEST(Parameters, MissingModelFileNamesTheScenarioLine) {
  const std::string dir = test::temp_dir("nomodel");
  const std::string s = test::write_file(
      dir + "/s.xml",
      "<vibwalk_scenario>\n  <model file=\"nope.xml\"/>\n  <simulation duration=\"1\"/>\n"
      "</vibwalk_scenario>\n");
  EXPECT_EQ(prepare_error(s, {}),
            s + ":2: error: cannot open the model file '" +
                std::filesystem::path(dir + "/nope.xml").lexically_normal().string() +
                "': No such file or directory\n");
  // A device is refused before it is read, with the reason (issue 20).
  const std::string z = test::write_file(
      dir + "/z.xml",
      "<vibwalk_scenario>\n  <model file=\"/dev/zero\"/>\n  <simulation duration=\"1\"/>\n"
      "</vibwalk_scenario>\n");
  EXPECT_EQ(prepare_error(z, {}),
            z + ":2: error: cannot open the model file '/dev/zero': the model file is a "
                "device, not a regular file\n");
}
