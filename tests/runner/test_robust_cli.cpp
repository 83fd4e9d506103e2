// vibwalk-run under hostile or hurried use (issue 20): a locked output folder, an earlier
// run's files, planted symlinks, SIGHUP/SIGQUIT, non-finite values, absurd values, a
// file-size limit, invalid UTF-8, inputs that are not regular files, a model named
// otherwise than the measures expect. Each class one test, with its exact message.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_fixture.hpp"
#include "vibwalk/runner/output_dir.hpp"

namespace {

namespace fs = std::filesystem;
using vibwalk::test::run_cli;
using vibwalk::test::slurp;
using vibwalk::test::write_file;

const char* kFew = "  <record rate=\"200\" channels=\"com.* VAS_L.* grf.*\"/>\n";

std::string short_scenario(const std::string& name) {
  return vibwalk::test::cli_scenario(name, "duration=\"0.02\"", kFew);
}

nlohmann::json summary(const std::string& dir) {
  return nlohmann::json::parse(slurp(dir + "/summary.json"));
}

TEST(RobustCli, ALockedFolderIsRefusedWithTheHoldersPid) {
  const std::string s = short_scenario("rb_lock");
  const std::string out = vibwalk::test::temp_dir("rb_lock_out");
  {
    vibwalk::runner::OutputLock held;  // as a run in progress (flock is per process)
    std::string error;
    ASSERT_TRUE(held.acquire(out, &error)) << error;
    const auto r = run_cli(s + " --out " + out);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, out + ": error: another vibwalk run (pid " + std::to_string(getpid()) +
                         ") is writing into this folder (lock " + out + "/.vibwalk.lock)\n");
    EXPECT_FALSE(fs::exists(out + "/channels.csv.part"));
    EXPECT_FALSE(fs::exists(out + "/summary.json"));
  }
  // A lock file left by a killed run (its pid, no flock held) does not block.
  write_file(out + "/.vibwalk.lock", "999999\n");
  const auto r = run_cli(s + " --out " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(summary(out)["complete"], true);
}

TEST(RobustCli, AnEarlierRunsFilesGoOthersStaySymlinksAreNotFollowed) {
  const std::string s = short_scenario("rb_clean");
  const std::string out = vibwalk::test::temp_dir("rb_clean_out");
  const std::string victim = vibwalk::test::temp_dir("rb_clean_victim") + "/victim.txt";
  write_file(victim, "keep me");
  for (const char* name : {"channels.csv", "summary.json", "snapshot_9.000.png", "video.mp4",
                           "plots.pdf", "old.part", "notes.txt", "channels_notes.txt"})
    write_file(out + "/" + name, "old");
  fs::create_directories(out + "/frames");
  fs::create_directories(out + "/data");
  write_file(out + "/frames/frame_000000.png", "old");
  write_file(out + "/data/channels.csv", "not ours");
  fs::create_symlink(victim, out + "/channels.sto");
  fs::create_symlink(victim, out + "/channels.csv.part");
  const auto r = run_cli(s + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(victim), "keep me");
  for (const char* gone :
       {"snapshot_9.000.png", "video.mp4", "plots.pdf", "old.part", "frames", "channels.csv.part"})
    EXPECT_FALSE(fs::exists(fs::symlink_status(out + "/" + gone))) << gone;
  for (const char* kept : {"notes.txt", "channels_notes.txt", "data/channels.csv"})
    EXPECT_EQ(slurp(out + "/" + kept),
              std::string(kept) == "notes.txt" || std::string(kept) == "channels_notes.txt"
                  ? "old"
                  : "not ours")
        << kept;
  EXPECT_FALSE(fs::is_symlink(out + "/channels.sto"));
  EXPECT_EQ(vibwalk::test::read_csv(out + "/channels.csv").rows.size(), 5u);
  EXPECT_EQ(summary(out)["complete"], true);
}

/// Starts a long run, waits for its first rows, sends `sig`; the exit status.
int interrupted_by(int sig, const std::string& s, const std::string& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string err = ::testing::TempDir() + "/sig_" + std::to_string(getpid()) + ".err";
    if (!freopen(err.c_str(), "w", stderr)) _exit(126);
    execl(VIBWALK_RUN, VIBWALK_RUN, s.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 500 && !fs::exists(out + "/channels.csv.part"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RobustCli, SighupAndSigquitEndARunLikeSigterm) {
  const std::string s = vibwalk::test::cli_scenario("rb_sig", "duration=\"600\"", kFew);
  const std::string dir = vibwalk::test::temp_dir("rb_sig_out");
  for (const auto& [sig, code] : {std::pair{SIGHUP, 129}, {SIGQUIT, 131}, {SIGTERM, 143}}) {
    const std::string out = dir + "/" + std::to_string(sig);
    EXPECT_EQ(interrupted_by(sig, s, out), code) << sig;
    EXPECT_FALSE(fs::exists(out + "/channels.csv.part"));
    const auto j = summary(out);
    EXPECT_EQ(j["complete"], false);
    EXPECT_EQ(j["end"], "interrupted");
    EXPECT_EQ(j["exit_code"], code);
    const auto csv = vibwalk::test::read_csv(out + "/channels.csv");
    EXPECT_EQ(j["rows"].get<size_t>(), csv.rows.size());
    for (const auto& row : csv.rows) EXPECT_EQ(row.size(), csv.names.size());
  }
}

TEST(RobustCli, ARowWithANonFiniteValueIsNeverWritten) {
  // sin of (1e308 deg in rad = inf) is NaN: the excitation is NaN from t = 0.
  const std::string s = vibwalk::test::cli_scenario(
      "rb_nan", "duration=\"0.02\"",
      std::string(kFew) +
          "  <excitations default=\"0\">\n    <excitation muscle=\"VAS_L\" kind=\"sine\" "
          "offset=\"0.5\" amplitude=\"0.5\" frequency=\"1\" phase=\"1e308\"/>\n"
          "  </excitations>\n");
  const std::string out = vibwalk::test::temp_dir("rb_nan_out");
  const auto r = run_cli(s + " --out " + out);
  EXPECT_EQ(r.code, 3) << r.err;
  const auto j = summary(out);
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["end"], "diverged");
  EXPECT_EQ(j["message"],
            "stopped by the divergence guard at t = 0 s: channel VAS_L.excitation = nan is not "
            "finite");
  EXPECT_EQ(j["rows"], 0);
  const std::string csv = slurp(out + "/channels.csv");
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1);  // the header only
  EXPECT_EQ(slurp(out + "/channels.sto").find("nan"), std::string::npos);
}

TEST(RobustCli, AbsurdValuesAreRefusedUpFront) {
  const std::string s = short_scenario("rb_absurd");
  const std::string out = vibwalk::test::temp_dir("rb_absurd_out") + "/run";
  auto r = run_cli(s + " --out " + out + " --set duration=1e16");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(vibwalk::test::errors_only(r.err),
            s + ":3: error: duration 1e+16 s at a substep of 0.001 s is 1e+19 substeps, more "
                "than a run can count (2147483647)\n");
  r = run_cli(s + " --out " + out + " --video 1e9");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(vibwalk::test::errors_only(r.err),
            "--video: error: frame rate 1e+09 /s is more than one frame per substep (at most "
            "1000 /s at a substep of 0.001 s)\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(RobustCli, AFileSizeLimitFailsTheRunInsteadOfCuttingAFile) {
  // As a nearly full disk: every write past 32 KiB fails (dash's ulimit -f: 512-byte blocks).
  const std::string s =
      vibwalk::test::cli_scenario("rb_fsize", "duration=\"0.05\"", "  <record rate=\"1000\"/>\n");
  const std::string out = vibwalk::test::temp_dir("rb_fsize_out");
  const auto r = run_cli(s + " --out " + out, "ulimit -f 64; ");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find(": error: cannot write: File too large"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + "/channels.csv"));
  EXPECT_FALSE(fs::exists(out + "/channels.sto"));
  if (fs::exists(out + "/summary.json")) {
    EXPECT_EQ(summary(out)["complete"], false);
  }
}

TEST(RobustCli, AValueThatOverflowsWhenScaledIsBadInput) {
  // 1e300 m is a valid number as written; the inertias it scales to are not.
  const std::string s = short_scenario("rb_overflow");
  const std::string out = vibwalk::test::temp_dir("rb_overflow_out") + "/run";
  const auto r = run_cli(s + " --out " + out + " --set subject.height=1e300");
  EXPECT_EQ(r.code, 2);
  const std::string model = slurp(vibwalk::test::model_path());
  const std::string before = model.substr(0, model.find("<segment name=\"sacrum\""));
  const auto line = std::count(before.begin(), before.end(), '\n') + 1;
  EXPECT_EQ(vibwalk::test::errors_only(r.err),
            vibwalk::test::model_path() + ":" + std::to_string(line) +
                ": error: segment 'sacrum': the inertia is 'inf inf inf' after scaling to the "
                "subject and the overrides (the values as written are within range; their "
                "product is not)\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(RobustCli, InvalidUtf8IsRefusedAtLoad) {
  const std::string s = short_scenario("rb_utf8");
  const std::string out = vibwalk::test::temp_dir("rb_utf8_out") + "/run";
  auto r = run_cli(s + " --out " + out + " --set 'platform.amplitude=1\xe9'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "--set: error: 'platform.amplitude=1\\xe9' is not valid UTF-8 (byte 0xe9 at offset "
            "20)\n");
  // A Latin-1 scenario name.
  const std::string latin1 = vibwalk::test::temp_dir("rb_utf8_l1") + "/s.xml";
  std::string text = vibwalk::test::scenario_xml("duration=\"0.02\"", kFew);
  text.replace(text.find("name=\"t\""), 8, "name=\"caf\xe9\"");
  write_file(latin1, text);
  r = run_cli(latin1 + " --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, latin1 + ":1: error: the scenario file is not valid UTF-8 (byte 0xe9)\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(RobustCli, OnlyRegularFilesAreRead) {
  const std::string dir = vibwalk::test::temp_dir("rb_kinds");
  const std::string fifo = dir + "/fifo.xml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  auto r = run_cli(fifo + " --out " + dir + "/run");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, fifo + ": error: the scenario file is a FIFO, not a regular file\n");
  r = run_cli("/dev/zero --out " + dir + "/run");
  EXPECT_EQ(r.err, "/dev/zero: error: the scenario file is a device, not a regular file\n");
  r = run_cli("--describe " + dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, dir + ": error: the model file is a folder, not a regular file\n");
  r = run_cli("--describe " + dir + "/none.xml");
  EXPECT_EQ(r.err, dir +
                       "/none.xml: error: cannot open the model file: No such file or "
                       "directory\n");
  EXPECT_FALSE(fs::exists(dir + "/run"));
}

TEST(RobustCli, AModelNamedOtherwiseIsMeasuredWhereItCanBe) {
  const std::string dir = vibwalk::test::temp_dir("rb_names");
  std::string model = slurp(vibwalk::test::model_path());
  for (const std::string from : {"<segment name=\"head\"", "child=\"head\""}) {
    const auto at = model.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    std::string to = from;
    to.replace(to.find("head"), 4, "kopf");
    model.replace(at, from.size(), to);
  }
  write_file(dir + "/m.xml", model);
  write_file(dir + "/s.xml",
             "<vibwalk_scenario name=\"t\" version=\"1\">\n  <model file=\"m.xml\"/>\n"
             "  <simulation duration=\"0.02\"/>\n"
             "  <platform motion=\"sine\" amplitude=\"0.001\" frequency=\"2\"/>\n" +
                 std::string(kFew) + "</vibwalk_scenario>\n");
  const auto r = run_cli(dir + "/s.xml --out " + dir + "/run");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = summary(dir + "/run");
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["measures"]["not_measured"], nlohmann::json::array({"head"}));
  EXPECT_EQ(j["measures"]["segments"].size(), 2u);
}

}  // namespace
