// The --set keys of the fall criterion (issue 18): fall.stop, fall.com_ratio,
// fall.contact_tolerance, fall.com_outside (docs/scenario-format.md "`--set` keys").
#pragma once

#include <vector>

#include "vibwalk/runner/parameters.hpp"
#include "vibwalk/runner/scenario.hpp"

namespace vibwalk::runner {

/// Appends the fall keys, bound to `fall` (keep it alive as long as the keys).
void add_fall_keys(std::vector<Parameter>& params, FallSpec& fall);

}  // namespace vibwalk::runner
