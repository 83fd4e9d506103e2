#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "meshes.hpp"

namespace vibwalk::render {
namespace {

// Every triangle must be counter-clockwise seen from outside: its geometric normal
// (with the capsule stretch applied) points the same way as its vertex normals.
void expect_outward_winding(const MeshData& m, float half_length) {
  const auto pos = [&](std::uint32_t i) {
    const float* v = &m.vertices[std::size_t(i) * MeshData::kFloatsPerVertex];
    return Eigen::Vector3f(v[0], v[1] + v[6] * half_length, v[2]);
  };
  const auto nrm = [&](std::uint32_t i) {
    const float* v = &m.vertices[std::size_t(i) * MeshData::kFloatsPerVertex];
    return Eigen::Vector3f(v[3], v[4], v[5]);
  };
  int checked = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const auto a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const Eigen::Vector3f g = (pos(b) - pos(a)).cross(pos(c) - pos(a));
    if (g.norm() < 1e-7f) continue;  // degenerate triangles at the poles
    EXPECT_GT(g.dot(nrm(a) + nrm(b) + nrm(c)), 0.0f) << "triangle " << t / 3;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(Meshes, CapsuleConeAndCubeWindOutward) {
  expect_outward_winding(capsule_mesh(), 0.0f);
  expect_outward_winding(capsule_mesh(), 0.7f);
  expect_outward_winding(cone_mesh(), 0.0f);
  expect_outward_winding(cube_mesh(), 0.0f);
}

TEST(Meshes, CapsuleVerticesLieOnTheUnitSphere) {
  const MeshData m = capsule_mesh(16, 6);
  for (int i = 0; i < m.vertex_count(); ++i) {
    const float* v = &m.vertices[std::size_t(i) * MeshData::kFloatsPerVertex];
    EXPECT_NEAR(Eigen::Vector3f(v[0], v[1], v[2]).norm(), 1.0f, 1e-6f);
    EXPECT_TRUE(v[6] == 1.0f || v[6] == -1.0f);
    EXPECT_GE(v[1] * v[6], -1e-6f);  // upper half moves up, lower half down
  }
}

TEST(Meshes, GridHasTwoLinesPerStep) {
  const MeshData g = grid_mesh(4);
  EXPECT_TRUE(g.lines);
  EXPECT_EQ(g.indices.size(), 2u * 2u * 9u);
}

}  // namespace
}  // namespace vibwalk::render
