// Names: shell-style patterns ('*' any run of characters, '?' one, [abc] a set) for
// channel selection, excitation targets and keys; word lists; "did you mean" hints.
#pragma once

#include <string>
#include <vector>

namespace vibwalk {

bool is_glob(const std::string& pattern);
bool glob_match(const std::string& pattern, const std::string& name);
/// The names (in their order) that match any of `include` and none of `exclude`.
std::vector<size_t> select_names(const std::vector<std::string>& names,
                                 const std::vector<std::string>& include,
                                 const std::vector<std::string>& exclude);
/// The whitespace-separated words of `text`.
std::vector<std::string> split_words(const std::string& text);
/// " (did you mean 'x'?)" for the known name nearest to `name`, or "".
std::string did_you_mean(const std::string& name, const std::vector<std::string>& known);

}  // namespace vibwalk
