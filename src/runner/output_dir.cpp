#include "vibwalk/runner/output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace vibwalk::runner {

namespace fs = std::filesystem;

namespace {

bool starts_with(const std::string& s, const char* p) {
  return s.rfind(p, 0) == 0;
}

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

/// The pid written in the lock file ("" if none can be read).
std::string holder_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "";
  std::string s(buf, static_cast<size_t>(n));
  s.erase(std::remove_if(s.begin(), s.end(), [](char c) { return c < '0' || c > '9'; }), s.end());
  return s;
}

}  // namespace

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

bool OutputLock::acquire(const std::string& dir, std::string* error) {
  const std::string path = dir + "/.vibwalk.lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (error) *error = path + ": error: cannot open the lock file: " + std::strerror(errno);
    return false;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    const std::string pid = holder_pid(fd);
    ::close(fd);
    if (error) {
      if (e == EWOULDBLOCK)
        *error = dir + ": error: another vibwalk run (pid " + (pid.empty() ? "unknown" : pid) +
                 ") is writing into this folder (lock " + path + ")";
      else
        *error = path + ": error: cannot lock: " + std::strerror(e);
    }
    return false;
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
    // The lock holds all the same; only the pid in a refused run's message is missing.
  }
  fd_ = fd;
  return true;
}

bool is_vibwalk_output(const std::string& name) {
  return starts_with(name, "channels.") || name == "summary.json" ||
         (starts_with(name, "snapshot_") && ends_with(name, ".png")) || name == "frames" ||
         name == "video.mp4" || starts_with(name, ".video.mp4.") || starts_with(name, "plots.") ||
         ends_with(name, ".part");
}

bool remove_previous_outputs(const std::string& dir, std::vector<std::string>* removed,
                             std::string* error) {
  std::error_code ec;
  std::vector<std::string> names;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!is_vibwalk_output(name)) continue;
    const fs::file_status st = it->symlink_status(ec);
    if (ec) break;
    // Folders only for frames/ (its frame PNGs) and ffmpeg's private .video.mp4.XXXXXX/
    // a killed run left; a symlink is removed, never followed.
    if (fs::is_directory(st) && name != "frames" && !starts_with(name, ".video.mp4.")) continue;
    names.push_back(name);
  }
  if (ec) {
    if (error) *error = dir + ": error: cannot list the output folder: " + ec.message();
    return false;
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    fs::remove_all(fs::path(dir) / name, ec);
    if (ec) {
      if (error)
        *error =
            dir + "/" + name + ": error: cannot remove an earlier run's output: " + ec.message();
      return false;
    }
  }
  if (removed) *removed = names;
  return true;
}

bool prepare_output_dir(const std::string& dir, OutputLock& lock, std::string* error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    if (error) *error = dir + ": error: cannot create the output folder: " + ec.message();
    return false;
  }
  return lock.acquire(dir, error) && remove_previous_outputs(dir, nullptr, error);
}

}  // namespace vibwalk::runner
