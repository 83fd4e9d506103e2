// `vibwalk-run --describe MODEL.xml`: JSON on stdout and exit 0; on error exit 2, messages
// on stderr, nothing on stdout.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Result run(const std::string& args) {
  const std::string dir = ::testing::TempDir();
  // Unique per process and call: ctest runs these tests in parallel.
  static int calls = 0;
  const std::string tag = std::to_string(getpid()) + "_" + std::to_string(++calls);
  const std::string out = dir + "/describe_" + tag + ".out",
                    err = dir + "/describe_" + tag + ".err";
  const std::string cmd = std::string(VIBWALK_RUN) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

TEST(DescribeCli, PrintsTheResolvedModel) {
  const auto r = run("--describe " + std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["total_mass"].get<double>(), 73.0, 1e-9);
  EXPECT_EQ(j["dof"].get<int>(), 34);
  EXPECT_NEAR(j["height"].get<double>(), 1.741, 0.03 * 1.741);
  EXPECT_EQ(j["segments"].size(), 28u);
  EXPECT_EQ(j["joints"].size(), 27u);
  EXPECT_EQ(j["muscles"].size(), 16u);
  const auto& thigh = j["segments"][5];
  EXPECT_EQ(thigh["name"], "thigh_l");
  EXPECT_EQ(thigh["inertia"].size(), 3u);
  EXPECT_EQ(thigh["com"].size(), 3u);
  const auto& hip = j["joints"][4];
  EXPECT_EQ(hip["name"], "hip_l");
  EXPECT_EQ(hip["type"], "double_hinge");
  EXPECT_EQ(hip["dof"], 2);
  EXPECT_EQ(hip["limits_deg"]["flex"][1], 120.0);
  for (const auto& mu : j["muscles"]) {
    EXPECT_GT(mu["l_slack"].get<double>(), 0);
    EXPECT_TRUE(mu.contains("f_max") && mu.contains("l_opt") && mu.contains("v_max"));
  }
  EXPECT_EQ(j["constants"]["fl_exponent"], 3.0);
}

TEST(DescribeCli, BadModelExitsTwoWithNothingOnStdout) {
  const std::string bad = ::testing::TempDir() + "/bad_model_" + std::to_string(getpid()) + ".xml";
  std::ofstream(bad)
      << "<vibwalk_model>\n  <subject height=\"x\" mass=\"70\"/>\n</vibwalk_model>\n";
  const auto r = run("--describe " + bad);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(bad + ":2: error: attribute 'height' of <subject> is not a number: 'x'"),
            std::string::npos)
      << r.err;
}

TEST(DescribeCli, MissingFileAndBadArguments) {
  auto r = run("--describe /nonexistent.xml");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "/nonexistent.xml: error: cannot open the model file: No such file or directory\n");
  r = run("--frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
}

}  // namespace
