#include "vibwalk/setup/file_kind.hpp"

#include "vibwalk/io/input_file.hpp"

namespace vibwalk::setup {

bool is_scenario_file(const std::string& path) {
  // Bounded and regular files only (a folder, a FIFO, /dev/zero): the loader reports why.
  const auto read = io::read_input_file(path, "file", nullptr);
  if (!read) return false;
  const std::string& text = *read;
  // The root element's name: skip the declaration, comments (which may hold '<') and
  // other <! ... > or <? ... ?> parts before it.
  size_t at = 0;
  while ((at = text.find('<', at)) != std::string::npos) {
    if (text.compare(at, 4, "<!--") == 0) {
      at = text.find("-->", at + 4);
      if (at == std::string::npos) return false;
      continue;
    }
    const char c = at + 1 < text.size() ? text[at + 1] : 0;
    if (c != '?' && c != '!') return text.compare(at + 1, 16, "vibwalk_scenario") == 0;
    ++at;
  }
  return false;
}

}  // namespace vibwalk::setup
