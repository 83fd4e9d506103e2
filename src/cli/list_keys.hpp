// `vibwalk-run --list-keys FILE [PATTERN]` (docs/cli.md).
#pragma once

#include <string>

namespace vibwalk::cli {

/// Why `key` does nothing under the scenario's `controller` ("controller is pd_posture"),
/// or "" when the run reads it.
std::string inactive_reason(const std::string& key, const std::string& controller);
/// A glob (platform.*) matches as a glob; a plain word matches the key and the keys below
/// it ("platform" matches platform.amplitude).
bool key_matches(const std::string& pattern, const std::string& key);
/// Prints every --set key of a scenario or model file (those matching `pattern` when it is
/// not null) with value, unit and "(inactive: ...)" for keys the controller never reads.
/// Returns the exit code (2: bad file, or a pattern that matches nothing).
int list_keys(const char* path, const char* pattern);

}  // namespace vibwalk::cli
