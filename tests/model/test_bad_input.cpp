// Every class of bad model input gives its exact message and line number.
#include <gtest/gtest.h>

#include <string>

#include "vibwalk/model/describe.hpp"
#include "vibwalk/model/loader.hpp"

namespace vibwalk {
namespace {

// A small valid model; each test edits one line of it. Line numbers are 1-based.
const char* kValid[] = {
    R"(<?xml version="1.0"?>)",                // 1
    R"(<vibwalk_model name="mini">)",          // 2
    R"(  <subject height="1.8" mass="80"/>)",  // 3
    R"(  <segments default_radius="0.05">)",   // 4
    R"(    <segment name="pelvis" length="0.2" mass_fraction="0.5" gyration="0.3 0.3 0.3" axis="+y"/>)",  // 5
    R"(    <segment name="thigh" length="0.4" mass_fraction="0.5" com="0.4" gyration="0.3 0.15 0.3"/>)",  // 6
    R"(  </segments>)",  // 7
    R"(  <joints>)",     // 8
    R"(    <joint name="hip" type="double_hinge" parent="pelvis" child="thigh" position="0 -0.1 0">)",  // 9
    R"(      <limits flex="-40 120" abd="-30 5"/>)",                                  // 10
    R"(    </joint>)",                                                                // 11
    R"(  </joints>)",                                                                 // 12
    R"(  <muscles>)",                                                                 // 13
    R"(    <muscle name="HFL" f_max="2000" l_opt="0.11" v_max="12" l_slack="0.1">)",  // 14
    R"(      <path kind="points">)",                                                  // 15
    R"(        <origin segment="pelvis" at="0.05 0 0"/>)",                            // 16
    R"(        <insertion segment="thigh" at="0.03 0.1 0"/>)",                        // 17
    R"(      </path>)",                                                               // 18
    R"(    </muscle>)",                                                               // 19
    R"(  </muscles>)",                                                                // 20
    R"(</vibwalk_model>)",                                                            // 21
};

std::string model_with(int line, const std::string& replacement) {
  std::string out;
  int n = 1;
  for (const char* l : kValid) {
    out += (n == line ? replacement : std::string(l)) + "\n";
    ++n;
  }
  return out;
}

std::string load_messages(const std::string& xml, bool* ok = nullptr) {
  Diagnostics diag;
  const auto m = load_model_from_string(xml, "m.xml", diag);
  if (ok) *ok = m.has_value();
  return diag.format();
}

TEST(BadInput, TheValidModelLoadsWithoutMessages) {
  bool ok = false;
  EXPECT_EQ(load_messages(model_with(0, "")), "");
  load_messages(model_with(0, ""), &ok);
  EXPECT_TRUE(ok);
}

TEST(BadInput, MalformedXml) {
  bool ok = true;
  const auto msg = load_messages(model_with(6, R"(    <segment name="thigh" length="0.4")"), &ok);
  EXPECT_FALSE(ok);
  EXPECT_EQ(msg.rfind("m.xml:6: error: malformed XML: ", 0), 0u) << msg;
}

TEST(BadInput, UnknownElementAndAttributeWarnWithNearestName) {
  bool ok = false;
  const auto msg = load_messages(
      model_with(
          6,
          R"(    <segment name="thigh" lenght="0.4" length="0.4" mass_fraction="0.5" gyration="0.3 0.15 0.3"/><segmnt/>)"),
      &ok);
  EXPECT_TRUE(ok);  // warnings only
  EXPECT_EQ(msg,
            "m.xml:6: warning: unknown element <segmnt> in <segments> (did you mean <segment>?)\n"
            "m.xml:6: warning: unknown attribute 'lenght' of <segment> (did you mean 'length'?)\n");
}

TEST(BadInput, MissingRequiredValue) {
  EXPECT_EQ(load_messages(model_with(
                6, R"(    <segment name="thigh" mass_fraction="0.5" gyration="0.3 0.15 0.3"/>)")),
            "m.xml:6: error: <segment> is missing required attribute 'length'\n");
}

TEST(BadInput, NotANumber) {
  EXPECT_EQ(
      load_messages(model_with(
          6,
          R"(    <segment name="thigh" length="long" mass_fraction="0.5" gyration="0.3 0.15 0.3"/>)")),
      "m.xml:6: error: attribute 'length' of <segment> is not a number: 'long'\n");
}

TEST(BadInput, NanAndInf) {
  EXPECT_EQ(
      load_messages(model_with(
          6,
          R"(    <segment name="thigh" length="nan" mass_fraction="0.5" gyration="0.3 0.15 0.3"/>)")),
      "m.xml:6: error: attribute 'length' of <segment> must be a finite number, got 'nan'\n");
  EXPECT_EQ(load_messages(model_with(3, R"(  <subject height="inf" mass="80"/>)")),
            "m.xml:3: error: attribute 'height' of <subject> must be a finite number, got 'inf'\n");
}

TEST(BadInput, OutOfRange) {
  EXPECT_EQ(load_messages(model_with(3, R"(  <subject height="1.8" mass="-80"/>)")),
            "m.xml:3: error: key 'subject.mass': must be > 0, got -80\n");
  EXPECT_EQ(
      load_messages(model_with(
          6,
          R"(    <segment name="thigh" length="0" mass_fraction="0.5" gyration="0.3 0.15 0.3"/>)")),
      "m.xml:6: error: segment 'thigh': length must be > 0, got 0\n");
  EXPECT_EQ(
      load_messages(model_with(
          14, R"(    <muscle name="HFL" f_max="2000" l_opt="-0.11" v_max="12" l_slack="0.1">)")),
      "m.xml:14: error: muscle 'HFL': l_opt must be > 0, got -0.11\n");
  EXPECT_EQ(load_messages(model_with(10, R"(      <limits flex="120 -40" abd="-30 5"/>)")),
            "m.xml:9: error: joint 'hip': limit 'flex' has lo 120 > hi -40\n");
  EXPECT_EQ(
      load_messages(model_with(
          6,
          R"(    <segment name="thigh" length="0.4" mass_fraction="0.5" com="1.4" gyration="0.3 0.15 0.3"/>)")),
      "m.xml:6: error: segment 'thigh': com must be in [0, 1], got 1.4\n");
}

TEST(BadInput, UnknownSegment) {
  EXPECT_EQ(
      load_messages(model_with(
          9,
          R"(    <joint name="hip" type="double_hinge" parent="pelvis" child="thih" position="0 -0.1 0">)")),
      "m.xml:9: error: joint 'hip': unknown segment 'thih' (did you mean 'thigh'?)\n");
  EXPECT_EQ(
      load_messages(model_with(17, R"(        <insertion segment="shank" at="0.03 0.1 0"/>)")),
      "m.xml:17: error: muscle 'HFL': unknown segment 'shank'\n");
}

TEST(BadInput, JointGraphNotOneTree) {
  // Both segments parentless.
  EXPECT_EQ(
      load_messages(model_with(
          9,
          R"(    <joint name="hip" type="double_hinge" parent="pelvis" child="pelvis" position="0 -0.1 0">)")),
      "m.xml:9: error: joint 'hip': parent and child are the same segment 'pelvis'\n");
  std::string two_roots = model_with(
      6,
      R"(    <segment name="thigh" length="0.4" mass_fraction="0.25" com="0.4" gyration="0.3 0.15 0.3"/>
    <segment name="arm" length="0.3" mass_fraction="0.25" gyration="0.3 0.15 0.3"/>)");
  EXPECT_EQ(load_messages(two_roots),
            "m.xml:7: error: the joints do not form one tree: 2 segments have no parent joint "
            "('pelvis', 'arm')\n");
  std::string cycle = model_with(11, R"(    </joint>
    <joint name="back" type="hinge" parent="thigh" child="pelvis"/>)");
  EXPECT_EQ(load_messages(cycle),
            "m.xml:12: error: the joints form a cycle: no segment is the root\n");
}

TEST(BadInput, MassFractionsNotSummingToOneWarn) {
  bool ok = false;
  const auto msg = load_messages(
      model_with(
          6,
          R"(    <segment name="thigh" length="0.4" mass_fraction="0.4" com="0.4" gyration="0.3 0.15 0.3"/>)"),
      &ok);
  EXPECT_TRUE(ok);
  EXPECT_EQ(msg, "m.xml:5: warning: segment mass fractions sum to 0.9, not 1 (more than 1% off)\n");
}

TEST(BadInput, AllProblemsOfAFileAtOnce) {
  std::string xml = model_with(3, R"(  <subject height="abc" mass="80"/>)");
  xml = xml.replace(xml.find("l_opt=\"0.11\""), 12, "l_opt=\"0\"");
  const auto msg = load_messages(xml);
  EXPECT_EQ(msg,
            "m.xml:3: error: attribute 'height' of <subject> is not a number: 'abc'\n"
            "m.xml:14: error: muscle 'HFL': l_opt must be > 0, got 0\n");
}

TEST(BadInput, WrongRootAndMissingFile) {
  EXPECT_EQ(load_messages("<model/>\n"),
            "m.xml:1: error: root element is <model>, expected <vibwalk_model>\n");
  Diagnostics diag;
  EXPECT_FALSE(load_model("/nonexistent/vibwalk.xml", diag));
  EXPECT_EQ(diag.format(),
            "/nonexistent/vibwalk.xml: error: cannot open the model file: No such file or "
            "directory\n");
}

TEST(BadInput, BadEnumsAndAxes) {
  EXPECT_EQ(
      load_messages(model_with(
          9,
          R"(    <joint name="hip" type="saddle" parent="pelvis" child="thigh" position="0 -0.1 0">)")),
      "m.xml:9: error: joint 'hip': type must be hinge, double_hinge, ball or fixed, got 'saddle'\n"
      "m.xml:10: warning: unknown attribute 'flex' of <limits>\n"
      "m.xml:10: warning: unknown attribute 'abd' of <limits>\n");
  EXPECT_EQ(
      load_messages(model_with(
          9,
          R"(    <joint name="hip" type="double_hinge" parent="pelvis" child="thigh" axes="+z" position="0 -0.1 0">)")),
      "m.xml:9: error: joint 'hip': a double_hinge joint needs 2 axes, got 1 ('+z')\n");
  EXPECT_EQ(
      load_messages(model_with(15, R"(      <path kind="spline">)")),
      "m.xml:15: error: muscle 'HFL': path kind must be points or joint_angle, got 'spline'\n");
}

TEST(BadInput, ActivePathMustExistAndKindsAreUnique) {
  EXPECT_EQ(
      load_messages(model_with(
          14,
          R"(    <muscle name="HFL" f_max="2000" l_opt="0.11" v_max="12" l_slack="0.1" path="joint_angle">)")),
      "m.xml:14: error: muscle 'HFL': path=\"joint_angle\" but it has no <path "
      "kind=\"joint_angle\">\n");
  EXPECT_EQ(
      load_messages(model_with(
          14,
          R"(    <muscle name="HFL" f_max="2000" l_opt="0.11" v_max="12" l_slack="0.1" path="wire">)")),
      "m.xml:14: error: muscle 'HFL': path must be points or joint_angle, got 'wire'\n");
  EXPECT_EQ(load_messages(model_with(18, R"(      </path>
      <path kind="points"><origin segment="pelvis" at="0 0 0"/><insertion segment="thigh" at="0 0 0"/></path>)")),
            "m.xml:19: error: muscle 'HFL' has more than one <path kind=\"points\">\n");
}

TEST(BadInput, BothPathKindsLoadAndTheAttributeChoosesOne) {
  const std::string both = model_with(18, R"(      </path>
      <path kind="joint_angle"><joint name="hip" r="0.1" phi_ref="180" sign="1" offset="180" direction="-1"/></path>)");
  Diagnostics diag;
  auto m = load_model_from_string(both, "m.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  EXPECT_EQ(m->muscles[0].path_kind, PathKind::points);  // the first <path>
  EXPECT_EQ(m->muscles[0].crossed.size(), 1u);
  std::string chosen = both;
  chosen.replace(chosen.find("l_slack=\"0.1\">"), 14, "l_slack=\"0.1\" path=\"joint_angle\">");
  m = load_model_from_string(chosen, "m.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  EXPECT_EQ(m->muscles[0].path_kind, PathKind::joint_angle);
  EXPECT_EQ(m->muscles[0].points.size(), 2u);
  // And the writer keeps both paths and the choice.
  const auto again = load_model_from_string(model_to_xml(*m), "saved.xml", diag);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->muscles[0].path_kind, PathKind::joint_angle);
  EXPECT_EQ(model_to_xml(*again), model_to_xml(*m));
}

TEST(BadInput, InvalidUtf8IsRefusedAtLoadAndStillDescribes) {
  // Found by the fuzzer: describe_json threw on a segment name that is not UTF-8. Such
  // text is now refused at load, with its line (issue 20).
  const std::string xml = model_with(6,
                                     "    <segment name=\"th\xffigh\" length=\"0.4\" "
                                     "mass_fraction=\"0.5\" gyration=\"0.3 0.15 0.3\"/>");
  Diagnostics diag;
  EXPECT_FALSE(load_model_from_string(xml, "m.xml", diag).has_value());
  EXPECT_EQ(diag.format(), "m.xml:6: error: the file is not valid UTF-8 (byte 0xff)\n");
  // A model built in code with such a name still describes (U+FFFD in its place).
  Diagnostics diag2;
  auto m2 = load_model_from_string(model_with(0, ""), "m.xml", diag2);
  ASSERT_TRUE(m2);
  m2->name = "mini\xfe";
  std::string json;
  EXPECT_NO_THROW(json = describe_json(*m2));
  EXPECT_NE(json.find("\"model\": \"mini\xef\xbf\xbd\""), std::string::npos);
}

}  // namespace
}  // namespace vibwalk
