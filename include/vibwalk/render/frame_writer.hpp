// A sequence of frames for a video: numbered PNGs in a folder, and an MP4 beside them
// when ffmpeg is on the PATH.
#pragma once

#include <string>

#include "vibwalk/render/image.hpp"

namespace vibwalk::render {

struct VideoResult {
  bool written = false;  ///< the MP4 exists
  std::string path;      ///< its path (when written)
  std::string message;   ///< what happened (ffmpeg missing, failed, written)
};

class FrameSequenceWriter {
 public:
  /// Frames go to `folder`/frame_000000.png, frame_000001.png, ... (folder is created).
  explicit FrameSequenceWriter(std::string folder, double fps = 30.0);
  /// Writes the next frame; false (and `error`) if it could not be written.
  bool add(const Image& frame, std::string* error = nullptr);
  int frame_count() const { return count_; }
  const std::string& folder() const { return folder_; }
  std::string frame_path(int index) const;
  /// Encodes the frames into `mp4_path` with ffmpeg if ffmpeg is found in `search_path` (a
  /// PATH-like list; default: the environment's PATH). ffmpeg writes into a private folder
  /// `.NAME.XXXXXX` (mkdtemp, 0700) beside `mp4_path`, never through a planted symlink;
  /// the file is renamed into place and the folder removed.
  VideoResult encode_mp4(const std::string& mp4_path,
                         const std::string* search_path = nullptr) const;

 private:
  std::string folder_;
  double fps_;
  int count_ = 0;
};

}  // namespace vibwalk::render
