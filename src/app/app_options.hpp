// Command-line flags of the vibwalk window.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vibwalk::app {

struct AppOptions {
  std::string model_path;  ///< model or scenario; "" = the default (docs/gui.md)
  int frames = -1;         ///< render this many frames, then exit (-1: until closed)
  std::string screenshot;  ///< save the last frame here as PNG
  int width = 1280, height = 720;
  int samples = 4;        ///< multisampling of the window (0 = off)
  bool root_held = true;  ///< false (--free): start with the sacrum free instead of held
  bool posture = false;   ///< start with the posture PD controller on
  bool help = false;
};

/// Parses argv; nothing (and `error`) on a bad flag.
std::optional<AppOptions> parse_app_options(const std::vector<std::string>& args,
                                            std::string* error);
const char* app_usage();

}  // namespace vibwalk::app
