// Finding an external program (ffmpeg for video, gnuplot for plots.png) in a PATH-like list.
#pragma once

#include <string>

namespace vibwalk::io {

/// Full path of `program` in a PATH-like list of folders (':'-separated), the first regular,
/// executable file by that name; "" if absent.
std::string find_in_path(const std::string& program, const std::string& search_path);

}  // namespace vibwalk::io
