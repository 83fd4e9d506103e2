// vibwalk-run --camera front|side|top|follow and the frames' stamp (time, platform z, bar)
// (issue 19): a bad camera is exit 2 with the choices; the default snapshot is the front
// camera's, unstamped; --snapshot-stamp and video frames carry the stamp.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_fixture.hpp"
#include "scenario_files.hpp"
#include "vibwalk/render/image.hpp"
#include "vibwalk/render/overlay.hpp"

namespace {

namespace fs = std::filesystem;
using vibwalk::render::FrameStamp;
using vibwalk::render::Image;
using vibwalk::render::PixelRect;
using vibwalk::test::CliResult;
using vibwalk::test::run_cli;

std::string shipped(const std::string& name) {
  return std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/" + name;
}

// A short run of the default scenario, platform 20 mm from the start, few channels.
std::string short_run() {
  return shipped("default.xml") +
         " --plots none --set duration=0.2 --set platform.ramp=0 --set platform.amplitude=0.02";
}

Image png(const std::string& path) {
  std::string error;
  auto img = vibwalk::render::read_png(path, &error);
  EXPECT_TRUE(img.has_value()) << error;
  return img ? *img : Image{};
}

bool inside(const PixelRect& r, int x, int y) {
  return x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h;
}

// Pixels that differ between two images, inside and outside a rectangle.
void count_differences(const Image& a, const Image& b, const PixelRect& r, long* in, long* out) {
  *in = *out = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const bool same = std::equal(a.pixel(x, y), a.pixel(x, y) + 3, b.pixel(x, y));
      if (!same) ++(inside(r, x, y) ? *in : *out);
    }
}

long white_pixels(const Image& img, const PixelRect& r) {
  long n = 0;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) {
      const auto* p = img.pixel(x, y);
      n += p[0] == 255 && p[1] == 255 && p[2] == 255;
    }
  return n;
}

// The stamp's box on a 1280 x 720 frame (its width follows the labels; the first box is
// the widest of these runs' stamps within a few characters, so take a generous one).
PixelRect stamp_box(const Image& img) {
  FrameStamp s;
  s.time = 100.0;
  s.platform_z = -0.02;
  s.bar_range = 0.02;
  return vibwalk::render::frame_stamp_rect(img, s);
}

}  // namespace

TEST(Camera, ABadChoiceIsExit2NamingTheChoices) {
  const std::string out = vibwalk::test::temp_dir("camera_bad") + "/out";
  CliResult r = run_cli(short_run() + " --out " + out + " --camera back");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "vibwalk-run: error: --camera must be front, side, top or follow, got 'back'\n"
            "(vibwalk-run --help for usage)\n");
  EXPECT_FALSE(fs::exists(out));
  r = run_cli(short_run() + " --out " + out + " --camera");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "vibwalk-run: error: --camera needs a value\n(vibwalk-run --help for usage)\n");
  r = run_cli("--help");
  EXPECT_NE(r.out.find("--camera front|side|top|follow"), std::string::npos) << r.out;
}

TEST(Camera, TheDefaultSnapshotIsTheFrontOneUnstamped) {
  const std::string dir = vibwalk::test::temp_dir("camera_snap");
  for (const std::string& v : {std::string("default"), std::string("front"), std::string("side"),
                               std::string("top"), std::string("follow"), std::string("stamped")}) {
    std::string args = short_run() + " --snapshot 0.1 --out " + dir + "/" + v;
    if (v == "stamped")
      args += " --snapshot-stamp";
    else if (v != "default")
      args += " --camera " + v;
    const CliResult r = run_cli(args);
    ASSERT_EQ(r.code, 0) << v << ": " << r.err;
  }
  const auto snap = [&](const std::string& v) {
    return vibwalk::test::slurp(dir + "/" + v + "/snapshot_0.100.png");
  };
  EXPECT_EQ(snap("default"), snap("front"));
  for (const char* other : {"side", "top", "follow"}) EXPECT_NE(snap("default"), snap(other));
  // The stamp changes its box only: the rest of the picture is the unstamped one.
  const Image plain = png(dir + "/default/snapshot_0.100.png");
  const Image stamped = png(dir + "/stamped/snapshot_0.100.png");
  ASSERT_EQ(plain.width, 1280);
  ASSERT_EQ(stamped.width, 1280);
  ASSERT_EQ(stamped.height, 720);
  const PixelRect box = stamp_box(stamped);
  long in = 0, out = 0;
  count_differences(plain, stamped, box, &in, &out);
  EXPECT_EQ(out, 0);
  EXPECT_GT(in, box.w * box.h / 2);  // the box is darkened
  EXPECT_GT(white_pixels(stamped, box), 500);
  EXPECT_LT(white_pixels(plain, box), 50);
}

TEST(Camera, VideoFramesCarryTheStampEveryCameraWrites) {
  const std::string dir = vibwalk::test::temp_dir("camera_video");
  for (const char* cam : {"front", "follow"}) {
    const CliResult r =
        run_cli(short_run() + " --video 20 --camera " + cam + " --out " + dir + "/" + cam,
                "PATH=/nonexistent ");
    ASSERT_EQ(r.code, 0) << cam << ": " << r.err;
    const std::string frames = dir + "/" + cam + "/frames/";
    ASSERT_TRUE(fs::exists(frames + "frame_000004.png")) << cam;
    const Image first = png(frames + "frame_000000.png");
    const Image last = png(frames + "frame_000004.png");
    ASSERT_EQ(first.width, 1280);
    const PixelRect box = stamp_box(first);
    EXPECT_GT(white_pixels(first, box), 500) << cam;
    // The time stamp's digits differ between t = 0 and t = 0.2 s.
    long in = 0, out = 0;
    count_differences(first, last, box, &in, &out);
    EXPECT_GT(in, 50) << cam;
  }
}

// Issue 20, end to end: a video.mp4.part symlink planted in DIR never gets written through
// (ffmpeg, here a stand-in on the PATH that writes its last argument as ffmpeg does,
// encodes into a private mkdtemp folder); video.mp4 is a regular file, no folder is left.
TEST(Camera, AStandInFfmpegNeverWritesThroughAPlantedPart) {
  const std::string dir = vibwalk::test::temp_dir("camera_ffmpeg");
  const std::string bin = dir + "/bin", out = dir + "/out";
  fs::create_directories(bin);
  fs::create_directories(out);
  vibwalk::test::write_file(bin + "/ffmpeg",
                            "#!/bin/sh\nfor last; do :; done\necho mp4 > \"$last\"\n");
  fs::permissions(bin + "/ffmpeg", fs::perms::owner_all);
  vibwalk::test::write_file(dir + "/victim", "keep me\n");
  fs::create_symlink(dir + "/victim", out + "/video.mp4.part");
  const CliResult r =
      run_cli(short_run() + " --video 20 --out " + out, "PATH=" + bin + ":/usr/bin:/bin ");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(vibwalk::test::slurp(dir + "/victim"), "keep me\n");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out + "/video.mp4")));
  EXPECT_EQ(vibwalk::test::slurp(out + "/video.mp4"), "mp4\n");
  EXPECT_FALSE(fs::exists(fs::symlink_status(out + "/video.mp4.part")));
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().filename().string().rfind(".video.mp4.", 0), 0u) << e.path();
}
