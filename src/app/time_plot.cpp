#include "time_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vibwalk::app {

std::vector<double> nice_ticks(double lo, double hi, int max_ticks, double* step_out) {
  std::vector<double> out;
  if (step_out) *step_out = 1;
  if (!(hi > lo) || max_ticks < 2 || !std::isfinite(lo) || !std::isfinite(hi)) return out;
  const double raw = (hi - lo) / (max_ticks - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  if (step_out) *step_out = step;
  // k * step (not a running sum, which drifts); 0 exactly where it falls on a tick.
  for (long k = long(std::ceil(lo / step - 1e-9)); double(k) * step <= hi + 1e-9 * step; ++k)
    out.push_back(double(k) * step);
  return out;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const int digits = step >= 1 ? 0 : std::min(6, int(std::ceil(-std::log10(step) - 1e-9)));
  if (std::abs(v) >= 1e5 || (v != 0 && std::abs(v) < 1e-4))
    std::snprintf(buf, sizeof buf, "%.2g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

ImU32 trace_colour(int i) {
  static const ImU32 c[] = {IM_COL32(31, 119, 180, 255),  IM_COL32(255, 127, 14, 255),
                            IM_COL32(44, 160, 44, 255),   IM_COL32(214, 39, 40, 255),
                            IM_COL32(148, 103, 189, 255), IM_COL32(140, 86, 75, 255),
                            IM_COL32(227, 119, 194, 255), IM_COL32(127, 127, 127, 255),
                            IM_COL32(188, 189, 34, 255),  IM_COL32(23, 190, 207, 255)};
  return c[static_cast<size_t>(i) % 10];
}

void draw_time_plot(const char* id, const std::vector<TimeTrace>& traces, ImVec2 size) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, ImVec2(std::max(size.x, 60.0f), std::max(size.y, 40.0f)));
  const float font = ImGui::GetFontSize();
  // Room for the value labels on the left and the time labels below.
  const ImVec2 a(p0.x + 4.5f * font, p0.y + 0.3f * font);
  const ImVec2 b(p0.x + size.x - 0.5f * font, p0.y + size.y - 1.3f * font);
  dl->AddRectFilled(a, b, IM_COL32(18, 18, 24, 255));
  // Ranges over the visible samples.
  double t0 = 1e300, t1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const TimeTrace& tr : traces) {
    const int n = std::min(tr.time->size(), tr.values->size());
    for (int i = 0; i < n; ++i) {
      t0 = std::min(t0, double(tr.time->at(i)));
      t1 = std::max(t1, double(tr.time->at(i)));
      const double v = double(tr.scale) * tr.values->at(i);
      v0 = std::min(v0, v);
      v1 = std::max(v1, v);
    }
  }
  if (!(t1 > t0)) t1 = (t0 < 1e299 ? t0 : 0.0) + 1, t0 = t1 - 1;
  if (!(v1 > v0)) {  // a constant: a band around it
    const double c = v0 < 1e299 ? v0 : 0.0, pad = std::max(1e-3, std::abs(c) * 0.05);
    v0 = c - pad;
    v1 = c + pad;
  } else {
    const double pad = 0.05 * (v1 - v0);
    v0 -= pad;
    v1 += pad;
  }
  auto X = [&](double t) { return float(a.x + (b.x - a.x) * (t - t0) / (t1 - t0)); };
  auto Y = [&](double v) { return float(b.y - (b.y - a.y) * (v - v0) / (v1 - v0)); };
  const ImU32 grid = IM_COL32(60, 62, 72, 255), text = IM_COL32(210, 210, 215, 255);
  // A time label every 4 font heights at most; a value label every 1.4 (3 in a 60 px plot).
  const int max_x = std::max(2, int((b.x - a.x) / (4 * font)));
  double sx = 1, sy = 1;
  const auto tx = nice_ticks(t0, t1, max_x, &sx);
  const char* tl = "t [s]";
  const float tl_left = b.x - ImGui::CalcTextSize(tl).x;
  for (double t : tx) {
    const float x = X(t);
    dl->AddLine(ImVec2(x, a.y), ImVec2(x, b.y), grid);
    dl->AddLine(ImVec2(x, b.y), ImVec2(x, b.y + 0.5f * font), kTickColour, 2.0f);
    const std::string s = tick_label(t, sx);
    const float w = ImGui::CalcTextSize(s.c_str()).x;
    // The tick keeps its mark; its number gives way to the axis' name at the right end.
    if (x + 0.5f * w > tl_left - 0.5f * font) continue;
    dl->AddText(ImVec2(x - 0.5f * w, b.y + 0.3f * font), text, s.c_str());
  }
  const int max_y = std::max(3, int((b.y - a.y) / (1.4f * font)));
  const auto ty = nice_ticks(v0, v1, max_y, &sy);
  for (double v : ty) {
    const float y = Y(v);
    dl->AddLine(ImVec2(a.x, y), ImVec2(b.x, y), grid);
    dl->AddLine(ImVec2(a.x - 0.5f * font, y), ImVec2(a.x, y), kTickColour, 2.0f);
    const std::string s = tick_label(v, sy);
    const float w = ImGui::CalcTextSize(s.c_str()).x;
    dl->AddText(ImVec2(a.x - 0.6f * font - w, y - 0.5f * font), text, s.c_str());
  }
  dl->PushClipRect(a, b, true);
  std::vector<ImVec2> pts;
  for (const TimeTrace& tr : traces) {
    const int n = std::min(tr.time->size(), tr.values->size());
    pts.clear();
    for (int i = 0; i < n; ++i)
      pts.emplace_back(X(tr.time->at(i)), Y(double(tr.scale) * tr.values->at(i)));
    if (pts.size() >= 2) dl->AddPolyline(pts.data(), int(pts.size()), tr.colour, 0, 1.5f);
  }
  // Legend, top left: colour, name, last value and unit.
  float ly = a.y + 0.2f * font;
  std::string units;
  for (const TimeTrace& tr : traces) {
    if (units.find("[" + tr.unit + "]") == std::string::npos && !tr.unit.empty())
      units += (units.empty() ? "" : " ") + ("[" + tr.unit + "]");
    char buf[160];
    const float last = tr.values->size() ? tr.scale * tr.values->latest() : 0.0f;
    std::snprintf(buf, sizeof buf, "%s  %.4g %s", tr.label.c_str(), last, tr.unit.c_str());
    const ImVec2 ts = ImGui::CalcTextSize(buf);
    dl->AddRectFilled(ImVec2(a.x + 4, ly), ImVec2(a.x + 1.8f * font + ts.x + 10, ly + font + 2),
                      IM_COL32(18, 18, 24, 200));
    dl->AddLine(ImVec2(a.x + 6, ly + 0.55f * font), ImVec2(a.x + 1.5f * font, ly + 0.55f * font),
                tr.colour, 3.0f);
    dl->AddText(ImVec2(a.x + 1.8f * font, ly), text, buf);
    ly += font + 2;
  }
  dl->PopClipRect();
  dl->AddRect(a, b, IM_COL32(110, 110, 120, 255));
  // Axis names: the units at the top of the value axis, time at the right of the time axis.
  if (!units.empty()) dl->AddText(ImVec2(p0.x + 2, p0.y), text, units.c_str());
  dl->AddText(ImVec2(tl_left, b.y + 0.3f * font), text, tl);
}

}  // namespace vibwalk::app
