// Which kind of input file a path is: a scenario (<vibwalk_scenario>) or a model.
#pragma once

#include <string>

namespace vibwalk::setup {

/// True if the file's root element is <vibwalk_scenario> (comments and the declaration
/// before it are skipped). False for a model file, or a file that cannot be read.
bool is_scenario_file(const std::string& path);
/// True if the file's root element is <vibwalk_model>. False for anything else, a file
/// that cannot be read included (the scenario reader then says why).
bool is_model_file(const std::string& path);

}  // namespace vibwalk::setup
