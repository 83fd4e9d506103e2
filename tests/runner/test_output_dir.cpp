// The output folder: the lock (a second holder refused with the first one's pid, a lock
// left by a killed run does not block) and the removal of an earlier run's files under
// vibwalk's own names only (issue 20 "Outputs").
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>

#include "scenario_files.hpp"
#include "vibwalk/runner/output_dir.hpp"

namespace vibwalk::runner {
namespace {

namespace fs = std::filesystem;

TEST(OutputDir, ASecondLockIsRefusedAndNamesTheHolder) {
  const std::string dir = test::temp_dir("lock");
  OutputLock a;
  std::string error;
  ASSERT_TRUE(a.acquire(dir, &error)) << error;
  EXPECT_EQ(test::slurp(dir + "/.vibwalk.lock"), std::to_string(getpid()) + "\n");
  OutputLock b;  // another open file description: flock conflicts as between processes
  EXPECT_FALSE(b.acquire(dir, &error));
  EXPECT_EQ(error, dir + ": error: another vibwalk run (pid " + std::to_string(getpid()) +
                       ") is writing into this folder (lock " + dir + "/.vibwalk.lock)");
}

TEST(OutputDir, ALockLeftByAKilledRunDoesNotBlock) {
  const std::string dir = test::temp_dir("stale");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    OutputLock held;
    held.acquire(dir, nullptr);
    _exit(0);  // as killed: no destructor, the kernel drops the flock
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_EQ(test::slurp(dir + "/.vibwalk.lock"), std::to_string(pid) + "\n");
  OutputLock next;
  std::string error;
  EXPECT_TRUE(next.acquire(dir, &error)) << error;
}

TEST(OutputDir, APlantedLockSymlinkIsNotFollowed) {
  const std::string dir = test::temp_dir("locklink");
  test::write_file(dir + "/victim", "keep");
  fs::create_symlink(dir + "/victim", dir + "/.vibwalk.lock");
  OutputLock a;
  std::string error;
  EXPECT_FALSE(a.acquire(dir, &error));
  EXPECT_EQ(error, dir +
                       "/.vibwalk.lock: error: cannot open the lock file: Too many levels of "
                       "symbolic links");
  EXPECT_EQ(test::slurp(dir + "/victim"), "keep");
}

TEST(OutputDir, OnlyVibwalksOwnNamesAreRemoved) {
  for (const char* ours : {"channels.csv", "channels.sto", "channels.sto.rows.part", "summary.json",
                           "snapshot_0.500.png", "frames", "video.mp4", "plots.png", "plots.html",
                           "summary.json.part", ".video.mp4.a1B2c3"})
    EXPECT_TRUE(is_vibwalk_output(ours)) << ours;
  for (const char* theirs :
       {"channels", "channels_old.csv", "summary.json.bak", "snapshot_1.jpg", "frames2",
        "video.mp4.bak", "plots", "notes.txt", ".vibwalk.lock", "model.xml", "s.xml", ".video"})
    EXPECT_FALSE(is_vibwalk_output(theirs)) << theirs;
  const std::string dir = test::temp_dir("clean");
  for (const char* f : {"channels.csv", "summary.json", "snapshot_0.500.png", "notes.txt", "s.xml",
                        "video.mp4.part"})
    test::write_file(dir + "/" + f, "x");
  fs::create_directories(dir + "/frames/sub");
  fs::create_directories(dir + "/.video.mp4.a1B2c3");  // ffmpeg's folder of a killed run
  test::write_file(dir + "/.video.mp4.a1B2c3/video.mp4", "x");
  fs::create_directories(dir + "/plots.d");  // a folder under a file name: kept
  std::vector<std::string> removed;
  std::string error;
  ASSERT_TRUE(remove_previous_outputs(dir, &removed, &error)) << error;
  EXPECT_EQ(removed,
            (std::vector<std::string>{".video.mp4.a1B2c3", "channels.csv", "frames",
                                      "snapshot_0.500.png", "summary.json", "video.mp4.part"}));
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"notes.txt", "plots.d", "s.xml"}));
}

}  // namespace
}  // namespace vibwalk::runner
