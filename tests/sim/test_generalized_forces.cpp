// generalized_forces: each joint coordinate's generalized force from point forces and
// segment torques, summed over subtrees in one pass, against the sum over every load of its
// moment about the joint's pivot (the definition), on the full body at a random pose.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/physics/joint_angles.hpp"
#include "vibwalk/sim/generalized_forces.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

TEST(GeneralizedForces, SubtreeSumsMatchEachLoadsMomentAboutThePivot) {
  Diagnostics diag;
  const auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  SimulationOptions o;
  Simulation sim(*m, o);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(sim.step()) << sim.stop_message();
  const BodyState& s = sim.state();
  // Loads on every segment: two point forces near its COM and a torque [N, m, N m].
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double scale) -> Eigen::Vector3d {
    return Eigen::Vector3d(u(rng), u(rng), u(rng)) * scale;
  };
  BodyCommands c;
  c.reset(*m);
  for (size_t seg = 0; seg < m->segments.size(); ++seg) {
    const Eigen::Vector3d com = s.segments[seg].pose.p_W;
    for (int k = 0; k < 2; ++k) c.add_force(static_cast<int>(seg), com + vec(0.1), vec(300));
    c.add_torque(static_cast<int>(seg), vec(20));
  }
  const JointSubtrees subtrees(*m);
  const std::vector<std::vector<double>> q = generalized_forces(*m, subtrees, s, c);
  int checked = 0;
  for (size_t j = 0; j < m->joints.size(); ++j) {
    const Joint& joint = m->joints[j];
    if (joint.dof() == 0) continue;
    const int p = joint.parent_index >= 0 ? joint.parent_index : m->segment_index(joint.parent);
    const SegmentPose& P = s.segments[static_cast<size_t>(p)].pose;
    const Eigen::Vector3d pivot = P.point_W(joint.position);
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    double largest = 0;
    for (const PointForce& f : c.forces)
      if (subtrees.moves_with(static_cast<int>(j), f.segment)) {
        moment += (f.point_W - pivot).cross(f.force_W);
        largest = std::max(largest, (f.point_W - pivot).cross(f.force_W).norm());
      }
    for (const SegmentTorque& t : c.torques)
      if (subtrees.moves_with(static_cast<int>(j), t.segment)) moment += t.torque_W;
    std::vector<double> angles;
    for (const CoordinateState& cs : s.joints[j]) angles.push_back(cs.angle);
    const CoordinateJacobian J = coordinate_jacobian(joint, angles);
    const Eigen::VectorXd expected = J.transpose() * (P.R_WB.transpose() * moment);
    for (size_t i = 0; i < joint.coords.size(); ++i) {
      EXPECT_NEAR(q[j][i], expected[static_cast<Eigen::Index>(i)], 1e-12 * largest)
          << joint.name << " " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
  // A load on the root moves no joint: the joints' forces without the pelvis's loads are
  // the same (the pelvis is every joint's parent side).
  BodyCommands rootless = c;
  rootless.forces.clear();
  rootless.torques.clear();
  for (const PointForce& f : c.forces)
    if (f.segment != 0) rootless.forces.push_back(f);
  for (const SegmentTorque& t : c.torques)
    if (t.segment != 0) rootless.torques.push_back(t);
  const std::vector<std::vector<double>> q2 = generalized_forces(*m, subtrees, s, rootless);
  for (size_t j = 0; j < m->joints.size(); ++j)
    for (size_t i = 0; i < q[j].size(); ++i) EXPECT_NEAR(q2[j][i], q[j][i], 1e-9) << j;
}
