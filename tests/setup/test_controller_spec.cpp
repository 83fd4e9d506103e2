// The scenario's <controller>: every gain it names reaches the controller's parameters,
// --set reaches the same fields, and each bad input has its exact message and line.
#include <gtest/gtest.h>

#include "default_model.hpp"
#include "scenario_files.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/setup/parameters.hpp"
#include "vibwalk/setup/scenario.hpp"

using namespace vibwalk;
using namespace vibwalk::setup;
using vibwalk::test::scenario_xml;

namespace {

const char* kSim = "duration=\"1\"";

using test::default_model;

std::optional<Scenario> parse(const std::string& body, Diagnostics& d, bool resolve = true) {
  auto s = load_scenario_from_string(scenario_xml(kSim, body), "s.xml", d);
  if (s && resolve) resolve_against_model(*s, default_model(), d);
  return s;
}

std::string value_of(const ParameterTable& t, const char* key) {
  const Parameter* p = t.find(key);
  return p ? p->get() : std::string("missing");
}

std::string problems(const std::string& body) {
  Diagnostics d;
  parse(body, d);
  return test::errors_only(d.format());
}

}  // namespace

TEST(ControllerSpec, WithoutGainsTheDefaultsApply) {
  Diagnostics d;
  auto s = parse("  <controller kind=\"pd_posture\"/>\n", d);
  ASSERT_TRUE(s) << d.format();
  const PdPostureParams p = controller_pd_params(s->control, s->initial_deg);
  const PdPostureParams def = pd_default_params();
  EXPECT_EQ(p.kind_gains.size(), def.kind_gains.size());
  for (const auto& [k, g] : def.kind_gains) {
    EXPECT_EQ(p.kind_gains.at(k).kp, g.kp) << k;
    EXPECT_EQ(p.kind_gains.at(k).kd, g.kd) << k;
  }
  EXPECT_EQ(p.coord_gains.at("hip_l.abd").kd, 200);
  EXPECT_EQ(p.balance.kp_x, 2000);
  EXPECT_EQ(p.law, PdLaw::implicit_damping);
  EXPECT_LT(p.muscle_tone, 0);  // the scenario's excitations drive the muscles
  EXPECT_EQ(s->control.mobility, MobilitySource::model);
}

TEST(ControllerSpec, EveryElementReachesTheParameters) {
  Diagnostics d;
  auto s = parse(
      "  <controller kind=\"pd_posture\" law=\"explicit_pd\" mobility=\"simulation\" "
      "kp_scale=\"0.5\" kd_scale=\"2\">\n"
      "    <gain kind=\"knee\" kp=\"1000\" kd=\"20\"/>\n"
      "    <gain joint=\"hip_r\" kp=\"800\" kd=\"16\"/>\n"
      "    <gain coordinate=\"ankle_l.abd\" kp=\"4000\" kd=\"8\"/>\n"
      "    <target coordinate=\"knee_l.flex\" deg=\"5\"/>\n"
      "    <balance kp_x=\"100\" kd_x=\"10\" kp_z=\"50\" kd_z=\"5\"/>\n"
      "  </controller>\n"
      "  <initial_pose>\n"
      "    <angle coordinate=\"knee_l.flex\" deg=\"12\"/>\n"
      "    <angle coordinate=\"knee_r.flex\" deg=\"7\"/>\n"
      "  </initial_pose>\n",
      d);
  ASSERT_TRUE(s) << d.format();
  EXPECT_EQ(s->control.mobility, MobilitySource::simulation);
  ASSERT_EQ(s->control.gains.size(), 3u);
  EXPECT_EQ(s->control.gains[1].scope, GainScope::joint);
  EXPECT_EQ(s->control.gains[1].line, 6);
  const PdPostureParams p = controller_pd_params(s->control, s->initial_deg);
  EXPECT_EQ(p.law, PdLaw::explicit_pd);
  EXPECT_EQ(p.kind_gains.at("knee").kp, 500);  // scaled by kp_scale
  EXPECT_EQ(p.kind_gains.at("knee").kd, 40);   // scaled by kd_scale
  EXPECT_EQ(p.joint_gains.at("hip_r").kp, 400);
  EXPECT_EQ(p.coord_gains.at("ankle_l.abd").kd, 16);
  EXPECT_EQ(p.kind_gains.at("lumbar").kp, 750);  // a default, scaled too
  EXPECT_EQ(p.balance.kp_x, 50);
  EXPECT_EQ(p.balance.kd_x, 20);
  EXPECT_EQ(p.balance.kp_z, 25);
  EXPECT_EQ(p.balance.kd_z, 10);
  EXPECT_EQ(p.targets_deg.at("knee_l.flex"), 5);  // the <target> wins over the initial pose
  EXPECT_EQ(p.targets_deg.at("knee_r.flex"), 7);  // the initial pose is the target
}

TEST(ControllerSpec, BadInputMessages) {
  const std::pair<std::string, std::string> cases[] = {
      {"  <controller kind=\"pd_posture\" law=\"pid\"/>\n",
       "s.xml:4: error: attribute 'law' of <controller> must be explicit_pd, implicit_damping, "
       "implicit_pd, exact_damping or limited_damping, got 'pid'\n"},
      {"  <controller kind=\"pd_posture\" gain_scaling=\"height\"/>\n",
       "s.xml:4: error: attribute 'gain_scaling' of <controller> must be subject or none, got "
       "'height'\n"},
      {"  <controller kind=\"pd_posture\" mobility=\"bullet\"/>\n",
       "s.xml:4: error: attribute 'mobility' of <controller> must be model or simulation, got "
       "'bullet'\n"},
      {"  <controller kind=\"pd_posture\" kp_scale=\"-1\"/>\n",
       "s.xml:4: error: key 'controller.kp_scale': must be >= 0, got -1\n"},
      {"  <controller kind=\"pd_posture\">\n    <gain kind=\"hip\" joint=\"hip_l\" kp=\"1\" "
       "kd=\"1\"/>\n  </controller>\n",
       "s.xml:5: error: <gain> needs exactly one of 'kind', 'joint' or 'coordinate', got 2\n"},
      {"  <controller kind=\"pd_posture\">\n    <gain kp=\"1\" kd=\"1\"/>\n  </controller>\n",
       "s.xml:5: error: <gain> needs exactly one of 'kind', 'joint' or 'coordinate', got 0\n"},
      {"  <controller kind=\"pd_posture\">\n    <gain kind=\"hip\" kp=\"1\"/>\n  </controller>\n",
       "s.xml:5: error: <gain> is missing required attribute 'kd'\n"},
      {"  <controller kind=\"pd_posture\">\n    <gain kind=\"hip\" kp=\"-3\" kd=\"1\"/>\n  "
       "</controller>\n",
       "s.xml:5: error: key 'controller.kind.hip.kp': must be >= 0, got -3\n"},
      {"  <controller kind=\"pd_posture\">\n    <balance kd_z=\"-0.5\"/>\n  </controller>\n",
       "s.xml:5: error: key 'controller.balance.kd_z': must be >= 0, got -0.5\n"},
      {"  <controller kind=\"pd_posture\">\n    <gain kind=\"hips\" kp=\"1\" kd=\"1\"/>\n  "
       "</controller>\n",
       "s.xml:5: error: <gain>: unknown joint kind 'hips' (did you mean 'hip'?)\n"},
      {"  <controller kind=\"pd_posture\">\n    <gain joint=\"knee_x\" kp=\"1\" kd=\"1\"/>\n  "
       "</controller>\n",
       "s.xml:5: error: <gain>: unknown joint 'knee_x' (did you mean 'knee_l'?)\n"},
      {"  <controller kind=\"pd_posture\">\n    <gain coordinate=\"knee_l.abd\" kp=\"1\" "
       "kd=\"1\"/>\n  </controller>\n",
       "s.xml:5: error: <gain>: unknown unlocked joint coordinate 'knee_l.abd' (did you mean "
       "'ankle_l.abd'?)\n"},
      {"  <controller kind=\"pd_posture\">\n    <target coordinate=\"hip_l.flexx\" deg=\"1\"/>\n  "
       "</controller>\n",
       "s.xml:5: error: <target>: 'hip_l.flexx' is not an unlocked joint coordinate (did you mean "
       "'hip_l.flex'?)\n"},
  };
  for (const auto& [body, want] : cases) EXPECT_EQ(problems(body), want) << body;
}

TEST(ControllerSpec, SetKeysShowTheActingGainAndWriteTheirLevel) {
  Model m = default_model();
  Diagnostics d;
  auto s = parse("  <controller kind=\"pd_posture\"/>\n", d);
  ASSERT_TRUE(s) << d.format();
  ParameterTable t(m, *s);
  auto value = [&t](const char* key) { return value_of(t, key); };
  // A coordinate key shows the gain that acts there: the kind's, or its own entry.
  EXPECT_EQ(value("controller.coordinate.hip_l.flex.kp"), "1500");
  EXPECT_EQ(value("controller.coordinate.hip_l.abd.kd"), "200");
  EXPECT_EQ(t.set("controller.kind.hip.kp", "2000"), "");
  EXPECT_EQ(value("controller.coordinate.hip_l.flex.kp"), "2000");
  EXPECT_EQ(value("controller.joint.hip_r.kp"), "2000");
  // Setting a joint's kp keeps the acting kd.
  EXPECT_EQ(t.set("controller.joint.knee_l.kp", "900"), "");
  EXPECT_EQ(s->control.pd.joint_gains.at("knee_l").kp, 900);
  EXPECT_EQ(s->control.pd.joint_gains.at("knee_l").kd, 30);
  EXPECT_EQ(t.set("controller.kind.*.kd", "0"), "");  // a glob over every kind
  EXPECT_EQ(s->control.pd.kind_gains.at("ankle").kd, 0);
  EXPECT_EQ(t.set("controller.kp_scale", "0.25"), "");
  EXPECT_EQ(s->control.kp_scale, 0.25);
  EXPECT_EQ(t.set("controller.balance.kd_z", "150"), "");
  EXPECT_EQ(s->control.pd.balance.kd_z, 150);
  EXPECT_EQ(t.set("controller.law", "implicit_pd"), "");
  EXPECT_EQ(s->control.pd.law, PdLaw::implicit_pd);
  EXPECT_EQ(t.set("controller.mobility", "simulation"), "");
  EXPECT_EQ(s->control.mobility, MobilitySource::simulation);
  // Bad values.
  EXPECT_EQ(t.set("controller.kind.knee.kd", "-1"),
            "key 'controller.kind.knee.kd': must be >= 0, got -1");
  EXPECT_EQ(t.set("controller.law", "pid"),
            "key 'controller.law': must be explicit_pd, implicit_damping, implicit_pd, "
            "exact_damping or limited_damping, got 'pid'");
  EXPECT_EQ(t.set("controller.gain_scaling", "x"),
            "key 'controller.gain_scaling': must be subject or none, got 'x'");
  EXPECT_EQ(t.set("controller.mobility", "x"),
            "key 'controller.mobility': must be model or simulation, got 'x'");
  EXPECT_EQ(t.set("controller.kind.hips.kp", "1"),
            "unknown key 'controller.kind.hips.kp' (did you mean 'controller.kind.hip.kp'?)");
}

TEST(ControllerSpec, ReflexValuesReachTheReflexParameters) {
  Diagnostics d;
  auto s = parse(
      "  <controller kind=\"reflex\" sol_ta_gain=\"0.5\" kp_scale=\"2\">\n"
      "    <reflex muscle=\"SOL\" force_gain=\"0.9\" delay=\"0.03\"/>\n"
      "    <reflex muscle=\"VAS\" length_gain=\"2\" length_offset=\"start\" "
      "velocity_gain=\"0.1\"/>\n"
      "    <lean segment=\"spine\" kp=\"3\" ref_deg=\"2\"/>\n"
      "    <com_balance kp=\"20\" inhibition=\"0.5\"/>\n"
      "    <frontal_balance kp=\"1\" kd=\"2.5\" delay=\"0.03\" had_share=\"0.25\"/>\n"
      "    <gain kind=\"lumbar\" kp=\"1000\" kd=\"20\"/>\n"
      "  </controller>\n"
      "  <initial_pose><angle coordinate=\"ankle_l.flex\" deg=\"4\"/></initial_pose>\n",
      d);
  ASSERT_TRUE(s) << d.format();
  EXPECT_EQ(s->controller, "reflex");
  const ReflexParams p = controller_reflex_params(s->control, default_model(), s->initial_deg);
  const ReflexParams def = reflex_default_params(false);
  EXPECT_EQ(p.sol_ta_gain, 0.5);
  EXPECT_EQ(p.muscles.at("SOL").force_gain, 0.9);
  EXPECT_EQ(p.muscles.at("SOL").delay, 0.03);
  EXPECT_EQ(p.muscles.at("SOL").prestim, def.muscles.at("SOL").prestim);  // kept
  EXPECT_EQ(p.muscles.at("VAS").length_gain, 2);
  EXPECT_TRUE(std::isnan(p.muscles.at("VAS").length_offset));  // "start"
  EXPECT_EQ(p.muscles.at("VAS").velocity_gain, 0.1);
  EXPECT_EQ(p.lean_segment, "spine");
  EXPECT_EQ(p.lean_kp, 3);
  EXPECT_EQ(p.lean_ref_deg, 2);
  EXPECT_EQ(p.lean_kd, def.lean_kd);
  EXPECT_EQ(p.balance_kp, 20);
  EXPECT_EQ(p.balance_inhibition, 0.5);
  EXPECT_EQ(p.frontal_kp, 1);
  EXPECT_EQ(p.frontal_kd, 2.5);
  EXPECT_EQ(p.frontal_delay, 0.03);
  EXPECT_EQ(p.frontal_had_share, 0.25);
  // The PD part: the scenario's gains (scaled), the reflex's exclude list, no sagittal
  // ankle balance, the initial pose as its targets and start pose.
  EXPECT_EQ(p.pd.kind_gains.at("lumbar").kp, 2000);
  EXPECT_EQ(p.pd.exclude, sagittal_leg_coordinates());
  EXPECT_FALSE(p.pd.balance.sagittal);
  EXPECT_EQ(p.pd.targets_deg.at("ankle_l.flex"), 4);
  EXPECT_EQ(p.start_pose_deg.at("ankle_l.flex"), 4);
}

TEST(ControllerSpec, ReflexBadInputMessages) {
  const std::pair<std::string, std::string> cases[] = {
      {"  <controller kind=\"reflex\">\n    <reflex muscle=\"SOL\" delay=\"-0.01\"/>\n  "
       "</controller>\n",
       "s.xml:5: error: key 'controller.reflex.SOL.delay': must be >= 0, got -0.01\n"},
      {"  <controller kind=\"reflex\">\n    <reflex muscle=\"SOL\" length_offset=\"long\"/>\n  "
       "</controller>\n",
       "s.xml:5: error: key 'controller.reflex.SOL.length_offset': not a number: 'long' "
       "(or 'start')\n"},
      {"  <controller kind=\"reflex\">\n    <reflex muscle=\"SOL\" force_gain=\"start\"/>\n  "
       "</controller>\n",
       "s.xml:5: error: key 'controller.reflex.SOL.force_gain': not a number: 'start'\n"},
      {"  <controller kind=\"reflex\">\n    <reflex muscle=\"SOLE\" prestim=\"0.1\"/>\n  "
       "</controller>\n",
       "s.xml:5: error: <reflex>: the model has no muscle of type 'SOLE' (did you mean "
       "'SOL'?)\n"},
      {"  <controller kind=\"reflex\">\n    <reflex prestim=\"0.1\"/>\n  </controller>\n",
       "s.xml:5: error: <reflex> is missing required attribute 'muscle'\n"},
      {"  <controller kind=\"reflex\">\n    <com_balance inhibition=\"2\"/>\n  </controller>\n",
       "s.xml:5: error: key 'controller.reflex.com_balance.inhibition': must be in [0, 1], got "
       "2\n"},
      {"  <controller kind=\"reflex\">\n    <frontal_balance had_share=\"1.5\"/>\n  "
       "</controller>\n",
       "s.xml:5: error: key 'controller.reflex.frontal_balance.had_share': must be in [0, 1], "
       "got 1.5\n"},
      {"  <controller kind=\"reflex\">\n    <frontal_balance delay=\"-1\"/>\n  "
       "</controller>\n",
       "s.xml:5: error: key 'controller.reflex.frontal_balance.delay': must be >= 0, got -1\n"},
      {"  <controller kind=\"reflex\">\n    <lean segment=\"sacrun\"/>\n  </controller>\n",
       "s.xml:5: error: <lean>: unknown segment 'sacrun' (did you mean 'sacrum'?)\n"},
  };
  for (const auto& [body, want] : cases) EXPECT_EQ(problems(body), want) << body;
  // Reflex values with another kind are ignored, with a warning.
  Diagnostics d;
  parse("  <controller kind=\"pd_posture\">\n    <lean kp=\"3\"/>\n  </controller>\n", d);
  EXPECT_NE(d.format().find("s.xml:4: warning: reflex values are only read with <controller "
                            "kind=\"reflex\">"),
            std::string::npos)
      << d.format();
}

TEST(ControllerSpec, ReflexSetKeys) {
  Model m = default_model();
  Diagnostics d;
  auto s = parse("  <controller kind=\"reflex\"/>\n", d);
  ASSERT_TRUE(s) << d.format();
  ParameterTable t(m, *s);
  auto value = [&t](const char* key) { return value_of(t, key); };
  EXPECT_EQ(value("controller.reflex.SOL.force_gain"), "0.6");  // the default
  EXPECT_EQ(value("controller.reflex.GLU.length_offset"), "start");
  EXPECT_EQ(value("controller.reflex.com_balance.kp"), "10");
  EXPECT_EQ(t.set("controller.reflex.SOL.force_gain", "1.2"), "");
  EXPECT_EQ(value("controller.reflex.SOL.force_gain"), "1.2");
  EXPECT_EQ(t.set("controller.reflex.*.delay", "0.03"), "");  // every muscle type's delay
  const ReflexParams p = controller_reflex_params(s->control, m, {});
  EXPECT_EQ(p.muscles.at("HFL").delay, 0.03);
  EXPECT_EQ(p.muscles.at("SOL").force_gain, 1.2);
  EXPECT_EQ(t.set("controller.reflex.lean.ref_deg", "start"), "");
  EXPECT_EQ(value("controller.reflex.frontal_balance.had_share"), "1");  // the default model's
  EXPECT_EQ(t.set("controller.reflex.frontal_balance.had_share", "2"),
            "key 'controller.reflex.frontal_balance.had_share': must be in [0, 1], got 2");
  EXPECT_EQ(t.set("controller.reflex.TA.velocity_gain", "-1"),
            "key 'controller.reflex.TA.velocity_gain': must be >= 0, got -1");
}
