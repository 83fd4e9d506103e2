// An output file written safely: the bytes go to PATH.part, created new (O_EXCL: never an
// existing file) and never through a symlink (O_NOFOLLOW); commit() flushes, closes and
// checks every step, and only then renames PATH.part to PATH. A file not committed is
// removed. Every output of vibwalk-run goes through it (docs/cli.md "Output folder").
#pragma once

#include <cstddef>
#include <string>

namespace vibwalk::io {

class PartFile {
 public:
  PartFile() = default;
  ~PartFile();
  PartFile(const PartFile&) = delete;
  PartFile& operator=(const PartFile&) = delete;

  /// Creates PATH.part. Error e.g. "DIR/channels.csv.part: error: cannot create: File exists".
  bool open(const std::string& path, std::string* error);
  /// Buffered; false (and nothing more written) after the first failure.
  bool write(const char* data, std::size_t size);
  bool write(const std::string& text) { return write(text.data(), text.size()); }
  /// Flushes and closes PATH.part without renaming it (for a scratch file read back).
  bool close(std::string* error);
  /// close() (if not closed yet), then renames PATH.part to PATH.
  bool commit(std::string* error);
  const std::string& part_path() const { return part_; }
  bool failed() const { return errno_ != 0; }

 private:
  bool flush();
  std::string fail_message(const char* what) const;

  int fd_ = -1;
  std::string path_, part_, buffer_;
  int errno_ = 0;  ///< first failure's errno (0: none)
  const char* failed_at_ = "write";
  bool closed_ = false;
  bool keep_ = false;  ///< renamed (or closed as scratch): not removed by the destructor
};

/// Writes `bytes` to PATH through a PartFile.
bool write_file_safely(const std::string& path, const std::string& bytes, std::string* error);

}  // namespace vibwalk::io
