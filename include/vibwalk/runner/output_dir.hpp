// The output folder of a run: created if needed, locked for the run (DIR/.vibwalk.lock,
// flock: a second run into the same folder is refused; the kernel drops the lock of a
// killed run), and cleared of what an earlier run left under vibwalk's own names only.
// docs/cli.md "Output folder".
#pragma once

#include <string>
#include <vector>

namespace vibwalk::runner {

/// Holds DIR/.vibwalk.lock while it lives. The file holds the holder's pid (for the
/// message of the run that is refused); it stays in the folder.
class OutputLock {
 public:
  OutputLock() = default;
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  /// Error: "DIR: error: another vibwalk run (pid 123) is writing into this folder
  /// (lock DIR/.vibwalk.lock)".
  bool acquire(const std::string& dir, std::string* error);

 private:
  int fd_ = -1;
};

/// True for a name vibwalk-run writes into an output folder: channels.*, summary.json,
/// snapshot_*.png, frames, video.mp4, .video.mp4.* (ffmpeg's private folder), plots.*,
/// *.part.
bool is_vibwalk_output(const std::string& name);

/// Removes the entries of DIR (not below it) that is_vibwalk_output() names: files and
/// symlinks (never what a symlink points to), and the frames/ folder with its contents.
/// Other files and folders stay. `removed` gets the names, sorted.
bool remove_previous_outputs(const std::string& dir, std::vector<std::string>* removed,
                             std::string* error);

/// Creates DIR, locks it into `lock`, removes the previous outputs.
bool prepare_output_dir(const std::string& dir, OutputLock& lock, std::string* error);

}  // namespace vibwalk::runner
