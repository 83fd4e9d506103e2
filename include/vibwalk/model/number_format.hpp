// Number text for the runner's outputs: the shortest decimal that reads back as the same
// double (std::to_chars), so CSV, STO and JSON agree exactly.
#pragma once

#include <charconv>
#include <string>

namespace vibwalk {

/// Appends the shortest round-trip text of `v` to `out` (no NaN/inf expected; written as
/// "nan"/"inf" by to_chars if they ever occur).
inline void append_double(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

inline std::string format_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

}  // namespace vibwalk
