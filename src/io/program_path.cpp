#include "vibwalk/io/program_path.hpp"

#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <system_error>

namespace vibwalk::io {

std::string find_in_path(const std::string& program, const std::string& search_path) {
  namespace fs = std::filesystem;
  std::stringstream ss(search_path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate.string();
  }
  return "";
}

}  // namespace vibwalk::io
