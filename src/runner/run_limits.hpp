// What only vibwalk-run's request can get wrong, refused up front (exit 2): a video frame
// rate past one frame per substep (the step count and record rate: setup/run_limits.hpp),
// and text that is not UTF-8.
#pragma once

#include <string>

#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/runner/run.hpp"

namespace vibwalk::runner {

/// "" when fps is at most one frame per substep (1 / substep).
std::string check_video_fps(double fps, double substep);

/// The request's text (paths, --set) must be UTF-8: it goes into summary.json. Errors
/// "--set: error: 'name=caf\xe9' is not valid UTF-8 (byte 0xe9 at offset 8)".
bool check_request_text(const RunRequest& request, Diagnostics& diag);

}  // namespace vibwalk::runner
