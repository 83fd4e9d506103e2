#include "vibwalk/render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vibwalk::render {

namespace {

struct Glyph {
  char c;
  std::uint8_t rows[kGlyphHeight];  ///< bit 4 is the leftmost cell
};

// Our own 5x7 font: the characters of the stamp's two labels and the bar's range.
constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
    {'t', {0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06}},
    {'z', {0x00, 0x00, 0x1F, 0x02, 0x04, 0x08, 0x1F}},
    {'s', {0x00, 0x00, 0x0F, 0x10, 0x0E, 0x01, 0x1E}},
    {'m', {0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11}},
    {' ', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},
};

const Glyph* glyph(char c) {
  for (const Glyph& g : kFont)
    if (g.c == c) return &g;
  return nullptr;
}

void put(Image& image, int x, int y, Rgb c, double alpha) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::uint8_t* p = &image.rgba[(std::size_t(y) * image.width + x) * 4];
  const auto mix = [alpha](std::uint8_t dst, std::uint8_t src) {
    return static_cast<std::uint8_t>(std::lround(dst + alpha * (double(src) - dst)));
  };
  p[0] = mix(p[0], c.r);
  p[1] = mix(p[1], c.g);
  p[2] = mix(p[2], c.b);
  p[3] = 255;
}

constexpr Rgb kWhite{255, 255, 255}, kBox{20, 24, 32}, kTrack{90, 96, 110}, kFill{255, 150, 40};

int stamp_scale(const Image& image) {
  return image.width >= 900 ? 3 : 2;
}

}  // namespace

bool font_has(char c) {
  return glyph(c) != nullptr;
}

int text_width(const std::string& text, int scale) {
  if (text.empty()) return 0;
  return (static_cast<int>(text.size()) * (kGlyphWidth + 1) - 1) * scale;
}

void draw_text(Image& image, int x, int y, const std::string& text, int scale, Rgb colour) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int x0 = x + static_cast<int>(i) * (kGlyphWidth + 1) * scale;
    const Glyph* g = glyph(text[i]);
    for (int row = 0; row < kGlyphHeight; ++row)
      for (int col = 0; col < kGlyphWidth; ++col) {
        const bool on = g ? (g->rows[row] >> (kGlyphWidth - 1 - col)) & 1 : true;
        if (!on) continue;
        for (int dy = 0; dy < scale; ++dy)
          for (int dx = 0; dx < scale; ++dx)
            put(image, x0 + col * scale + dx, y + row * scale + dy, colour, 1.0);
      }
  }
}

void fill_rect(Image& image, const PixelRect& r, Rgb colour, double alpha) {
  const int x0 = std::max(r.x, 0), y0 = std::max(r.y, 0);
  const int x1 = std::min(r.x + r.w, image.width), y1 = std::min(r.y + r.h, image.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) put(image, x, y, colour, std::clamp(alpha, 0.0, 1.0));
}

std::string time_label(double t_s) {
  char s[48];
  std::snprintf(s, sizeof s, "t = %.3f s", t_s);
  return s;
}

std::string displacement_label(double z_m) {
  char s[48];
  double mm = z_m * 1000.0;
  if (std::fabs(mm) < 0.05) mm = 0.0;  // no "-0.0"
  std::snprintf(s, sizeof s, "z = %+.1f mm", mm);
  return s;
}

double bar_range(double peak_m) {
  const double peak_mm = std::max(std::fabs(peak_m) * 1000.0, 1.0);
  double decade = std::pow(10.0, std::floor(std::log10(peak_mm)));
  for (;;) {
    for (double k : {1.0, 2.0, 5.0})
      if (k * decade >= peak_mm * (1.0 - 1e-12)) return k * decade / 1000.0;
    decade *= 10.0;
  }
}

namespace {

struct Layout {
  int scale, pad, line1_y, line2_y, bar_y, bar_h, bar_w, x;
  std::string t, z, range;
  PixelRect box;
};

Layout layout(const Image& image, const FrameStamp& s) {
  Layout l;
  l.scale = stamp_scale(image);
  const int sc = l.scale;
  l.pad = 3 * sc;
  l.t = time_label(s.time);
  l.z = displacement_label(s.platform_z);
  char r[32];
  std::snprintf(r, sizeof r, "%g mm", s.bar_range * 1000.0);
  l.range = s.bar_range > 0 ? r : "";
  const int margin = 4 * sc;
  l.x = margin + l.pad;
  l.line1_y = margin + l.pad;
  l.line2_y = l.line1_y + (kGlyphHeight + 3) * sc;
  l.bar_y = l.line2_y + (kGlyphHeight + 3) * sc;
  l.bar_h = (s.bar_range > 0 ? kGlyphHeight : 0) * sc;
  l.bar_w = 80 * sc;
  int w = std::max(text_width(l.t, sc), text_width(l.z, sc));
  if (s.bar_range > 0) w = std::max(w, l.bar_w + 3 * sc + text_width(l.range, sc));
  const int bottom = s.bar_range > 0 ? l.bar_y + l.bar_h : l.line2_y + kGlyphHeight * sc;
  l.box = {margin, margin, w + 2 * l.pad, bottom + l.pad - margin};
  return l;
}

}  // namespace

PixelRect frame_stamp_rect(const Image& image, const FrameStamp& stamp) {
  return layout(image, stamp).box;
}

void draw_frame_stamp(Image& image, const FrameStamp& s) {
  const Layout l = layout(image, s);
  const int sc = l.scale;
  fill_rect(image, l.box, kBox, 0.7);
  draw_text(image, l.x, l.line1_y, l.t, sc, kWhite);
  draw_text(image, l.x, l.line2_y, l.z, sc, kWhite);
  if (s.bar_range <= 0) return;
  // The track, the displacement from the centre (clamped to the track), the centre mark.
  const int track_h = 3 * sc, track_y = l.bar_y + (l.bar_h - track_h) / 2;
  fill_rect(image, {l.x, track_y, l.bar_w, track_h}, kTrack);
  const int centre = l.x + l.bar_w / 2;
  const double u =
      std::clamp(s.platform_z / s.bar_range, -1.0, 1.0) * (s.bar_direction < 0 ? -1 : 1);
  const int len = static_cast<int>(std::lround(u * (l.bar_w / 2)));
  if (len > 0)
    fill_rect(image, {centre, l.bar_y + sc, len, l.bar_h - 2 * sc}, kFill);
  else if (len < 0)
    fill_rect(image, {centre + len, l.bar_y + sc, -len, l.bar_h - 2 * sc}, kFill);
  fill_rect(image, {centre - sc / 2, l.bar_y, std::max(sc / 2, 1) * 2, l.bar_h}, kWhite);
  draw_text(image, l.x + l.bar_w + 3 * sc, l.bar_y, l.range, sc, kWhite);
}

}  // namespace vibwalk::render
