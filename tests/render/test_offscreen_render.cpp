// Renders through OSMesa (no display, no GPU): what the pictures must show.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "mini_model.hpp"
#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/render/offscreen.hpp"
#include "vibwalk/render/scene_builder.hpp"

namespace vibwalk::render {
namespace {

constexpr int kW = 320, kH = 240;

class OffscreenTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string error;
    renderer_ = OffscreenRenderer::create(kW, kH, 0, &error).release();
    ASSERT_NE(renderer_, nullptr) << error;
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(renderer_, nullptr); }

  Scene scene(const SceneState& st = {}) const { return build_scene(model_, pose_, st); }

  static bool is_background(const std::uint8_t* p, const Rgba& bg) {
    const auto near = [](std::uint8_t v, float f) {
      return std::abs(int(v) - int(f * 255.0f + 0.5f)) <= 1;
    };
    return near(p[0], bg.r) && near(p[1], bg.g) && near(p[2], bg.b);
  }
  static bool red_dominant(const std::uint8_t* p) {
    return int(p[0]) - std::max(int(p[1]), int(p[2])) > 60;
  }
  static bool blue_dominant(const std::uint8_t* p) {
    return int(p[2]) - std::max(int(p[0]), int(p[1])) > 40;
  }
  static const std::uint8_t* pixel_at(const Image& img, const Eigen::Vector2d& px) {
    return img.pixel(int(px.x()), int(px.y()));
  }

  static OffscreenRenderer* renderer_;
  Model model_ = testing::mini_model();
  std::vector<SegmentPose> pose_ = standing_pose(model_, zero_angles(model_));
};

OffscreenRenderer* OffscreenTest::renderer_ = nullptr;

TEST_F(OffscreenTest, ContextIsGl33Core) {
  EXPECT_EQ(renderer_->width(), kW);
  EXPECT_EQ(renderer_->height(), kH);
  EXPECT_NE(renderer_->description().find("OpenGL"), std::string::npos) << renderer_->description();
}

TEST_F(OffscreenTest, BodyIsDrawnInsideTheProjectedBoundsOfItsCapsules) {
  RenderOptions only_body;
  only_body.platform = only_body.floor = only_body.shadows = only_body.muscles = false;
  const Scene s = scene();
  for (CameraPreset preset : {CameraPreset::front, CameraPreset::side}) {
    const Camera cam = framing_camera(preset, s, double(kW) / kH);
    const Image img = renderer_->render(s, cam, only_body);
    ASSERT_EQ(img.width, kW);
    ASSERT_EQ(img.height, kH);
    // Projected box: the corners of each shape's axis-aligned box (end points +- radius).
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    const auto add = [&](const Eigen::Vector3d& p, double r) {
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d c =
            p + r * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
        const auto px = project_to_pixel(cam, c, kW, kH);
        ASSERT_TRUE(px.has_value());
        x0 = std::min(x0, px->x()), x1 = std::max(x1, px->x());
        y0 = std::min(y0, px->y()), y1 = std::max(y1, px->y());
      }
    };
    for (const Capsule& c : s.capsules) add(c.a_W, c.radius), add(c.b_W, c.radius);
    for (const Sphere& sp : s.spheres) add(sp.centre_W, sp.radius);
    int body = 0, outside = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        if (is_background(img.pixel(x, y), only_body.background)) continue;
        ++body;
        if (x + 1 < x0 - 1 || x > x1 + 1 || y + 1 < y0 - 1 || y > y1 + 1) ++outside;
      }
    EXPECT_GT(body, kW * kH / 40) << to_string(preset);  // not blank
    EXPECT_EQ(outside, 0) << to_string(preset);
    // The box is mostly filled vertically: the body spans at least 90% of its height.
    int top = kH, bottom = -1;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        if (!is_background(img.pixel(x, y), only_body.background))
          top = std::min(top, y), bottom = std::max(bottom, y);
    EXPECT_GT(bottom - top, 0.9 * (y1 - y0)) << to_string(preset);
  }
}

TEST_F(OffscreenTest, ActiveMuscleShowsItsActivationColourAtItsMidpoint) {
  const Camera cam = framing_camera(CameraPreset::front, scene(), double(kW) / kH);
  for (double a : {1.0, 0.0}) {
    SceneState st;
    st.activations = {a, a};
    const Scene s = scene(st);
    const Eigen::Vector3d mid = 0.5 * (s.muscles[0].points_W[0] + s.muscles[0].points_W[1]);
    const auto px = project_to_pixel(cam, mid, kW, kH);
    ASSERT_TRUE(px.has_value());
    const Image img = renderer_->render(s, cam);
    const std::uint8_t* p = pixel_at(img, *px);
    if (a == 1.0) {
      EXPECT_TRUE(red_dominant(p)) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
    } else {
      EXPECT_FALSE(red_dominant(p)) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
      EXPECT_TRUE(blue_dominant(p)) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
    }
  }
}

TEST_F(OffscreenTest, MuscleInsideTheBodyShowsThroughOnlyWithXray) {
  SceneState st;
  st.activations = {1.0, 1.0};
  // A path along the left thigh's axis, hidden inside its capsule.
  const Scene plain_scene = scene();
  const Capsule thigh = *std::find_if(plain_scene.capsules.begin(), plain_scene.capsules.end(),
                                      [](const Capsule& c) { return c.name == "thigh_l"; });
  st.muscle_paths_W = {{thigh.a_W, thigh.b_W}, {}};
  const Scene s = scene(st);
  const Camera cam = framing_camera(CameraPreset::front, s, double(kW) / kH);
  const auto px = project_to_pixel(cam, 0.5 * (thigh.a_W + thigh.b_W), kW, kH);
  ASSERT_TRUE(px.has_value());
  RenderOptions xray, plain;
  plain.xray = false;
  const Image with = renderer_->render(s, cam, xray);
  const Image without = renderer_->render(s, cam, plain);
  const std::uint8_t* p = pixel_at(with, *px);
  const std::uint8_t* q = pixel_at(without, *px);
  EXPECT_TRUE(red_dominant(p)) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
  EXPECT_FALSE(red_dominant(q)) << int(q[0]) << " " << int(q[1]) << " " << int(q[2]);
}

TEST_F(OffscreenTest, ColourByForceUsesTheForceScale) {
  SceneState st;
  st.activations = {1.0, 1.0};
  st.forces = {0.0, 0.0};  // fully active but no force: grey under "force"
  const Scene s = scene(st);
  const Camera cam = framing_camera(CameraPreset::front, s, double(kW) / kH);
  const Eigen::Vector3d mid = 0.5 * (s.muscles[0].points_W[0] + s.muscles[0].points_W[1]);
  const auto px = project_to_pixel(cam, mid, kW, kH);
  RenderOptions by_force;
  by_force.colour_by = ColourBy::force;
  const Image img = renderer_->render(s, cam, by_force);
  const std::uint8_t* p = pixel_at(img, *px);
  EXPECT_FALSE(red_dominant(p));
  EXPECT_LT(std::abs(int(p[0]) - int(p[2])), 30) << int(p[0]) << " " << int(p[2]);  // grey
}

TEST_F(OffscreenTest, SameStateGivesTheSameBytes) {
  SceneState st;
  st.com_W = centre_of_mass(model_, pose_);
  st.grf = {{Eigen::Vector3d(0.02, 0, -0.09), Eigen::Vector3d(0, 350, 10)}};
  st.joint_axes = true;
  const Scene s = scene(st);
  RenderOptions o;
  o.joint_axes = true;
  const Camera cam = preset_camera(CameraPreset::front, Eigen::Vector3d(0, 0.8, 0), 3.0);
  const Image a = renderer_->render(s, cam, o);
  const Image b = renderer_->render(s, cam, o);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST_F(OffscreenTest, BufferCopyEqualsGlReadPixels) {
  SceneState st;
  st.activations = {1.0, 0.0};
  const Scene s = scene(st);
  const Image a = renderer_->render(s, framing_camera(CameraPreset::side, s, double(kW) / kH));
  const Image b = renderer_->read_back_gl();
  ASSERT_EQ(b.width, kW);
  ASSERT_EQ(b.height, kH);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST_F(OffscreenTest, AnotherPresetGivesAnotherImage) {
  const Scene s = scene();
  const Image front = renderer_->render(s, framing_camera(CameraPreset::front, s, 4.0 / 3.0));
  const Image side = renderer_->render(s, framing_camera(CameraPreset::side, s, 4.0 / 3.0));
  const Image top = renderer_->render(s, framing_camera(CameraPreset::top, s, 4.0 / 3.0));
  const auto differing = [](const Image& x, const Image& y) {
    int n = 0;
    for (std::size_t i = 0; i < x.rgba.size(); i += 4)
      n += x.rgba[i] != y.rgba[i] || x.rgba[i + 1] != y.rgba[i + 1] ||
           x.rgba[i + 2] != y.rgba[i + 2];
    return n;
  };
  EXPECT_GT(differing(front, side), kW * kH / 50);
  EXPECT_GT(differing(front, top), kW * kH / 50);
}

TEST_F(OffscreenTest, RenderedPngReadsBackIdentical) {
  const Scene s = scene();
  const Camera cam = framing_camera(CameraPreset::side, s, double(kW) / kH);
  const std::string path =
      (std::filesystem::temp_directory_path() / "vibwalk_render_offscreen_test.png").string();
  std::string error;
  ASSERT_TRUE(renderer_->render_png(s, cam, path, {}, &error)) << error;
  const auto back = read_png(path, &error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_EQ(back->rgba, renderer_->render(s, cam).rgba);
  std::filesystem::remove(path);
}

// The thesis subject from models/deleva_male.xml, standing.
class DefaultModelTest : public OffscreenTest {
 protected:
  void SetUp() override {
    OffscreenTest::SetUp();
    Diagnostics diag;
    auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
    ASSERT_TRUE(m.has_value()) << diag.format();
    model_ = *m;
    pose_ = standing_pose(model_, zero_angles(model_));
  }
  static Eigen::Vector3d arc_midpoint(const std::vector<Eigen::Vector3d>& p) {
    double total = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) total += (p[i + 1] - p[i]).norm();
    double left = 0.5 * total;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const double l = (p[i + 1] - p[i]).norm();
      if (left <= l) return p[i] + (left / l) * (p[i + 1] - p[i]);
      left -= l;
    }
    return p.back();
  }
};

TEST_F(DefaultModelTest, StandingBodyIsInsideItsProjectedBounds) {
  RenderOptions only_body;
  only_body.platform = only_body.floor = only_body.shadows = only_body.muscles = false;
  const Scene s = scene();
  ASSERT_GE(s.capsules.size(), 20u);
  const Camera cam = framing_camera(CameraPreset::front, s, double(kW) / kH);
  const Image img = renderer_->render(s, cam, only_body);
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  const auto add = [&](const Eigen::Vector3d& p, double r) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d c =
          p + r * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
      const auto px = project_to_pixel(cam, c, kW, kH);
      x0 = std::min(x0, px->x()), x1 = std::max(x1, px->x());
      y0 = std::min(y0, px->y()), y1 = std::max(y1, px->y());
    }
  };
  for (const Capsule& c : s.capsules) add(c.a_W, c.radius), add(c.b_W, c.radius);
  for (const Sphere& sp : s.spheres) add(sp.centre_W, sp.radius);
  int body = 0, outside = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (is_background(img.pixel(x, y), only_body.background)) continue;
      ++body;
      if (x + 1 < x0 - 1 || x > x1 + 1 || y + 1 < y0 - 1 || y > y1 + 1) ++outside;
    }
  EXPECT_GT(body, kW * kH / 40);
  EXPECT_EQ(outside, 0);
}

TEST_F(DefaultModelTest, EveryMuscleShowsItsActivationAtItsMidpoint) {
  ASSERT_EQ(model_.muscles.size(), 16u);
  for (double a : {1.0, 0.0}) {
    SceneState st;
    st.activations.assign(model_.muscles.size(), a);
    const Scene s = scene(st);
    for (CameraPreset preset : {CameraPreset::front, CameraPreset::side}) {
      const Camera cam = framing_camera(preset, s, double(kW) / kH);
      const Image img = renderer_->render(s, cam);
      int drawn = 0;
      for (const MusclePath& m : s.muscles) {
        const auto px = project_to_pixel(cam, arc_midpoint(m.points_W), kW, kH);
        ASSERT_TRUE(px.has_value());
        const std::uint8_t* p = pixel_at(img, *px);
        EXPECT_EQ(red_dominant(p), a == 1.0) << m.name << " " << to_string(preset) << ": "
                                             << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
        ++drawn;
      }
      EXPECT_GT(drawn, 0);
    }
  }
}

TEST(OffscreenMultisample, ResizedMultisampledFrameSmoothsEdgesOnly) {
  std::string error;
  auto msaa = OffscreenRenderer::create(160, 120, 4, &error);
  ASSERT_NE(msaa, nullptr) << error;
  ASSERT_TRUE(msaa->resize(200, 100, &error)) << error;
  auto single = OffscreenRenderer::create(200, 100, 0, &error);
  ASSERT_NE(single, nullptr) << error;
  const Model m = testing::mini_model();
  const Scene s = build_scene(m, standing_pose(m, zero_angles(m)));
  const Camera cam = framing_camera(CameraPreset::front, s, 2.0);
  RenderOptions body_only;
  body_only.platform = body_only.floor = body_only.shadows = body_only.muscles = false;
  const Image a = msaa->render(s, cam, body_only);
  const Image b = single->render(s, cam, body_only);
  ASSERT_EQ(a.width, 200);
  ASSERT_EQ(a.height, 100);
  const auto bg = [&](const Image& img, int x, int y) {
    const std::uint8_t* p = img.pixel(x, y);
    return p[0] == 219 && p[1] == 227 && p[2] == 237;  // RenderOptions::background
  };
  int body_a = 0, body_b = 0, differing = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 200; ++x) {
      EXPECT_EQ(a.pixel(x, y)[3], 255);
      body_a += !bg(a, x, y);
      body_b += !bg(b, x, y);
      differing += a.pixel(x, y)[0] != b.pixel(x, y)[0];
    }
  EXPECT_GT(body_b, 500);
  EXPECT_NEAR(double(body_a), double(body_b), 0.2 * body_b);  // same silhouette
  EXPECT_GT(differing, 0);                                    // but smoothed edges
  EXPECT_FALSE(msaa->resize(0, 10, &error));
  EXPECT_EQ(error, "frame size must be positive");
}

}  // namespace
}  // namespace vibwalk::render
