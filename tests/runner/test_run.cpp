// A run's files: CSV, STO and summary.json agree; interrupted and guard-stopped runs leave
// complete, renamed files marked incomplete; runs are deterministic; excitations reach the
// muscles on time.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "scenario_files.hpp"
#include "vibwalk/runner/output_files.hpp"
#include "vibwalk/runner/run.hpp"

using namespace vibwalk;
using namespace vibwalk::runner;

namespace {

struct Outcome {
  RunResult result;
  std::string dir;
};

Outcome run_in(const std::string& name, const std::string& simulation, const std::string& body,
               const std::vector<std::string>& sets = {}, double stop_at = -1) {
  const std::string dir = test::temp_dir(name);
  RunRequest req;
  req.scenario_path = test::write_file(dir + "/s.xml", test::scenario_xml(simulation, body));
  req.out_dir = dir + "/out";
  req.sets = sets;
  Diagnostics d;
  auto run = prepare_run(req, d);
  if (!run) throw std::runtime_error(d.format());
  RunHooks hooks;
  hooks.stop_at = stop_at;
  return {execute_run(run, req, hooks), req.out_dir};
}

nlohmann::json summary(const std::string& dir) {
  return nlohmann::json::parse(test::slurp(dir + "/summary.json"));
}

void expect_no_part_files(const std::string& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".part"), std::string::npos) << e.path();
}

const char* kFew =
    "  <record rate=\"200\" channels=\"com.* VAS_L.* joint.knee_l.* grf.L.y platform.*\"/>\n";

}  // namespace

TEST(Run, CsvStoAndSummaryAgree) {
  const Outcome o = run_in(
      "agree", "duration=\"0.05\"",
      std::string(kFew) + "  <platform motion=\"sine\" amplitude=\"0.002\" frequency=\"5\"/>\n");
  ASSERT_EQ(o.result.exit_code, kExitOk) << o.result.message;
  EXPECT_EQ(o.result.end, RunEnd::finished);
  expect_no_part_files(o.dir);
  const test::Table csv = test::read_csv(o.dir + "/channels.csv");
  std::vector<std::string> header;
  const test::Table sto = test::read_sto(o.dir + "/channels.sto", &header);
  const nlohmann::json j = summary(o.dir);
  // 0.05 s at 200 Hz with t = 0: 11 rows.
  ASSERT_EQ(csv.rows.size(), 11u);
  EXPECT_EQ(csv.names, sto.names);
  EXPECT_EQ(csv.rows, sto.rows);
  EXPECT_EQ(csv.names[0], "time");
  EXPECT_EQ(header, (std::vector<std::string>{"t", "version=1", "nRows=11",
                                              "nColumns=" + std::to_string(csv.names.size()),
                                              "inDegrees=yes"}));
  EXPECT_EQ(j["rows"], 11);
  EXPECT_EQ(j["steps"], 50);
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["simulated_seconds"].get<double>(), 0.05);
  const auto& ch = j["channels"];
  ASSERT_EQ(ch.size(), csv.names.size());
  for (size_t c = 0; c < csv.names.size(); ++c) {
    EXPECT_EQ(ch[c]["name"], csv.names[c]);
    double lo = 1e300, hi = -1e300;
    for (const auto& row : csv.rows) {
      ASSERT_EQ(row.size(), csv.names.size());
      const double v = std::strtod(row[c].c_str(), nullptr);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    // Exact: the text is the shortest round-trip form of the same doubles.
    EXPECT_EQ(ch[c]["final"].get<double>(), std::strtod(csv.rows.back()[c].c_str(), nullptr))
        << csv.names[c];
    EXPECT_EQ(ch[c]["min"].get<double>(), lo) << csv.names[c];
    EXPECT_EQ(ch[c]["max"].get<double>(), hi) << csv.names[c];
  }
  // Units and a few names of DESIGN.md's scheme.
  auto unit_of = [&](const std::string& name) {
    for (const auto& c : ch)
      if (c["name"] == name) return c["unit"].get<std::string>();
    return std::string("<absent>");
  };
  EXPECT_EQ(unit_of("time"), "s");
  EXPECT_EQ(unit_of("VAS_L.force"), "N");
  EXPECT_EQ(unit_of("VAS_L.l_ce"), "m");
  EXPECT_EQ(unit_of("VAS_L.activation"), "-");
  EXPECT_EQ(unit_of("joint.knee_l.flex.angle"), "deg");
  EXPECT_EQ(unit_of("joint.knee_l.flex.rate"), "deg/s");
  EXPECT_EQ(unit_of("com.vz"), "m/s");
  EXPECT_EQ(unit_of("platform.az"), "m/s^2");
  EXPECT_EQ(unit_of("grf.L.y"), "N");
  EXPECT_EQ(unit_of("VAS_R.force"), "<absent>");  // not selected
  // The platform channel follows the prescription z = A sin(2 pi f t).
  const size_t pz = static_cast<size_t>(
      std::find(csv.names.begin(), csv.names.end(), "platform.z") - csv.names.begin());
  for (const auto& row : csv.rows) {
    const double t = std::strtod(row[0].c_str(), nullptr);
    EXPECT_NEAR(std::strtod(row[pz].c_str(), nullptr), 0.002 * std::sin(2 * M_PI * 5 * t), 1e-12);
  }
  // Provenance.
  const auto& p = j["provenance"];
  EXPECT_EQ(p["hash_algorithm"], "FNV-1a 64 of the file bytes");
  EXPECT_EQ(p["model"]["hash"].get<std::string>().size(), 16u);
  EXPECT_EQ(p["scenario"]["hash"], fnv1a64_file(o.dir + "/../s.xml"));
  EXPECT_FALSE(p["vibwalk_commit"].get<std::string>().empty());
  EXPECT_EQ(p["bullet_version"], "3.24");
  EXPECT_EQ(p["parameters"]["duration"], "0.05");
  EXPECT_EQ(p["resolved_model"]["muscles"].size(), 16u);
}

TEST(Run, Fnv1a64KnownValues) {
  // Reference values of the 64-bit FNV-1a hash.
  EXPECT_EQ(fnv1a64(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a64("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a64("foobar"), "85944171f73967e8");
}

TEST(Run, InterruptedRunLeavesReadableFiles) {
  const Outcome o = run_in("interrupt", "duration=\"1\"", kFew, {}, 0.02);
  EXPECT_EQ(o.result.end, RunEnd::interrupted);
  EXPECT_EQ(o.result.exit_code, kExitInterrupted);
  expect_no_part_files(o.dir);
  const test::Table csv = test::read_csv(o.dir + "/channels.csv");
  std::vector<std::string> header;
  const test::Table sto = test::read_sto(o.dir + "/channels.sto", &header);
  ASSERT_EQ(csv.rows.size(), 5u);  // t = 0, 0.005, 0.01, 0.015, 0.02
  EXPECT_EQ(csv.rows.back()[0], "0.02");
  EXPECT_EQ(sto.rows, csv.rows);
  EXPECT_EQ(header[2], "nRows=5");
  const nlohmann::json j = summary(o.dir);
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["end"], "interrupted");
  EXPECT_EQ(j["rows"], 5);
  EXPECT_EQ(j["steps"], 20);
}

TEST(Run, GuardStopExitsThreeWithIncompleteFiles) {
  // A speed bound the settling body passes at once.
  const Outcome o = run_in("guard", "duration=\"1\"", kFew, {"guard.max_speed=1e-4"});
  EXPECT_EQ(o.result.end, RunEnd::diverged);
  EXPECT_EQ(o.result.exit_code, kExitDiverged);
  expect_no_part_files(o.dir);
  const nlohmann::json j = summary(o.dir);
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["end"], "diverged");
  EXPECT_EQ(j["exit_code"], 3);
  EXPECT_NE(j["message"].get<std::string>().find("stopped by the divergence guard at t = "),
            std::string::npos)
      << j["message"];
  const test::Table csv = test::read_csv(o.dir + "/channels.csv");
  EXPECT_GE(csv.rows.size(), 1u);
  EXPECT_EQ(j["rows"].get<size_t>(), csv.rows.size());
  for (const auto& row : csv.rows)
    for (const auto& cell : row) EXPECT_EQ(cell.find("nan"), std::string::npos);
}

TEST(Run, TwoRunsGiveIdenticalChannels) {
  const std::string body = std::string(kFew) +
                           "  <platform motion=\"sine\" amplitude=\"0.005\" frequency=\"3\"/>\n"
                           "  <excitations default=\"0.05\">\n"
                           "    <excitation muscle=\"VAS_*\" kind=\"sine\" offset=\"0.3\" "
                           "amplitude=\"0.2\" frequency=\"4\"/>\n"
                           "  </excitations>\n";
  const Outcome a = run_in("det_a", "duration=\"0.1\"", body);
  const Outcome b = run_in("det_b", "duration=\"0.1\"", body);
  ASSERT_EQ(a.result.exit_code, kExitOk);
  ASSERT_EQ(b.result.exit_code, kExitOk);
  const std::string ca = test::slurp(a.dir + "/channels.csv");
  EXPECT_GT(ca.size(), 1000u);
  EXPECT_EQ(ca, test::slurp(b.dir + "/channels.csv"));
  EXPECT_EQ(test::slurp(a.dir + "/channels.sto"), test::slurp(b.dir + "/channels.sto"));
}

TEST(Run, ExcitationScheduleReachesTheMuscles) {
  // A ramp on VAS_L from 0.1 at t = 0 to 0.9 at t = 0.04. The muscle channels at time t
  // are those of the substep that ended at t: excitation set at t - h.
  const Outcome o = run_in(
      "ramp", "duration=\"0.06\" substep=\"0.001\"",
      "  <record rate=\"1000\" channels=\"VAS_L.excitation VAS_L.activation\"/>\n"
      "  <excitations>\n    <excitation muscle=\"VAS_L\" kind=\"ramp\" from=\"0.1\" to=\"0.9\" "
      "start=\"0\" end=\"0.04\"/>\n  </excitations>\n");
  ASSERT_EQ(o.result.exit_code, kExitOk) << o.result.message;
  const test::Table csv = test::read_csv(o.dir + "/channels.csv");
  ASSERT_EQ(csv.names, (std::vector<std::string>{"time", "VAS_L.excitation", "VAS_L.activation"}));
  ASSERT_EQ(csv.rows.size(), 61u);
  EXPECT_EQ(std::strtod(csv.rows[0][1].c_str(), nullptr), 0.1);  // initial activation
  EXPECT_EQ(std::strtod(csv.rows[0][2].c_str(), nullptr), 0.1);
  for (size_t k = 1; k < csv.rows.size(); ++k) {
    const double t = std::strtod(csv.rows[k][0].c_str(), nullptr);
    const double e_expected = std::min(0.9, 0.1 + 0.8 * (t - 0.001) / 0.04);
    EXPECT_NEAR(std::strtod(csv.rows[k][1].c_str(), nullptr), e_expected, 1e-12) << t;
    // Activation lags the excitation (tau 10 ms) and never exceeds it on a rising ramp.
    const double a = std::strtod(csv.rows[k][2].c_str(), nullptr);
    EXPECT_LE(a, e_expected + 1e-12);
    if (k >= 2) {
      EXPECT_GT(a, 0.1);
    }
  }
  // Held at 0.9 for 20 ms (2 tau) after the ramp: the exact update gives
  // a = 0.9 - (0.9 - a(0.04)) exp(-(t - 0.04) / tau) within the lag of the ramp's end.
  const double a_end = std::strtod(csv.rows[60][2].c_str(), nullptr);
  EXPECT_GT(a_end, 0.8);
  EXPECT_LT(a_end, 0.9);
}

TEST(Run, SelectionAndRecordRate) {
  const Outcome o =
      run_in("select", "duration=\"0.03\"",
             "  <record rate=\"100\" channels=\"*.force com.?\" exclude=\"*_R.*\"/>\n");
  ASSERT_EQ(o.result.exit_code, kExitOk);
  const test::Table csv = test::read_csv(o.dir + "/channels.csv");
  EXPECT_EQ(csv.rows.size(), 4u);
  std::vector<std::string> expected{"time"};
  for (const char* m : {"SOL", "TA", "GAS", "VAS", "HAM", "RF", "GLU", "HFL"})
    expected.push_back(std::string(m) + "_L.force");
  expected.insert(expected.end(), {"com.x", "com.y", "com.z"});
  std::vector<std::string> got = csv.names;
  std::sort(got.begin() + 1, got.end());
  std::sort(expected.begin() + 1, expected.end());
  EXPECT_EQ(got, expected);
}

TEST(Run, DefaultScenarioStandsOnTheVibratingPlatform) {
  const std::string dir = test::temp_dir("default");
  RunRequest req;
  req.scenario_path = std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/default.xml";
  req.out_dir = dir + "/out";
  req.sets = {"duration=3", "record.channels=com.* platform.z grf.?.y"};
  Diagnostics d;
  auto run = prepare_run(req, d);
  ASSERT_TRUE(run) << d.format();
  const RunResult r = execute_run(run, req, RunHooks{});
  ASSERT_EQ(r.exit_code, kExitOk) << r.message;
  const test::Table csv = test::read_csv(req.out_dir + "/channels.csv");
  auto col = [&](const char* name) {
    return static_cast<size_t>(std::find(csv.names.begin(), csv.names.end(), name) -
                               csv.names.begin());
  };
  const double y0 = std::strtod(csv.rows[0][col("com.y")].c_str(), nullptr);
  double pz_max = 0;
  for (const auto& row : csv.rows) {
    EXPECT_NEAR(std::strtod(row[col("com.y")].c_str(), nullptr), y0, 0.02) << row[0];
    pz_max = std::max(pz_max, std::fabs(std::strtod(row[col("platform.z")].c_str(), nullptr)));
  }
  EXPECT_GT(pz_max, 0.004);  // the platform does move (5 mm)
  const auto& last = csv.rows.back();
  const double weight = run->model->total_mass() * run->model->simulation.gravity;
  EXPECT_NEAR(std::strtod(last[col("grf.L.y")].c_str(), nullptr) +
                  std::strtod(last[col("grf.R.y")].c_str(), nullptr),
              weight, 0.2 * weight);
}
