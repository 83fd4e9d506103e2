// Values past what a run can do, refused up front (exit 2) rather than overflowing a step
// count or looping without end: the number of substeps, substeps per sample, frames per
// substep. Checked on the values the run uses (after the scenario and --set).
#pragma once

#include <string>

#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/runner/run.hpp"

namespace vibwalk::runner {

/// The most substeps (and frames) in one run: 2^31 - 1, the frame index's range. At the
/// default 0.5 ms substep that is 12 days of simulated time.
constexpr double kMaxSubsteps = 2147483647.0;

/// "" when duration / substep is a step count the run can hold.
std::string check_step_count(double duration, double substep);
/// "" when 1 / (rate substep) substeps per sample can be counted.
std::string check_record_rate(double rate, double substep);
/// "" when fps is at most one frame per substep (1 / substep).
std::string check_video_fps(double fps, double substep);

/// The request's text (paths, --set) must be UTF-8: it goes into summary.json. Errors
/// "--set: error: 'name=caf\xe9' is not valid UTF-8 (byte 0xe9 at offset 8)".
bool check_request_text(const RunRequest& request, Diagnostics& diag);

}  // namespace vibwalk::runner
