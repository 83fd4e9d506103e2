// Text and marks drawn straight into an RGBA image after read-back: the video frames'
// time stamp, the platform's displacement and its bar (docs/cli.md "Video frames"). Our
// own 5x7 bitmap font, enough for "t = 1.234 s" and "z = +4.9 mm"; no GL.
#pragma once

#include <cstdint>
#include <string>

#include "vibwalk/render/image.hpp"

namespace vibwalk::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;
};

/// Glyphs are 5 x 7 cells with one cell of spacing: 6 * scale pixels per character.
constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
/// True for the characters the font has: digits, space, ". + - = t z s m".
bool font_has(char c);
/// Width in pixels of `text` at `scale` (pixels per font cell).
int text_width(const std::string& text, int scale);
/// Draws `text` with its top-left corner at (x, y); a character the font lacks is a
/// filled box. Pixels outside the image are skipped.
void draw_text(Image& image, int x, int y, const std::string& text, int scale, Rgb colour);
/// Blends `colour` over the rectangle with opacity `alpha` in [0, 1] (clipped to the image).
void fill_rect(Image& image, const PixelRect& rect, Rgb colour, double alpha = 1.0);

/// "t = 1.234 s" (3 decimals) and "z = +4.9 mm" (1 decimal, sign always shown).
std::string time_label(double t_s);
std::string displacement_label(double z_m);
/// The half-width of the bar [m]: 1, 2 or 5 times a power of ten in mm, at least `peak_m`
/// (at least 1 mm).
double bar_range(double peak_m);

struct FrameStamp {
  double time = 0;        ///< [s]
  double platform_z = 0;  ///< [m] the platform's displacement (+Z, the subject's right)
  double bar_range = 0;   ///< [m] half-width of the bar (bar_range()); 0: no bar
  /// +1: +Z grows the bar to the right of the image, -1: to the left (where +Z points in
  /// the view: the front camera sees the subject's right on the image's left).
  int bar_direction = 1;
};

/// The box the stamp covers, at the top-left corner (scale 3 on 1280 x 720, 2 below 900 px).
PixelRect frame_stamp_rect(const Image& image, const FrameStamp& stamp);
/// Draws the stamp: a dark translucent box, the two labels in white, and under them the
/// bar: a centre mark, the displacement filled from the centre in orange, the range as
/// "R mm" at its end.
void draw_frame_stamp(Image& image, const FrameStamp& stamp);

}  // namespace vibwalk::render
