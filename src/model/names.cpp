#include "vibwalk/model/names.hpp"

#include <fnmatch.h>

#include <sstream>

#include "vibwalk/model/diagnostics.hpp"

namespace vibwalk {

bool is_glob(const std::string& pattern) {
  return pattern.find_first_of("*?[") != std::string::npos;
}

bool glob_match(const std::string& pattern, const std::string& name) {
  return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

std::vector<size_t> select_names(const std::vector<std::string>& names,
                                 const std::vector<std::string>& include,
                                 const std::vector<std::string>& exclude) {
  std::vector<size_t> out;
  for (size_t i = 0; i < names.size(); ++i) {
    bool in = false;
    for (const auto& p : include) in = in || glob_match(p, names[i]);
    for (const auto& p : exclude) in = in && !glob_match(p, names[i]);
    if (in) out.push_back(i);
  }
  return out;
}

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& known) {
  const std::string near = nearest_name(name, known);
  return near.empty() ? std::string() : " (did you mean '" + near + "'?)";
}

}  // namespace vibwalk
