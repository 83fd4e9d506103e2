// The Dear ImGui panels over the 3D view: "vibwalk" (Simulation, Muscles, Platform, Model,
// Record, View sections) on the left and "Plots" at the bottom right. They only read and
// write the Session's structs (session.hpp) and the view state.
#pragma once

#include <string>
#include <vector>

#include "session.hpp"
#include "view_panel.hpp"

namespace vibwalk::app {

/// What only the panels keep (text fields, requests for the main loop).
struct PanelUi {
  char open_path[512] = {};
  char record_dir[512] = "vibwalk_recording";
  char screenshot_path[512] = "vibwalk_screenshot.png";
  char csv_path[512] = {};
  double height = 0, mass = 0;  ///< subject fields (0: take the model's)
  bool screenshot_requested = false;
  std::string message;  ///< last action's result (screenshot saved, recording written)
  float panel_width = 370;
  // The Plots window's first size: the width of three 10 s plots that still read, and the
  // height the screenshot test looks for (it moves and resizes after that).
  float plots_width = 430, plots_height = 360;
  std::vector<std::vector<std::string>> plots;  ///< channel names per plot (empty: defaults)
  char plot_filter[64] = {};                    ///< the channel picker's filter
  std::vector<std::string> open_sections;       ///< sections drawn open in the last frame
};

struct FrameInfo {
  double fps = 0;
  int width = 0, height = 0;  ///< framebuffer
};

void draw_panels(Session& session, PanelUi& ui, ViewState& view, const render::Scene& scene,
                 const FrameInfo& frame);

}  // namespace vibwalk::app
