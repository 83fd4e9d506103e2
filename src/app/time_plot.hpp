// A time plot drawn with ImGui's draw lists, in the manner of ImPlot (Debian has no ImPlot
// package and the project holds no copied third-party code): a time axis [s] and a value
// axis with ticks, grid and unit, several traces with a legend (colour, name, last value).
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

#include "plot_buffer.hpp"

namespace vibwalk::app {

struct TimeTrace {
  const RingBuffer* time = nullptr;    ///< [s]
  const RingBuffer* values = nullptr;  ///< in the channel's unit
  float scale = 1;                     ///< drawn value = scale * value (m shown as mm: 1000)
  std::string label;                   ///< legend text ("com.z")
  std::string unit;                    ///< as drawn ("mm")
  ImU32 colour = IM_COL32(31, 119, 180, 255);
};

/// Tick positions at 1, 2 or 5 times a power of ten covering [lo, hi], at most `max_ticks`
/// of them.
/// `step` (if given) receives the ticks' spacing.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks, double* step = nullptr);
/// "0.5", "-2", "1.5e+03": the tick's label with the digits its step needs.
std::string tick_label(double v, double step);

/// The colour of tick marks on both axes: a colour nothing else in the window uses, so that
/// a screenshot test can find the ticks (tests/app/screenshot_check.cpp).
constexpr ImU32 kTickColour = IM_COL32(235, 200, 60, 255);

/// Draws the traces into a `size` area at the cursor (and advances the cursor). The value
/// axis spans the visible samples; its label lists the traces' units.
void draw_time_plot(const char* id, const std::vector<TimeTrace>& traces, ImVec2 size);

/// The i-th of ten categorical colours (matplotlib's tab10, as plots.png uses).
ImU32 trace_colour(int i);

}  // namespace vibwalk::app
