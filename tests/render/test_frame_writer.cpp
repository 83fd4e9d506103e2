#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "vibwalk/render/frame_writer.hpp"

namespace vibwalk::render {
namespace {

namespace fs = std::filesystem;

Image test_image(int w, int h, std::uint8_t seed) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(std::size_t(w) * h * 4);
  for (std::size_t i = 0; i < img.rgba.size(); ++i)
    img.rgba[i] = std::uint8_t((i * 37 + seed) % 256);
  return img;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("vibwalk_render_" + name + "_" +
                      std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(d);
  return d;
}

TEST(Png, RoundTripKeepsEveryPixelAndLeavesNoPartFile) {
  const fs::path dir = fresh_dir("png");
  fs::create_directories(dir);
  const Image img = test_image(37, 21, 5);
  const std::string path = (dir / "a.png").string();
  std::string error;
  ASSERT_TRUE(write_png(path, img, &error)) << error;
  EXPECT_FALSE(fs::exists(path + ".part"));
  const auto back = read_png(path, &error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_EQ(back->width, 37);
  EXPECT_EQ(back->height, 21);
  EXPECT_EQ(back->rgba, img.rgba);
  fs::remove_all(dir);
}

TEST(Png, BadPathAndBadImageAreReported) {
  std::string error;
  EXPECT_FALSE(write_png("/nonexistent_dir_vibwalk/x.png", test_image(2, 2, 0), &error));
  EXPECT_EQ(error,
            "/nonexistent_dir_vibwalk/x.png.part: error: cannot create: No such file or directory");
  Image empty;
  EXPECT_FALSE(write_png("/tmp/x.png", empty, &error));
  EXPECT_EQ(error, "/tmp/x.png: image has no pixels or a wrong buffer size");
  EXPECT_FALSE(read_png("/nonexistent_dir_vibwalk/x.png", &error).has_value());
}

TEST(Png, ACutShortPngIsAFailureAndNotLeftBehind) {
  // A file-size limit as a full disk: the PNG (about 64 kB of noise) does not fit in 16 kB.
  const fs::path dir = fresh_dir("png_limit");
  fs::create_directories(dir);
  Image noise = test_image(128, 128, 0);
  std::uint32_t x = 12345;
  for (auto& b : noise.rgba) b = std::uint8_t((x = x * 1664525u + 1013904223u) >> 24);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 16384;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string path = (dir / "a.png").string();
  std::string error;
  const bool ok = write_png(path, noise, &error);
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(ok);
  EXPECT_EQ(error, path + ".part: error: cannot write: File too large");
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".part"));
  fs::remove_all(dir);
}

TEST(FrameSequence, NumberedFramesAndVideoSkippedWithoutFfmpeg) {
  const fs::path dir = fresh_dir("frames");
  FrameSequenceWriter w(dir.string(), 25.0);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(w.add(test_image(8, 6, std::uint8_t(i))));
  EXPECT_EQ(w.frame_count(), 3);
  for (int i = 0; i < 3; ++i) {
    const auto back = read_png(w.frame_path(i));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->rgba, test_image(8, 6, std::uint8_t(i)).rgba);
  }
  EXPECT_EQ(fs::path(w.frame_path(2)).filename(), "frame_000002.png");
  const std::string no_ffmpeg = (dir / "empty_bin").string();
  const VideoResult v = w.encode_mp4((dir / "video.mp4").string(), &no_ffmpeg);
  EXPECT_FALSE(v.written);
  EXPECT_EQ(v.message, "ffmpeg not found on PATH: video skipped, frames are in " + dir.string());
  EXPECT_FALSE(fs::exists(dir / "video.mp4"));
  fs::remove_all(dir);
}

// A stand-in ffmpeg (a shell script) records its arguments and writes its last one.
void write_fake_ffmpeg(const fs::path& bin, int exit_code) {
  fs::create_directories(bin);
  const fs::path script = bin / "ffmpeg";
  FILE* f = std::fopen(script.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fprintf(f,
               "#!/bin/sh\necho \"$@\" > \"$(dirname \"$0\")/args.txt\"\n"
               "for last; do :; done\nstat -c %%a \"$(dirname \"$last\")\" > "
               "\"$(dirname \"$0\")/mode.txt\"\necho video > \"$last\"\nexit %d\n",
               exit_code);
  std::fclose(f);
  fs::permissions(script, fs::perms::owner_all);
}

TEST(FrameSequence, EncodesWithFfmpegFromThePathAndRenamesThePart) {
  const fs::path dir = fresh_dir("ffmpeg_ok");
  FrameSequenceWriter w((dir / "frames").string(), 25.0);
  ASSERT_TRUE(w.add(test_image(8, 6, 1)));
  const fs::path bin = dir / "bin";
  write_fake_ffmpeg(bin, 0);
  const std::string search = "/nonexistent_vibwalk:" + bin.string();
  const std::string mp4 = (dir / "video.mp4").string();
  const VideoResult v = w.encode_mp4(mp4, &search);
  EXPECT_TRUE(v.written) << v.message;
  EXPECT_EQ(v.path, mp4);
  EXPECT_EQ(v.message, "video written: " + mp4);
  EXPECT_TRUE(fs::exists(mp4));
  EXPECT_FALSE(fs::exists(mp4 + ".part"));
  std::ifstream args(bin / "args.txt");
  std::string line;
  std::getline(args, line);
  EXPECT_NE(line.find("-framerate 25 -i " + (dir / "frames" / "frame_%06d.png").string()),
            std::string::npos)
      << line;
  // ffmpeg writes into a private folder beside the MP4, which is gone afterwards.
  const std::string scratch = (dir / ".video.mp4.").string();
  const std::size_t at = line.find("-f mp4 " + scratch);
  ASSERT_NE(at, std::string::npos) << line;
  EXPECT_EQ(line.substr(at + 7 + scratch.size() + 6), "/video.mp4") << line;
  std::ifstream mode(bin / "mode.txt");
  std::string m;
  std::getline(mode, m);
  EXPECT_EQ(m, "700");
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().filename().string().rfind(".video.mp4.", 0), 0u) << e.path();
  fs::remove_all(dir);
}

// Issue 20: ffmpeg opens its output without O_NOFOLLOW. Symlinks planted at video.mp4.part
// (the old scratch name) and at video.mp4 are never written through: the victims keep
// their bytes, video.mp4 becomes a regular file.
TEST(FrameSequence, PlantedSymlinksAreNotWrittenThrough) {
  const fs::path dir = fresh_dir("ffmpeg_symlink");
  FrameSequenceWriter w((dir / "frames").string(), 25.0);
  ASSERT_TRUE(w.add(test_image(8, 6, 1)));
  write_fake_ffmpeg(dir / "bin", 0);
  const std::string search = (dir / "bin").string();
  const fs::path victim_part = dir / "victim_part.txt", victim = dir / "victim.txt";
  for (const fs::path& v : {victim_part, victim}) {
    std::ofstream(v) << "keep me\n";
  }
  const std::string mp4 = (dir / "video.mp4").string();
  fs::create_symlink(victim_part, mp4 + ".part");
  fs::create_symlink(victim, mp4);
  const VideoResult v = w.encode_mp4(mp4, &search);
  EXPECT_TRUE(v.written) << v.message;
  for (const fs::path& p : {victim_part, victim}) {
    std::ifstream in(p);
    std::string text;
    std::getline(in, text);
    EXPECT_EQ(text, "keep me") << p;
  }
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(mp4)));
  std::ifstream in(mp4);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "video");
  fs::remove_all(dir);
}

TEST(FrameSequence, FailingFfmpegLeavesNoVideo) {
  const fs::path dir = fresh_dir("ffmpeg_fail");
  FrameSequenceWriter w((dir / "frames").string());
  ASSERT_TRUE(w.add(test_image(4, 4, 2)));
  write_fake_ffmpeg(dir / "bin", 3);
  const std::string search = (dir / "bin").string();
  const std::string mp4 = (dir / "video.mp4").string();
  const VideoResult v = w.encode_mp4(mp4, &search);
  EXPECT_FALSE(v.written);
  EXPECT_EQ(v.message, "ffmpeg failed (exit status 3)");
  EXPECT_FALSE(fs::exists(mp4));
  EXPECT_FALSE(fs::exists(mp4 + ".part"));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().filename().string().rfind(".video.mp4.", 0), 0u) << e.path();
  FrameSequenceWriter empty((dir / "none").string());
  EXPECT_EQ(empty.encode_mp4(mp4, &search).message, "no frames to encode");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vibwalk::render
