// The frames' stamp drawn into the image: labels, font, bar scale and direction.
#include <gtest/gtest.h>

#include "vibwalk/render/overlay.hpp"

namespace vibwalk::render {
namespace {

Image grey(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(std::size_t(w) * h * 4, 128);
  return img;
}

bool is(const Image& img, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const auto* p = img.pixel(x, y);
  return p[0] == r && p[1] == g && p[2] == b;
}

TEST(Overlay, Labels) {
  EXPECT_EQ(time_label(1.2345), "t = 1.234 s");  // %.3f rounds the double 1.2345 down
  EXPECT_EQ(time_label(0), "t = 0.000 s");
  EXPECT_EQ(displacement_label(0.0049), "z = +4.9 mm");
  EXPECT_EQ(displacement_label(-0.0123), "z = -12.3 mm");
  EXPECT_EQ(displacement_label(-1e-6), "z = +0.0 mm");  // no "-0.0"
  for (char c : time_label(12.5) + displacement_label(-0.05) + "5 mm") EXPECT_TRUE(font_has(c));
  EXPECT_FALSE(font_has('x'));
}

TEST(Overlay, BarRangeIsANiceNumberAtLeastThePeak) {
  EXPECT_DOUBLE_EQ(bar_range(0), 0.001);
  EXPECT_DOUBLE_EQ(bar_range(0.005), 0.005);
  EXPECT_DOUBLE_EQ(bar_range(0.0051), 0.01);
  EXPECT_DOUBLE_EQ(bar_range(0.02), 0.02);
  EXPECT_DOUBLE_EQ(bar_range(0.03), 0.05);
  EXPECT_DOUBLE_EQ(bar_range(-0.07), 0.1);
}

TEST(Overlay, TextPixels) {
  Image img = grey(40, 12);
  EXPECT_EQ(text_width("10", 1), 11);
  draw_text(img, 1, 1, "1", 1, {255, 255, 255});
  // "1": the top row of its glyph is ..#.. , the bottom row .###.
  EXPECT_TRUE(is(img, 1 + 2, 1, 255, 255, 255));
  EXPECT_TRUE(is(img, 1 + 1, 1, 128, 128, 128));
  EXPECT_TRUE(is(img, 1 + 1, 7, 255, 255, 255));
  EXPECT_TRUE(is(img, 1 + 3, 7, 255, 255, 255));
  // Outside the image: clipped, no crash.
  draw_text(img, 35, 8, "888", 2, {0, 0, 0});
  draw_text(img, -20, -20, "888", 3, {0, 0, 0});
}

TEST(Overlay, TheStampDrawsInItsBoxOnly) {
  Image img = grey(1280, 720);
  FrameStamp s;
  s.time = 1.234;
  s.platform_z = 0.0049;
  s.bar_range = 0.005;
  const PixelRect box = frame_stamp_rect(img, s);
  EXPECT_EQ(box.x, 12);
  EXPECT_EQ(box.y, 12);
  EXPECT_GT(box.w, 200);
  EXPECT_LT(box.w, 400);
  draw_frame_stamp(img, s);
  long changed_outside = 0, white = 0, orange = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const bool in = x >= box.x && x < box.x + box.w && y >= box.y && y < box.y + box.h;
      if (!in) changed_outside += !is(img, x, y, 128, 128, 128);
      if (in) white += is(img, x, y, 255, 255, 255);
      if (in) orange += is(img, x, y, 255, 150, 40);
    }
  EXPECT_EQ(changed_outside, 0);
  EXPECT_GT(white, 1000);
  // 4.9 of 5 mm: the bar is almost half the track (80 * 3 / 2 = 120 px), 5 * 3 px high.
  EXPECT_GT(orange, 110 * 15);
  EXPECT_LT(orange, 125 * 15);
}

TEST(Overlay, TheBarGrowsTowardPlusZInTheView) {
  FrameStamp s;
  s.platform_z = 0.004;
  s.bar_range = 0.005;
  const auto orange_mean_x = [&](int direction) {
    Image img = grey(1280, 720);
    s.bar_direction = direction;
    draw_frame_stamp(img, s);
    double sum = 0;
    long n = 0;
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 600; ++x)
        if (is(img, x, y, 255, 150, 40)) {
          sum += x;
          ++n;
        }
    return n ? sum / n : 0.0;
  };
  const PixelRect box = frame_stamp_rect(grey(1280, 720), s);
  const double centre = box.x + 3 * 3 + 120;
  EXPECT_GT(orange_mean_x(1), centre);
  EXPECT_LT(orange_mean_x(-1), centre);
}

}  // namespace
}  // namespace vibwalk::render
