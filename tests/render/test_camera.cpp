#include <gtest/gtest.h>

#include "vibwalk/render/camera.hpp"
#include "vibwalk/render/scene.hpp"

namespace vibwalk::render {
namespace {

TEST(Camera, TargetProjectsToTheImageCentre) {
  for (CameraPreset p : {CameraPreset::front, CameraPreset::side, CameraPreset::top}) {
    const Camera c = preset_camera(p, Eigen::Vector3d(0.1, 0.9, -0.2), 3.0);
    const auto px = project_to_pixel(c, c.target, 640, 480);
    ASSERT_TRUE(px.has_value());
    EXPECT_NEAR(px->x(), 320.0, 1e-4) << to_string(p);
    EXPECT_NEAR(px->y(), 240.0, 1e-4) << to_string(p);
    EXPECT_NEAR((c.eye() - c.target).norm(), 3.0, 1e-12);
  }
}

TEST(Camera, PresetsLookFromFrontSideAndAbove) {
  const Eigen::Vector3d t(0, 1, 0);
  EXPECT_GT(preset_camera(CameraPreset::front, t, 3).eye().x(), 2.9);
  EXPECT_GT(preset_camera(CameraPreset::side, t, 3).eye().z(), 2.9);
  EXPECT_GT(preset_camera(CameraPreset::top, t, 3).eye().y(), 3.9);
  EXPECT_EQ(camera_preset_from_string("side"), CameraPreset::side);
  EXPECT_FALSE(camera_preset_from_string("back").has_value());
}

TEST(Camera, UpIsUpAndRightIsRightInTheFrontView) {
  // From the front (eye on +X), the subject's right (+Z) appears on the image's left.
  const Camera c = preset_camera(CameraPreset::front, Eigen::Vector3d(0, 1, 0), 3.0);
  const auto centre = project_to_pixel(c, Eigen::Vector3d(0, 1, 0), 400, 400);
  const auto above = project_to_pixel(c, Eigen::Vector3d(0, 1.5, 0), 400, 400);
  const auto right = project_to_pixel(c, Eigen::Vector3d(0, 1, 0.5), 400, 400);
  ASSERT_TRUE(centre && above && right);
  EXPECT_LT(above->y(), centre->y());
  EXPECT_LT(right->x(), centre->x());
}

TEST(Camera, OrbitClampsPitchAndZoomScalesDistance) {
  Camera c;
  c.orbit(10, 200);
  EXPECT_DOUBLE_EQ(c.pitch_deg, 89.0);
  const double d = c.distance;
  c.zoom(0.5);
  EXPECT_DOUBLE_EQ(c.distance, 0.5 * d);
  const Eigen::Vector3d before = c.target;
  c.pan(0.1, 0.0);
  EXPECT_NEAR((c.target - before).norm(), 0.1 * c.distance, 1e-12);
  EXPECT_NEAR((c.target - before).y(), 0.0, 1e-12);  // screen right is horizontal
}

TEST(Camera, FramingCameraSeesTheWholeBody) {
  Scene s;
  s.capsules.push_back({Eigen::Vector3d(0, 0.1, 0), Eigen::Vector3d(0, 1.7, 0), 0.1, {}, ""});
  for (CameraPreset p : {CameraPreset::front, CameraPreset::side, CameraPreset::top}) {
    const Camera c = framing_camera(p, s, 16.0 / 9.0);
    for (double y : {0.0, 1.8}) {
      const auto px = project_to_pixel(c, Eigen::Vector3d(0, y, 0), 1280, 720);
      ASSERT_TRUE(px.has_value());
      EXPECT_GT(px->y(), 0.0);
      EXPECT_LT(px->y(), 720.0);
    }
  }
}

}  // namespace
}  // namespace vibwalk::render
