#include "run_limits.hpp"

#include <cmath>
#include <cstdio>

#include "vibwalk/io/input_file.hpp"
#include "xml_reader.hpp"

namespace vibwalk::runner {

using xml::format_number;

std::string check_video_fps(double fps, double substep) {
  if (std::isfinite(fps) && fps > 0 && fps * substep <= 1.0) return "";
  return "frame rate " + format_number(fps) + " /s is more than one frame per substep (at most " +
         format_number(1.0 / substep) + " /s at a substep of " + format_number(substep) + " s)";
}

bool check_request_text(const RunRequest& request, Diagnostics& diag) {
  bool ok = true;
  auto check = [&](const std::string& where, const std::string& what, const std::string& text) {
    const std::string p = io::utf8_problem(text);
    if (p.empty()) return;
    std::string shown;  // the text with its bad bytes as \xNN
    for (unsigned char c : text) {
      char buf[8];
      std::snprintf(buf, sizeof buf, c >= 0x80 || c < 0x20 ? "\\x%02x" : "%c", c);
      shown += buf;
    }
    diag.error(where, 0, what + "'" + shown + "' " + p);
    ok = false;
  };
  check("vibwalk-run", "the scenario path ", request.scenario_path);
  check("vibwalk-run", "the --out path ", request.out_dir);
  for (const std::string& a : request.sets) check("--set", "", a);
  return ok;
}

}  // namespace vibwalk::runner
