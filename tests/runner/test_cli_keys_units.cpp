// vibwalk-run --list-keys (filter, inactive keys, a model file), --set KEY VALUE,
// --csv-units, the STO's name line and the no-ffmpeg warning of --video (issue 19).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli_fixture.hpp"
#include "scenario_files.hpp"

namespace {

using vibwalk::test::CliResult;
using vibwalk::test::run_cli;

std::string shipped(const std::string& name) {
  return std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/" + name;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

const char* kFew = "  <record rate=\"100\" channels=\"com.* VAS_L.activation\"/>\n";

}  // namespace

TEST(ListKeys, AFilterListsOnlyItsKeys) {
  const CliResult r = run_cli("--list-keys " + shipped("default.xml") + " 'platform.*'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_FALSE(lines.empty());
  for (const std::string& l : lines) EXPECT_EQ(l.rfind("platform.", 0), 0u) << l;
  EXPECT_NE(r.out.find("platform.amplitude = 0.005 [m]\n"), std::string::npos) << r.out;
  // A plain word lists its family.
  const CliResult w = run_cli("--list-keys " + shipped("default.xml") + " platform");
  EXPECT_EQ(w.out, r.out);
}

TEST(ListKeys, ReflexKeysAreInactiveUnderPdPosture) {
  const CliResult r = run_cli("--list-keys " + shipped("default.xml") + " 'controller.*'");
  ASSERT_EQ(r.code, 0) << r.err;
  int reflex = 0;
  for (const std::string& l : lines_of(r.out)) {
    const bool inactive = l.find("  (inactive: controller is pd_posture)") != std::string::npos;
    if (l.rfind("controller.reflex.", 0) == 0) {
      ++reflex;
      EXPECT_TRUE(inactive) << l;
    } else {
      EXPECT_FALSE(inactive) << l;
    }
  }
  EXPECT_GT(reflex, 0);
  // Under the reflex controller the reflex keys count.
  const CliResult x =
      run_cli("--list-keys " + shipped("standing_reflex.xml") + " 'controller.reflex.*'");
  ASSERT_EQ(x.code, 0) << x.err;
  EXPECT_EQ(x.out.find("inactive"), std::string::npos);
}

TEST(ListKeys, WorksOnAModelFile) {
  const std::string model = std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml";
  const CliResult r = run_cli("--list-keys " + model + " subject.height");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "subject.height = 1.741 [m]\n");
  // No controller: its gains do nothing.
  const CliResult c = run_cli("--list-keys " + model + " controller.kp_scale");
  EXPECT_EQ(c.out, "controller.kp_scale = 1 [-]  (inactive: no controller)\n");
}

TEST(ListKeys, APatternThatMatchesNothing) {
  CliResult r = run_cli("--list-keys " + shipped("default.xml") + " 'nothing.*'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(vibwalk::test::errors_only(r.err),
            "vibwalk-run: error: --list-keys: 'nothing.*' matches no key\n");
  r = run_cli("--list-keys " + shipped("default.xml") + " platform.amplitud");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(vibwalk::test::errors_only(r.err),
            "vibwalk-run: error: --list-keys: 'platform.amplitud' matches no key (did you mean "
            "'platform.amplitude'?)\n");
}

TEST(SetArgument, ASpaceInsteadOfEqualsSaysWhatIsExpected) {
  const CliResult r =
      run_cli(shipped("default.xml") + " --out /tmp/never --set platform.amplitude 0.01");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "vibwalk-run: error: --set expects KEY=VALUE, got 'platform.amplitude' '0.01': write "
            "--set platform.amplitude=0.01\n(vibwalk-run --help for usage)\n");
  EXPECT_FALSE(std::filesystem::exists("/tmp/never/channels.csv"));
}

TEST(CsvUnits, DefaultHeaderRowAndBadValue) {
  const std::string s = vibwalk::test::cli_scenario("units", "duration=\"0.02\"", kFew);
  const std::string dir = vibwalk::test::temp_dir("units_out");
  ASSERT_EQ(run_cli(s + " --out " + dir + "/none").code, 0);
  ASSERT_EQ(run_cli(s + " --out " + dir + "/header --csv-units header").code, 0);
  ASSERT_EQ(run_cli(s + " --out " + dir + "/row --csv-units row").code, 0);
  const auto none = lines_of(vibwalk::test::slurp(dir + "/none/channels.csv"));
  const auto header = lines_of(vibwalk::test::slurp(dir + "/header/channels.csv"));
  const auto row = lines_of(vibwalk::test::slurp(dir + "/row/channels.csv"));
  ASSERT_EQ(none.size(), 4u);  // names, t = 0, 0.01, 0.02 (rows at 100 Hz)
  EXPECT_EQ(none[0], "time,VAS_L.activation,com.x,com.y,com.z,com.vx,com.vy,com.vz");
  EXPECT_EQ(header[0],
            "time [s],VAS_L.activation [-],com.x [m],com.y [m],com.z [m],com.vx [m/s],com.vy "
            "[m/s],com.vz [m/s]");
  EXPECT_EQ(row[0], none[0]);
  EXPECT_EQ(row[1], "s,-,m,m,m,m/s,m/s,m/s");
  // The numbers are the same whatever the header.
  EXPECT_EQ(std::vector<std::string>(header.begin() + 1, header.end()),
            std::vector<std::string>(none.begin() + 1, none.end()));
  EXPECT_EQ(std::vector<std::string>(row.begin() + 2, row.end()),
            std::vector<std::string>(none.begin() + 1, none.end()));
  // channels.sto never carries units; its name line is the scenario's name (t).
  EXPECT_EQ(vibwalk::test::slurp(dir + "/header/channels.sto"),
            vibwalk::test::slurp(dir + "/none/channels.sto"));
  EXPECT_EQ(lines_of(vibwalk::test::slurp(dir + "/none/channels.sto"))[0], "t");
  const CliResult bad = run_cli(s + " --out " + dir + "/bad --csv-units yes");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err,
            "vibwalk-run: error: --csv-units must be header, row or none, got 'yes'\n"
            "(vibwalk-run --help for usage)\n");
}

TEST(Video, NoFfmpegIsAWarningOnStderr) {
  const std::string s = vibwalk::test::cli_scenario("noffmpeg", "duration=\"0.02\"", kFew);
  const std::string dir = vibwalk::test::temp_dir("noffmpeg_out");
  // A PATH without ffmpeg (the shell finds the program by its full path).
  const CliResult r = run_cli(s + " --out " + dir + " --video 100", "PATH=/nonexistent ");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("vibwalk-run: warning: video: 3 frames; ffmpeg not found on PATH: video "
                       "skipped, frames are in " +
                       dir + "/frames\n"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/frames/frame_000000.png"));
}
