// vibwalk-run SCENARIO.xml --out DIR: exit codes, nothing written on bad input, one line
// at the end when not on a terminal, byte-identical channels.csv from two runs, SIGINT.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_fixture.hpp"
#include "scenario_files.hpp"

namespace {

using Result = vibwalk::test::CliResult;

Result run(const std::string& args) {
  return vibwalk::test::run_cli(args);
}

std::string scenario(const std::string& name, const std::string& simulation,
                     const std::string& body) {
  return vibwalk::test::cli_scenario(name, simulation, body);
}

const char* kFew = "  <record rate=\"200\" channels=\"com.* VAS_L.* grf.*\"/>\n";

}  // namespace

TEST(RunCli, FinishesWithOneLineAndThreeFiles) {
  const std::string s = scenario("cli_ok", "duration=\"0.02\"", kFew);
  const std::string out = vibwalk::test::temp_dir("cli_ok_out") + "/run";
  const Result r = run(s + " --out " + out + " --set platform.amplitude=0.001");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  // Not a terminal: one line at the end.
  const std::string last = r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1);
  EXPECT_EQ(last.rfind("vibwalk-run: finished: 0.020 s simulated in ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);  // no live progress line
  EXPECT_EQ(r.err.find("%"), std::string::npos);
  EXPECT_NE(r.err.find(", 20 steps, 5 rows -> " + out + "\n"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/channels.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/channels.sto"));
  const auto j = nlohmann::json::parse(vibwalk::test::slurp(out + "/summary.json"));
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["provenance"]["set"], nlohmann::json::array({"platform.amplitude=0.001"}));
}

TEST(RunCli, BadScenarioExitsTwoAndWritesNothing) {
  const std::string s = scenario("cli_bad", "duration=\"0.02\" solver=\"euler\"", kFew);
  const std::string out = vibwalk::test::temp_dir("cli_bad_out") + "/run";
  Result r = run(s + " --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(vibwalk::test::errors_only(r.err),
            s + ":3: error: attribute 'solver' of <simulation> must be newton_raphson or "
                "velocity_integration, got 'euler'\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  // An unknown --set key: exit 2, the nearest key named, nothing written.
  const std::string good = scenario("cli_bad2", "duration=\"0.02\"", kFew);
  r = run(good + " --out " + out + " --set platform.frequncy=3");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "--set: error: unknown key 'platform.frequncy' (did you mean 'platform.frequency'?)\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  // A bad model named by the scenario.
  const std::string dir = vibwalk::test::temp_dir("cli_badmodel");
  vibwalk::test::write_file(
      dir + "/m.xml", "<vibwalk_model>\n  <subject height=\"x\" mass=\"70\"/>\n</vibwalk_model>\n");
  vibwalk::test::write_file(dir + "/s.xml",
                            "<vibwalk_scenario>\n  <model file=\"m.xml\"/>\n  <simulation "
                            "duration=\"1\"/>\n</vibwalk_scenario>\n");
  r = run(dir + "/s.xml --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(
      r.err.find(dir + "/m.xml:2: error: attribute 'height' of <subject> is not a number: 'x'"),
      std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(RunCli, ArgumentErrors) {
  const std::string s = scenario("cli_args", "duration=\"0.02\"", kFew);
  Result r = run(s);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "vibwalk-run: error: a run needs --out DIR\n(vibwalk-run --help for usage)\n");
  r = run(s + " --out /tmp/x --frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(
      r.err,
      "vibwalk-run: error: unknown argument '--frobnicate'\n(vibwalk-run --help for usage)\n");
  r = run(s + " --out /tmp/x --snapshot soon");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "vibwalk-run: error: --snapshot needs a time [s], got 'soon'\n(vibwalk-run "
            "--help for usage)\n");
  r = run("/nonexistent/s.xml --out /tmp/x");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(
      vibwalk::test::errors_only(r.err),
      "/nonexistent/s.xml: error: cannot open the scenario file: No such file or directory\n");
}

TEST(RunCli, GuardExitsThreeAndStopAfterExits130) {
  const std::string s = scenario("cli_guard", "duration=\"1\"", kFew);
  const std::string out = vibwalk::test::temp_dir("cli_guard_out");
  Result r = run(s + " --out " + out + "/g --set guard.max_speed=1e-4");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("vibwalk-run: diverged: "), std::string::npos) << r.err;
  auto j = nlohmann::json::parse(vibwalk::test::slurp(out + "/g/summary.json"));
  EXPECT_EQ(j["complete"], false);
  EXPECT_TRUE(std::filesystem::exists(out + "/g/channels.csv"));
  EXPECT_FALSE(std::filesystem::exists(out + "/g/channels.csv.part"));
  r = run(s + " --out " + out + "/i --stop-after 0.01");
  EXPECT_EQ(r.code, 130) << r.err;
  j = nlohmann::json::parse(vibwalk::test::slurp(out + "/i/summary.json"));
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["end"], "interrupted");
  EXPECT_EQ(j["rows"], 3);
}

TEST(RunCli, TwoRunsGiveByteIdenticalCsv) {
  const std::string s =
      scenario("cli_det", "duration=\"0.05\"",
               "  <platform motion=\"sine\" amplitude=\"0.004\" frequency=\"4\"/>\n"
               "  <excitations default=\"0.1\"/>\n  <record rate=\"1000\"/>\n");
  const std::string out = vibwalk::test::temp_dir("cli_det_out");
  ASSERT_EQ(run(s + " --out " + out + "/a").code, 0);
  ASSERT_EQ(run(s + " --out " + out + "/b").code, 0);
  const std::string a = vibwalk::test::slurp(out + "/a/channels.csv");
  EXPECT_GT(a.size(), 100000u);  // every channel
  EXPECT_EQ(a, vibwalk::test::slurp(out + "/b/channels.csv"));
  EXPECT_EQ(a.find("nan"), std::string::npos);
}

TEST(RunCli, SigintStopsTheRunAndKeepsItsFiles) {
  const std::string s = scenario("cli_sigint", "duration=\"600\"", kFew);
  const std::string out = vibwalk::test::temp_dir("cli_sigint_out") + "/run";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string err = ::testing::TempDir() + "/sigint_" + std::to_string(getpid()) + ".err";
    freopen(err.c_str(), "w", stderr);
    execl(VIBWALK_RUN, VIBWALK_RUN, s.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the run streams its first rows, then interrupt it.
  for (int i = 0; i < 300 && !std::filesystem::exists(out + "/channels.csv.part"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(std::filesystem::exists(out + "/channels.csv.part"));
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(std::filesystem::exists(out + "/channels.csv.part"));
  const auto j = nlohmann::json::parse(vibwalk::test::slurp(out + "/summary.json"));
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["end"], "interrupted");
  const vibwalk::test::Table csv = vibwalk::test::read_csv(out + "/channels.csv");
  EXPECT_EQ(j["rows"].get<size_t>(), csv.rows.size());
  for (const auto& row : csv.rows) EXPECT_EQ(row.size(), csv.names.size());
}

TEST(RunCli, SnapshotsAreWritten) {
  const std::string s = scenario("cli_snap", "duration=\"0.02\"",
                                 std::string(kFew) + "  <snapshots times=\"0.01\"/>\n");
  const std::string out = vibwalk::test::temp_dir("cli_snap_out") + "/run";
  const Result r = run(s + " --out " + out + " --snapshot 0.02 --snapshot 0");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : {"snapshot_0.000.png", "snapshot_0.010.png", "snapshot_0.020.png"}) {
    const std::string png = vibwalk::test::slurp(out + "/" + name);
    ASSERT_GT(png.size(), 1000u) << name;
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
  }
  const auto j = nlohmann::json::parse(vibwalk::test::slurp(out + "/summary.json"));
  EXPECT_EQ(j["outputs"]["snapshots"].size(), 3u);
}
