// Picking: rays through pixels, ray-capsule and ray-sphere hits, segment picks.
#include <gtest/gtest.h>

#include "picking.hpp"
#include "vibwalk/model/loader.hpp"

namespace vibwalk::app {
namespace {

TEST(Picking, RayCapsuleAndSphereHits) {
  Ray r;
  r.origin_W = Eigen::Vector3d(1, 0.2, 0);
  r.dir_W = -Eigen::Vector3d::UnitX();
  const Eigen::Vector3d a(0, -0.5, 0), b(0, 0.5, 0);
  ASSERT_TRUE(ray_capsule(r, a, b, 0.1));
  EXPECT_NEAR(*ray_capsule(r, a, b, 0.1), 0.9, 1e-12);  // cylinder side
  r.origin_W = Eigen::Vector3d(1, 0.55, 0);             // end cap: sphere at b
  EXPECT_NEAR(*ray_capsule(r, a, b, 0.1), 1.0 - std::sqrt(0.01 - 0.0025), 1e-12);
  r.origin_W = Eigen::Vector3d(1, 0.65, 0);  // above the cap
  EXPECT_FALSE(ray_capsule(r, a, b, 0.1));
  r.origin_W = Eigen::Vector3d(-1, 0, 0);  // pointing away
  EXPECT_FALSE(ray_capsule(r, a, b, 0.1));
  r.origin_W = Eigen::Vector3d(2, 0, 0);
  EXPECT_NEAR(*ray_sphere(r, Eigen::Vector3d(0, 0, 0), 0.5), 1.5, 1e-12);
}

TEST(Picking, RayThroughAProjectedPointPassesThroughIt) {
  render::Camera cam;
  cam.yaw_deg = 35;
  cam.pitch_deg = 20;
  const Eigen::Vector3d p(0.1, 1.2, -0.15);
  const auto px = render::project_to_pixel(cam, p, 1280, 720);
  ASSERT_TRUE(px);
  const Ray r = mouse_ray(cam, px->x(), px->y(), 1280, 720);
  EXPECT_NEAR((r.origin_W - cam.eye()).norm(), 0.0, 1e-9);
  const Eigen::Vector3d to_p = p - r.origin_W;
  EXPECT_NEAR((to_p - to_p.dot(r.dir_W) * r.dir_W).norm(), 0.0, 1e-5);
}

TEST(Picking, PicksTheSegmentUnderTheMouse) {
  Diagnostics diag;
  const auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  const auto pose = standing_pose(*m, zero_angles(*m));
  render::Camera cam;  // in front, looking at the body
  cam.yaw_deg = 0;
  cam.pitch_deg = 0;
  for (const char* name : {"head", "thigh_l", "shank_r", "forearm_r"}) {
    const int s = m->segment_index(name);
    const auto px = render::project_to_pixel(cam, pose[size_t(s)].p_W, 1280, 720);
    ASSERT_TRUE(px);
    const auto hit = pick_segment(*m, pose, mouse_ray(cam, px->x(), px->y(), 1280, 720));
    ASSERT_TRUE(hit) << name;
    EXPECT_EQ(m->segments[size_t(hit->segment)].name, name);
    EXPECT_NEAR((pose[size_t(s)].point_W(hit->p_B) - hit->p_W).norm(), 0.0, 1e-12);
  }
  const auto px = render::project_to_pixel(cam, Eigen::Vector3d(0, 2.5, 0), 1280, 720);
  ASSERT_TRUE(px);
  EXPECT_FALSE(pick_segment(*m, pose, mouse_ray(cam, px->x(), px->y(), 1280, 720)));
}

TEST(Picking, DragSpringForce) {
  DragSpring d;
  d.stiffness = 1000;
  d.damping = 10;
  d.max_force = 150;
  BodyState st;
  st.segments.resize(1);
  st.segments[0].v_W = Eigen::Vector3d(0, 0, 1);
  BodyCommands cmd;
  d.apply(0, 1e-3, st, cmd);
  EXPECT_TRUE(cmd.forces.empty());  // inactive
  d.grab(0, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.1, 0.1, 0));
  d.apply(0, 1e-3, st, cmd);
  ASSERT_EQ(cmd.forces.size(), 1u);
  EXPECT_NEAR((cmd.forces[0].force_W - Eigen::Vector3d(0, 100, -10)).norm(), 0, 1e-12);
  EXPECT_NEAR((cmd.forces[0].point_W - Eigen::Vector3d(0.1, 0, 0)).norm(), 0, 1e-12);
  d.move(Eigen::Vector3d(0.1, 1.0, 0));  // 1000 N: capped at 150
  d.apply(0, 1e-3, st, cmd);
  EXPECT_NEAR(cmd.forces.back().force_W.norm(), 150, 1e-9);
}

}  // namespace
}  // namespace vibwalk::app
