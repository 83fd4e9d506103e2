#include "vibwalk/render/frame_writer.hpp"

#include "vibwalk/io/program_path.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace vibwalk::render {

namespace fs = std::filesystem;

namespace {
/// Single-quotes a string for /bin/sh.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}
}  // namespace

FrameSequenceWriter::FrameSequenceWriter(std::string folder, double fps)
    : folder_(std::move(folder)), fps_(fps) {}

std::string FrameSequenceWriter::frame_path(int index) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", index);
  return (fs::path(folder_) / name).string();
}

bool FrameSequenceWriter::add(const Image& frame, std::string* error) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) {
    if (error) *error = folder_ + ": cannot create folder: " + ec.message();
    return false;
  }
  if (!write_png(frame_path(count_), frame, error)) return false;
  ++count_;
  return true;
}

VideoResult FrameSequenceWriter::encode_mp4(const std::string& mp4_path,
                                            const std::string* search_path) const {
  VideoResult r;
  if (count_ == 0) {
    r.message = "no frames to encode";
    return r;
  }
  const char* env_path = std::getenv("PATH");
  const std::string path_list = search_path ? *search_path : (env_path ? env_path : "");
  const std::string ffmpeg = io::find_in_path("ffmpeg", path_list);
  if (ffmpeg.empty()) {
    r.message = "ffmpeg not found on PATH: video skipped, frames are in " + folder_;
    return r;
  }
  // ffmpeg opens its output without O_NOFOLLOW: a planted DIR/video.mp4.part symlink
  // would be written through. So it writes into a private folder made new by mkdtemp
  // (mode 0700, a name no one could have planted) beside the MP4, and the file is renamed
  // out of it; rename replaces a symlink at mp4_path, never follows it.
  const fs::path target(mp4_path);
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (parent / ("." + target.filename().string() + ".XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr) {
    r.message = tmpl + ": cannot create a private folder for ffmpeg: " + std::strerror(errno);
    return r;
  }
  const std::string scratch = tmpl;
  const std::string encoded = (fs::path(scratch) / target.filename()).string();
  std::ostringstream cmd;
  cmd << shell_quote(ffmpeg) << " -loglevel error -y -framerate " << fps_ << " -i "
      << shell_quote((fs::path(folder_) / "frame_%06d.png").string())
      << " -c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -f mp4 "
      << shell_quote(encoded) << " </dev/null";
  const int rc = std::system(cmd.str().c_str());
  std::error_code ec;
  if (rc != 0) {
    fs::remove_all(scratch, ec);
    const int status = rc > 0 && WIFEXITED(rc) ? WEXITSTATUS(rc) : rc;
    r.message = "ffmpeg failed (exit status " + std::to_string(status) + ")";
    return r;
  }
  // Only a regular file ffmpeg made is moved into place (a symlink in our folder is not).
  if (!fs::is_regular_file(fs::symlink_status(encoded, ec))) {
    fs::remove_all(scratch, ec);
    r.message = "ffmpeg wrote no video file";
    return r;
  }
  fs::rename(encoded, mp4_path, ec);
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  if (ec) {
    r.message = mp4_path + ": cannot rename from " + encoded + ": " + ec.message();
    return r;
  }
  r.written = true;
  r.path = mp4_path;
  r.message = "video written: " + mp4_path;
  return r;
}

}  // namespace vibwalk::render
