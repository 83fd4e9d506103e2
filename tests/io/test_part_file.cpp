// PartFile: written to PATH.part, created new and never through a symlink, every write,
// the flush and the close checked before the rename; a file-size limit (as a full disk)
// is reported, not listed as written (issue 20 "Outputs").
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "vibwalk/io/part_file.hpp"

namespace vibwalk::io {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "/vibwalk_part_" + name + "_" + std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(PartFile, CommitRenamesAfterTheLastByte) {
  const std::string dir = temp_dir("ok");
  PartFile f;
  std::string error;
  ASSERT_TRUE(f.open(dir + "/a.csv", &error)) << error;
  EXPECT_TRUE(fs::exists(dir + "/a.csv.part"));
  EXPECT_FALSE(fs::exists(dir + "/a.csv"));
  std::string big(200000, 'x');  // past the 64 KiB buffer
  EXPECT_TRUE(f.write("head\n"));
  EXPECT_TRUE(f.write(big));
  ASSERT_TRUE(f.commit(&error)) << error;
  EXPECT_EQ(slurp(dir + "/a.csv"), "head\n" + big);
  EXPECT_FALSE(fs::exists(dir + "/a.csv.part"));
}

TEST(PartFile, AFileNotCommittedIsRemoved) {
  const std::string dir = temp_dir("abandon");
  {
    PartFile f;
    ASSERT_TRUE(f.open(dir + "/a.csv", nullptr));
    f.write("x");
  }
  EXPECT_FALSE(fs::exists(dir + "/a.csv.part"));
  EXPECT_FALSE(fs::exists(dir + "/a.csv"));
}

TEST(PartFile, NeverWritesThroughAPlantedSymlinkOrAnExistingFile) {
  const std::string dir = temp_dir("symlink");
  { std::ofstream(dir + "/victim.txt") << "keep me"; }
  fs::create_symlink(dir + "/victim.txt", dir + "/channels.csv.part");
  PartFile f;
  std::string error;
  EXPECT_FALSE(f.open(dir + "/channels.csv", &error));
  EXPECT_EQ(error, dir + "/channels.csv.part: error: cannot create: File exists");
  EXPECT_FALSE(f.write("overwritten"));
  EXPECT_EQ(slurp(dir + "/victim.txt"), "keep me");
  EXPECT_TRUE(fs::is_symlink(dir + "/channels.csv.part"));  // not ours: left alone
  // write_file_safely the same.
  EXPECT_FALSE(write_file_safely(dir + "/channels.csv", "x", &error));
  EXPECT_EQ(slurp(dir + "/victim.txt"), "keep me");
}

TEST(PartFile, AFileSizeLimitIsAFailureNotAShortFile) {
  const std::string dir = temp_dir("limit");
  // As on a full disk: write() fails (EFBIG here, ENOSPC there). SIGXFSZ ignored, as
  // vibwalk-run does.
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 100000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  const bool ok = write_file_safely(dir + "/summary.json", std::string(300000, 'x'), &error);
  PartFile f;
  const bool opened = f.open(dir + "/channels.csv", nullptr);
  for (int i = 0; i < 10; ++i) f.write(std::string(20000, 'y'));
  std::string error2;
  const bool ok2 = f.commit(&error2);
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(ok);
  EXPECT_EQ(error, dir + "/summary.json.part: error: cannot write: File too large");
  EXPECT_FALSE(fs::exists(dir + "/summary.json"));
  EXPECT_FALSE(fs::exists(dir + "/summary.json.part"));
  EXPECT_TRUE(opened);
  EXPECT_FALSE(ok2);
  EXPECT_EQ(error2, dir + "/channels.csv.part: error: cannot write: File too large");
  EXPECT_FALSE(fs::exists(dir + "/channels.csv"));
}

}  // namespace
}  // namespace vibwalk::io
