#include <gtest/gtest.h>

#include "mini_model.hpp"
#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/render/render_options.hpp"
#include "vibwalk/render/scene_builder.hpp"

namespace vibwalk::render {
namespace {

class SceneBuilderTest : public ::testing::Test {
 protected:
  Model model_ = testing::mini_model();
  std::vector<SegmentPose> pose_ = standing_pose(model_, zero_angles(model_));
};

TEST_F(SceneBuilderTest, OneShapePerSegmentAtItsEnds) {
  const Scene s = build_scene(model_, pose_);
  ASSERT_EQ(s.capsules.size() + s.spheres.size(), model_.segments.size());
  ASSERT_EQ(s.spheres.size(), 2u);  // the heels
  for (const Capsule& c : s.capsules) {
    const int i = model_.segment_index(c.name);
    ASSERT_GE(i, 0) << c.name;
    const Segment& seg = model_.segments[std::size_t(i)];
    EXPECT_TRUE(c.a_W.isApprox(pose_[std::size_t(i)].point_W(seg.proximal()))) << c.name;
    EXPECT_TRUE(c.b_W.isApprox(pose_[std::size_t(i)].point_W(seg.distal()))) << c.name;
    EXPECT_DOUBLE_EQ(c.radius, seg.radius);
  }
  // Standing: the lowest shape touches the platform top, y = 0.
  Eigen::Vector3d lo, hi;
  ASSERT_TRUE(body_bounds(s, lo, hi));
  EXPECT_NEAR(lo.y(), 0.0, 1e-12);
}

TEST_F(SceneBuilderTest, MusclePathsFromTheModelPointsAndStateValues) {
  SceneState st;
  st.activations = {1.0, 0.25};
  st.forces = {3000.0, 0.0};
  const Scene s = build_scene(model_, pose_, st);
  ASSERT_EQ(s.muscles.size(), 2u);
  const Muscle& vas = model_.muscles[0];
  const MusclePath& p = s.muscles[0];
  EXPECT_EQ(p.name, "VAS_L");
  ASSERT_EQ(p.points_W.size(), 2u);
  EXPECT_TRUE(p.points_W[0].isApprox(
      pose_[std::size_t(vas.points[0].segment_index)].point_W(vas.points[0].at)));
  EXPECT_DOUBLE_EQ(p.activation, 1.0);
  EXPECT_DOUBLE_EQ(s.muscles[1].activation, 0.25);
  EXPECT_DOUBLE_EQ(muscle_value(p, ColourBy::force), 0.5);  // 3000 N of 6000 N
}

TEST_F(SceneBuilderTest, DefaultsAndGivenPaths) {
  SceneState st;
  st.muscle_paths_W = {
      {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0.5, 0), Eigen::Vector3d(0.1, 0.2, 0)}, {}};
  const Scene s = build_scene(model_, pose_, st);
  ASSERT_EQ(s.muscles.size(), 1u);  // the second muscle has an empty path
  EXPECT_EQ(s.muscles[0].points_W.size(), 3u);
  EXPECT_DOUBLE_EQ(s.muscles[0].activation, model_.constants.a_min);
  EXPECT_FALSE(s.com_W.has_value());
  EXPECT_TRUE(s.grf.empty());
  EXPECT_TRUE(s.joint_axes.empty());
}

TEST_F(SceneBuilderTest, PlatformComGrfAndJointAxes) {
  SceneState st;
  st.platform_offset_W = Eigen::Vector3d(0, 0, 0.03);
  st.com_W = centre_of_mass(model_, pose_);
  st.grf = {{Eigen::Vector3d(0.05, 0, -0.09), Eigen::Vector3d(0, 500, 20)}};
  st.joint_axes = true;
  SceneStyle style;
  style.grf_scale = 0.002;
  const Scene s = build_scene(model_, pose_, st, style);
  ASSERT_TRUE(s.platform.has_value());
  EXPECT_TRUE(s.platform->centre_W.isApprox(Eigen::Vector3d(0, -0.025, 0.03)));
  EXPECT_DOUBLE_EQ(s.shadow_plane_y, 0.0);
  ASSERT_TRUE(s.floor.has_value());
  EXPECT_DOUBLE_EQ(s.floor->y, -0.05);
  ASSERT_EQ(s.grf.size(), 1u);
  EXPECT_TRUE(s.grf[0].vector_W.isApprox(Eigen::Vector3d(0, 1.0, 0.04)));
  ASSERT_TRUE(s.com_W.has_value());
  std::size_t coords = 0;
  for (const Joint& j : model_.joints) coords += j.coords.size();
  EXPECT_EQ(s.joint_axes.size(), coords);
  // The knee's flexion axis sits at the thigh's distal end, along Z.
  const int knee = model_.joint_index("knee_l");
  std::size_t k = 0;
  for (int j = 0; j < knee; ++j) k += model_.joints[std::size_t(j)].coords.size();
  const Segment& thigh = model_.segments[std::size_t(model_.segment_index("thigh_l"))];
  EXPECT_TRUE(s.joint_axes[k].origin_W.isApprox(
      pose_[std::size_t(model_.segment_index("thigh_l"))].point_W(thigh.distal())));
  EXPECT_TRUE(s.joint_axes[k].vector_W.normalized().isApprox(Eigen::Vector3d::UnitZ()));
}

}  // namespace
}  // namespace vibwalk::render
