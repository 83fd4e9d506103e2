// The platform.ramp key: from the scenario file and from --set, checked with the same words.
#include <gtest/gtest.h>

#include "scenario_files.hpp"
#include "vibwalk/setup/run_setup.hpp"

using namespace vibwalk;
using namespace vibwalk::setup;

namespace {

std::shared_ptr<const RunSetup> compile_with(const std::string& platform,
                                             const std::vector<Override>& sets,
                                             std::string* errors) {
  const std::string dir = test::temp_dir("ramp_key");
  SetupRequest req;
  req.path = test::write_file(dir + "/s.xml", test::scenario_xml("duration=\"0.1\"", platform));
  req.overrides = sets;
  Diagnostics d;
  auto r = compile(req, d);
  *errors = test::errors_only(d.format());
  return r;
}

}  // namespace

TEST(PlatformRampKey, FromTheFileAndFromSet) {
  std::string e;
  auto r = compile_with(
      "  <platform motion=\"sine\" amplitude=\"0.005\" frequency=\"2\" ramp=\"1.5\"/>\n", {}, &e);
  ASSERT_TRUE(r) << e;
  EXPECT_EQ(r->scenario.platform.ramp, 1.5);
  r = compile_with("  <platform motion=\"sine\" amplitude=\"0.005\" frequency=\"2\"/>\n",
                   {{"platform.ramp", "0.5", "--set"}}, &e);
  ASSERT_TRUE(r) << e;
  EXPECT_EQ(r->scenario.platform.ramp, 0.5);
  EXPECT_EQ(compile_with("", {}, &e)->scenario.platform.ramp, 0.0);  // default: none
}

TEST(PlatformRampKey, BadValuesHaveTheKeysMessage) {
  std::string e;
  EXPECT_FALSE(compile_with("", {{"platform.ramp", "-1", "--set"}}, &e));
  EXPECT_EQ(e, "--set: error: key 'platform.ramp': must be >= 0, got -1\n");
  EXPECT_FALSE(compile_with(
      "  <platform motion=\"sine\" amplitude=\"0.005\" frequency=\"2\" ramp=\"-2\"/>\n", {}, &e));
  EXPECT_NE(e.find(":4: error: key 'platform.ramp': must be >= 0, got -2\n"), std::string::npos)
      << e;
}
