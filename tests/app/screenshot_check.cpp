// Checks a screenshot of the vibwalk window (1280 x 720): the ImGui panels' opaque window
// background (the dark style's WindowBg, 0.06 -> 15/255) fills much of the left panel
// (x < 370) and, with the plot frames, of the plots panel (bottom right, 430 x 360), the
// 3D view between them
// shows the renderer's background and body-coloured pixels (skin 0.80, 0.72, 0.62 lit); the
// plots draw tick marks on their axes.
// Exit 0 if all hold, 1 with the reason otherwise.
#include <stb_image.h>

#include <cstdio>
#include <cstdlib>

namespace {

struct Png {
  int w = 0, h = 0;
  unsigned char* p = nullptr;
  const unsigned char* at(int x, int y) const { return p + (size_t(y) * w + x) * 4; }
};

bool panel_bg(const unsigned char* c) {
  return std::abs(c[0] - 15) <= 2 && std::abs(c[1] - 15) <= 2 && std::abs(c[2] - 15) <= 2;
}
// The dark style's FrameBg (0.16, 0.29, 0.48, 0.54) over the opaque WindowBg: widget
// and plot frames.
bool panel_frame(const unsigned char* c) {
  return std::abs(c[0] - 29) <= 3 && std::abs(c[1] - 47) <= 3 && std::abs(c[2] - 73) <= 3;
}
// The time plots' own background (src/app/time_plot.cpp, 18, 18, 24) and their tick marks
// (kTickColour, 235, 200, 60: a colour nothing else in the window has).
bool plot_bg(const unsigned char* c) {
  return std::abs(c[0] - 18) <= 2 && std::abs(c[1] - 18) <= 2 && std::abs(c[2] - 24) <= 2;
}
bool tick_colour(const unsigned char* c) {
  return std::abs(c[0] - 235) <= 6 && std::abs(c[1] - 200) <= 6 && std::abs(c[2] - 60) <= 6;
}
bool panel_pixel(const unsigned char* c) {
  return panel_bg(c) || panel_frame(c) || plot_bg(c);
}
bool body_colour(const unsigned char* c) {
  const double r = c[0], g = c[1], b = c[2];
  return r >= 60 && g >= 0.82 * r && g <= 0.96 * r && b >= 0.62 * r && b <= 0.86 * r;
}
double fraction(const Png& img, int x0, int y0, int x1, int y1, bool (*pred)(const unsigned char*),
                long* count = nullptr) {
  long n = 0, all = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++all) n += pred(img.at(x, y)) ? 1 : 0;
  if (count) *count = n;
  return all ? double(n) / all : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: app_screenshot_check FILE.png\n");
    return 2;
  }
  Png img;
  int channels = 0;
  img.p = stbi_load(argv[1], &img.w, &img.h, &channels, 4);
  if (!img.p) {
    std::fprintf(stderr, "%s: cannot read the PNG\n", argv[1]);
    return 1;
  }
  int failures = 0;
  const auto check = [&](bool ok, const char* what, double value) {
    std::printf("%-48s %10.4f  %s\n", what, value, ok ? "ok" : "FAILED");
    failures += ok ? 0 : 1;
  };
  check(img.w == 1280 && img.h == 720, "size 1280 x 720 (width)", img.w);
  if (failures) return 1;
  const int panel_w = 370, plots_w = 430, plots_h = 360;
  const double left = fraction(img, 5, 5, panel_w - 5, img.h - 5, panel_bg);
  check(left > 0.3, "left panel: WindowBg fraction", left);
  const double plots =
      fraction(img, img.w - plots_w + 5, img.h - plots_h + 5, img.w - 5, img.h - 5, panel_pixel);
  check(plots > 0.6, "plots panel: WindowBg + FrameBg + plot fraction", plots);
  long ticks = 0;
  fraction(img, img.w - plots_w + 5, img.h - plots_h + 5, img.w - 5, img.h - 5, tick_colour,
           &ticks);
  // Every tick mark is 2 x 6 px (0.5 font heights); more than 50 px means at least five of
  // them on the three plots (99 seen after 30 frames, 156 after 120).
  check(ticks > 50, "plots panel: tick-mark pixels", double(ticks));
  const double plots_bg =
      fraction(img, img.w - plots_w + 5, img.h - plots_h + 5, img.w - 5, img.h - 5, panel_bg);
  check(plots_bg > 0.05, "plots panel: WindowBg fraction", plots_bg);
  long body = 0;
  fraction(img, panel_w + 5, 0, img.w - plots_w - 5, img.h, body_colour, &body);
  check(body > 3000, "3D view: body-coloured pixels", double(body));
  const double view_bg = fraction(img, panel_w + 5, 0, img.w - 5, 40, [](const unsigned char* c) {
    return std::abs(c[0] - 219) <= 4 && std::abs(c[1] - 227) <= 4 && std::abs(c[2] - 237) <= 4;
  });
  check(view_bg > 0.5, "3D view: background fraction of the top rows", view_bg);
  stbi_image_free(img.p);
  return failures ? 1 : 0;
}
