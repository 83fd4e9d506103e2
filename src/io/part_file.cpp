#include "vibwalk/io/part_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace vibwalk::io {

namespace {
constexpr std::size_t kBufferBytes = 1 << 16;  // one write() per 64 KiB
}  // namespace

PartFile::~PartFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!part_.empty() && !keep_) ::unlink(part_.c_str());
}

std::string PartFile::fail_message(const char* what) const {
  return part_ + ": error: cannot " + what + ": " + std::strerror(errno_);
}

bool PartFile::open(const std::string& path, std::string* error) {
  path_ = path;
  part_ = path + ".part";
  fd_ = ::open(part_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    errno_ = errno;
    if (error) *error = fail_message("create");
    keep_ = true;  // not ours: never remove what we did not create
    return false;
  }
  buffer_.reserve(kBufferBytes);
  return true;
}

bool PartFile::flush() {
  std::size_t done = 0;
  while (errno_ == 0 && done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      errno_ = errno;
    } else if (n == 0) {
      errno_ = EIO;
    } else {
      done += static_cast<std::size_t>(n);
    }
  }
  buffer_.clear();
  return errno_ == 0;
}

bool PartFile::write(const char* data, std::size_t size) {
  if (fd_ < 0 || errno_ != 0) return false;
  if (buffer_.size() + size > kBufferBytes && !flush()) return false;
  if (size >= kBufferBytes) {
    buffer_.assign(data, size);
    return flush();
  }
  buffer_.append(data, size);
  return true;
}

bool PartFile::close(std::string* error) {
  if (closed_) return true;
  if (fd_ < 0) {
    if (error) *error = (part_.empty() ? path_ : part_) + ": error: not open";
    return false;
  }
  flush();
  if (errno_ == 0 && ::fsync(fd_) != 0 && errno != EINVAL) {
    errno_ = errno;
    failed_at_ = "flush";
  }
  if (::close(fd_) != 0 && errno_ == 0) {
    errno_ = errno;
    failed_at_ = "close";
  }
  fd_ = -1;
  if (errno_ != 0) {
    if (error) *error = fail_message(failed_at_);
    return false;
  }
  closed_ = true;
  return true;
}

bool PartFile::commit(std::string* error) {
  if (!close(error)) return false;
  if (::rename(part_.c_str(), path_.c_str()) != 0) {
    errno_ = errno;
    if (error) *error = path_ + ": error: cannot rename " + part_ + ": " + std::strerror(errno_);
    return false;
  }
  keep_ = true;
  return true;
}

bool write_file_safely(const std::string& path, const std::string& bytes, std::string* error) {
  PartFile f;
  if (!f.open(path, error)) return false;
  f.write(bytes);  // a failure is reported by commit()
  return f.commit(error);
}

}  // namespace vibwalk::io
