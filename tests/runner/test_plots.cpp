// DIR/plots.png: the gnuplot page of a run's key channels (issue 19, docs/cli.md "Plots").
#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_fixture.hpp"
#include "scenario_files.hpp"
#include "vibwalk/runner/plots.hpp"

namespace {

using vibwalk::runner::CsvUnits;
using vibwalk::runner::plot_data;
using vibwalk::runner::plot_script;
using vibwalk::runner::PlotRequest;
using vibwalk::test::CliResult;
using vibwalk::test::run_cli;

bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

std::string default_scenario() {
  return std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/default.xml";
}

}  // namespace

TEST(PlotScript, LeavesOutPanelsWhoseChannelsWereNotRecorded) {
  PlotRequest r;
  r.channels = {{"time", "s"}, {"com.x", "m"}, {"com.y", "m"}, {"com.z", "m"}};
  const std::string s = plot_script(r);
  EXPECT_TRUE(contains(s, "set multiplot layout 1,2")) << s;
  EXPECT_TRUE(contains(s, "mediolateral (Z)")) << s;
  EXPECT_TRUE(contains(s, "column('com.z')*1000")) << s;  // m shown as mm
  EXPECT_TRUE(contains(s, "set ylabel '[mm]'")) << s;
  EXPECT_FALSE(contains(s, "ground reaction")) << s;
  EXPECT_FALSE(contains(s, "activation")) << s;
  r.channels = {{"com.x", "m"}};  // no time: nothing to draw
  EXPECT_EQ(plot_script(r), "");
}

TEST(PlotScript, MuscleTracesHaveAColourPerTypeAndDashedRight) {
  PlotRequest r;
  r.channels = {{"time", "s"}, {"SOL_L.activation", "-"}, {"SOL_R.activation", "-"}};
  const std::string s = plot_script(r, "time,SOL_L.activation,SOL_R.activation\n0,0.05,0.05\n");
  EXPECT_TRUE(
      contains(s, "$data << EOD\ntime,SOL_L.activation,SOL_R.activation\n0,0.05,0.05\nEOD\n"))
      << s;
  EXPECT_TRUE(contains(s,
                       "column('SOL_L.activation')) with lines lw 1.5 dt 1 lc rgb '#1f77b4' "
                       "title 'SOL'"))
      << s;
  EXPECT_TRUE(contains(s,
                       "column('SOL_R.activation')) with lines lw 1.5 dt 2 lc rgb '#1f77b4' "
                       "notitle"))
      << s;
}

TEST(PlotData, TakesThePlottedColumnsWhateverTheHeader) {
  PlotRequest r;
  r.channels = {{"time", "s"}, {"joint.knee_l.flex.angle", "deg"}, {"com.z", "m"}};
  std::string error;
  const std::string want = "time,com.z\n0,0.1\n0.01,0.2\n";
  EXPECT_EQ(plot_data(r, "time,joint.knee_l.flex.angle,com.z\n0,5,0.1\n0.01,6,0.2\n", &error),
            want);
  r.csv_units = CsvUnits::header;
  EXPECT_EQ(plot_data(r, "time [s],joint.knee_l.flex.angle [deg],com.z [m]\n0,5,0.1\n0.01,6,0.2\n",
                      &error),
            want);
  r.csv_units = CsvUnits::row;
  EXPECT_EQ(
      plot_data(r, "time,joint.knee_l.flex.angle,com.z\ns,deg,m\n0,5,0.1\n0.01,6,0.2\n", &error),
      want);
  EXPECT_EQ(plot_data(r, "time,joint.knee_l.flex.angle,com.z\ns,deg,m\n0,5\n", &error), "");
  EXPECT_EQ(error, "channels.csv:3: expected 3 columns, found 2");
}

TEST(PlotData, LongRunsAreThinnedToAtMost4000RowsKeepingTheLast) {
  PlotRequest r;
  r.channels = {{"time", "s"}, {"com.z", "m"}};
  std::string csv = "time,com.z\n";
  for (int i = 0; i < 10001; ++i) csv += std::to_string(i) + ",0\n";
  std::string error;
  const std::string data = plot_data(r, csv, &error);
  const auto lines = std::count(data.begin(), data.end(), '\n');
  EXPECT_EQ(lines, 1 + 3334 + 1);  // header, every 3rd row of 10001, and the last one
  EXPECT_NE(data.find("\n9999,0\n10000,0\n"), std::string::npos);
}

TEST(Plots, TheDefaultScenarioDrawsAPageThatIsNotBlank) {
  const std::string dir = vibwalk::test::temp_dir("plots_default");
  const CliResult r = run_cli(default_scenario() + " --out " + dir + " --set duration=0.5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(contains(r.err, "warning: plots")) << r.err;
  ASSERT_TRUE(std::filesystem::exists(dir + "/plots.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/plots.gp"));
  int w = 0, h = 0, n = 0;
  unsigned char* p = stbi_load((dir + "/plots.png").c_str(), &w, &h, &n, 3);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(w, 1600);
  EXPECT_EQ(h, 1200);
  long ink = 0, blue = 0;
  std::set<int> colours;
  for (long i = 0; i < long(w) * h; ++i) {
    const unsigned char* c = p + 3 * i;
    if (c[0] < 200 || c[1] < 200 || c[2] < 200) ++ink;
    // tab10's first colour (#1f77b4), the first trace of every panel.
    if (std::abs(c[0] - 0x1f) < 12 && std::abs(c[1] - 0x77) < 12 && std::abs(c[2] - 0xb4) < 12)
      ++blue;
    colours.insert(c[0] << 16 | c[1] << 8 | c[2]);
  }
  stbi_image_free(p);
  // Not blank: axes, text and traces cover a few percent of the page, in many colours.
  EXPECT_GT(double(ink) / (double(w) * h), 0.02);
  EXPECT_GT(blue, 500);  // 1760 seen for this 0.5 s run
  EXPECT_GT(colours.size(), 20u);
  const auto j = nlohmann::json::parse(vibwalk::test::slurp(dir + "/summary.json"));
  EXPECT_EQ(j["outputs"]["plots"], "plots.png");
}

TEST(Plots, SvgOrNone) {
  const std::string dir = vibwalk::test::temp_dir("plots_svg");
  CliResult r =
      run_cli(default_scenario() + " --out " + dir + "/svg --set duration=0.1 --plots svg");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(vibwalk::test::slurp(dir + "/svg/plots.svg"), "<svg"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/svg/plots.png"));
  r = run_cli(default_scenario() + " --out " + dir + "/none --set duration=0.1 --plots none");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"plots.png", "plots.svg", "plots.gp"})
    EXPECT_FALSE(std::filesystem::exists(dir + "/none/" + f)) << f;
  r = run_cli(default_scenario() + " --out " + dir + "/bad --plots pdf");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "vibwalk-run: error: --plots must be png, svg or none, got 'pdf'\n"
            "(vibwalk-run --help for usage)\n");
}

TEST(Plots, AMissingGnuplotIsAWarning) {
  const std::string dir = vibwalk::test::temp_dir("plots_nognuplot");
  const CliResult r =
      run_cli(default_scenario() + " --out " + dir + " --set duration=0.1", "PATH=/nonexistent ");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.err,
                       "vibwalk-run: warning: plots: gnuplot not found on PATH: plots.png not "
                       "drawn (scripts/setup.sh installs gnuplot-nox; the script is plots.gp)\n"))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/plots.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/plots.gp"));
}
