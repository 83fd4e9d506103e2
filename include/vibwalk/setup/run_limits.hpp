// Values past what a run can do, refused up front (exit 2) rather than overflowing a step
// count: the number of substeps and substeps per sample. Checked on the values the run
// uses (after the scenario and the overrides).
#pragma once

#include <string>

namespace vibwalk::setup {

/// The most substeps (and frames) in one run: 2^31 - 1, the frame index's range. At the
/// default 0.5 ms substep that is 12 days of simulated time.
constexpr double kMaxSubsteps = 2147483647.0;

/// "" when duration / substep is a step count the run can hold.
std::string check_step_count(double duration, double substep);
/// "" when 1 / (rate substep) substeps per sample can be counted.
std::string check_record_rate(double rate, double substep);

}  // namespace vibwalk::setup
