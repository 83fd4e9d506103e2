#include "vibwalk/setup/file_kind.hpp"

#include "vibwalk/io/input_file.hpp"

namespace vibwalk::setup {

namespace {

/// The root element's name ("" if none or the file cannot be read).
std::string root_name(const std::string& path) {
  // Bounded and regular files only (a folder, a FIFO, /dev/zero): the loader reports why.
  const auto read = io::read_input_file(path, "file", nullptr);
  if (!read) return "";
  const std::string& text = *read;
  // The root element's name: skip the declaration, comments (which may hold '<') and
  // other <! ... > or <? ... ?> parts before it.
  size_t at = 0;
  while ((at = text.find('<', at)) != std::string::npos) {
    if (text.compare(at, 4, "<!--") == 0) {
      at = text.find("-->", at + 4);
      if (at == std::string::npos) return "";
      continue;
    }
    const char c = at + 1 < text.size() ? text[at + 1] : 0;
    if (c != '?' && c != '!') {
      const size_t end = text.find_first_of(" \t\r\n/>", at + 1);
      return text.substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1);
    }
    ++at;
  }
  return "";
}

}  // namespace

bool is_scenario_file(const std::string& path) {
  return root_name(path) == "vibwalk_scenario";
}

bool is_model_file(const std::string& path) {
  return root_name(path) == "vibwalk_model";
}

}  // namespace vibwalk::setup
