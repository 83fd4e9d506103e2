// Reads a scenario's <excitations> and its <excitation> schedules (docs/scenario-format.md).
#pragma once

#include <tinyxml2.h>

#include <string>

#include "vibwalk/setup/scenario.hpp"
#include "xml_reader.hpp"

namespace vibwalk::setup {

/// `file` relative to the folder of `base_file` (absolute paths unchanged).
std::string resolve_relative(const std::string& base_file, const std::string& file);

/// Fills s.default_excitation and s.excitations from <excitations>; problems to the reader.
void read_excitations(xml::Reader& reader, const tinyxml2::XMLElement* e, Scenario& s);

}  // namespace vibwalk::setup
