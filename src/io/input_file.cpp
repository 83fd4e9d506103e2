#include "vibwalk/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace vibwalk::io {

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string limit_text(std::size_t limit) {
  if (limit % (std::size_t{1} << 20) == 0) return std::to_string(limit >> 20) + " MiB";
  return std::to_string(limit) + " bytes";
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::optional<std::string> read_input_file(const std::string& path, const std::string& what,
                                           InputError* error, std::size_t limit) {
  auto fail = [&](int line, const std::string& message) -> std::optional<std::string> {
    if (error) *error = {line, message};
    return std::nullopt;
  };
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused just below).
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) return fail(0, "cannot open the " + what + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0)
    return fail(0, "cannot read the " + what + ": " + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    return fail(0, "the " + what + " is " + kind_of(st.st_mode) + ", not a regular file");
  if (static_cast<unsigned long long>(st.st_size) > limit)
    return fail(0, "the " + what + " is larger than the " + limit_text(limit) + " limit (" +
                       std::to_string(static_cast<long long>(st.st_size)) + " bytes)");
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  // The file may grow while it is read: read at most limit + 1 bytes.
  for (;;) {
    if (got == text.size()) {
      if (text.size() > limit) break;
      text.resize(std::min(limit + 1, text.size() + 65536));
    }
    const ssize_t n = ::read(fd.get(), &text[got], text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(0, "cannot read the " + what + ": " + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  if (got > limit)
    return fail(0, "the " + what + " is larger than the " + limit_text(limit) + " limit");
  int line = 0;
  std::size_t byte = 0;
  if (!valid_utf8(text, &line, &byte)) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(text[byte]));
    return fail(line, "the " + what + " is not valid UTF-8 (byte " + hex + ")");
  }
  return text;
}

bool valid_utf8(const std::string& text, int* line, std::size_t* byte) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  int at_line = 1;
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xbf;  // allowed range of the second byte
    if (c < 0x80) {
      if (c == '\n') ++at_line;
      ++i;
      continue;
    } else if (c >= 0xc2 && c <= 0xdf) {
      len = 2;
    } else if (c >= 0xe0 && c <= 0xef) {
      len = 3;
      if (c == 0xe0) lo = 0xa0;  // no overlong forms
      if (c == 0xed) hi = 0x9f;  // no surrogates
    } else if (c >= 0xf0 && c <= 0xf4) {
      len = 4;
      if (c == 0xf0) lo = 0x90;  // no overlong forms
      if (c == 0xf4) hi = 0x8f;  // nothing past U+10FFFF
    }
    bool ok = len > 0 && i + len <= n;
    for (std::size_t k = 1; ok && k < len; ++k) {
      const unsigned char b = s[i + k];
      ok = k == 1 ? (b >= lo && b <= hi) : (b >= 0x80 && b <= 0xbf);
    }
    if (!ok) {
      if (line) *line = at_line;
      if (byte) *byte = i;
      return false;
    }
    i += len;
  }
  return true;
}

std::string utf8_problem(const std::string& text) {
  std::size_t byte = 0;
  if (valid_utf8(text, nullptr, &byte)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "is not valid UTF-8 (byte 0x%02x at offset %zu)",
                static_cast<unsigned char>(text[byte]), byte);
  return buf;
}

}  // namespace vibwalk::io
