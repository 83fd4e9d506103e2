// The scenario key test.sagittal_plane (issue 16's "a walker with its frontal plane held
// first") on models/scenarios/walking.xml: pushed sideways, the held pelvis keeps its lateral
// position, roll and yaw; its forward and vertical motion stays that of the free walker; off,
// the run is the one without the key; and the bad inputs' messages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "stand_runner.hpp"
#include "vibwalk/setup/run.hpp"

namespace vibwalk {
namespace {

const char* kWalking = "models/scenarios/walking.xml";
constexpr double kDeg = M_PI / 180.0;

struct PelvisTrack {
  double max_z = 0, max_roll = 0, max_yaw = 0;  ///< [m], [rad] largest changes from t = 0
  std::vector<Eigen::Vector3d> com;             ///< the COM every 10 ms
  std::vector<BodyState> states;                ///< every substep's state (compare runs)
};

PelvisTrack run_walking(const std::vector<std::string>& extra, double duration,
                        bool keep_states = false, Eigen::Vector3d* max_hold = nullptr) {
  std::vector<std::string> sets = {"duration=" + format_double(duration), "record.channels=time",
                                   "fall.stop=false"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  setup::Run run(test::compile_or_throw(kWalking, sets));
  run.begin();
  PelvisTrack t;
  const int root = 0;  // the sacrum, Bullet's base
  const SegmentPose p0 = run.simulation().state().segments[root].pose;
  int n = 0;
  while (run.simulation().time() < duration - 1e-9) {
    EXPECT_TRUE(run.step());
    const BodyState& s = run.simulation().state();
    const SegmentPose& p = s.segments[root].pose;
    // World Z carried by the pelvis' rotation since t = 0: a roll a takes it to
    // (0, -sin a, cos a), a yaw b to (sin b, 0, cos b), a pitch keeps it.
    const Eigen::Vector3d e = p.R_WB * p0.R_WB.transpose() * Eigen::Vector3d::UnitZ();
    t.max_z = std::max(t.max_z, std::fabs(p.p_W.z() - p0.p_W.z()));
    t.max_roll = std::max(t.max_roll, std::fabs(std::atan2(-e.y(), e.z())));
    t.max_yaw = std::max(t.max_yaw, std::fabs(std::atan2(e.x(), e.z())));
    if (++n % 10 == 0) t.com.push_back(s.com_W);
    if (keep_states) t.states.push_back(s);
    if (max_hold) *max_hold = max_hold->cwiseMax(s.sagittal_hold.cwiseAbs());
  }
  return t;
}

TEST(SagittalPlane, HoldsThePelvisOfAWalkerPushedSideways) {
  const std::vector<std::string> push = {"initial.root.vz=0.3"};  // [m/s] to the right
  const PelvisTrack free = run_walking(push, 0.5);
  const PelvisTrack held = run_walking({"initial.root.vz=0.3", "test.sagittal_plane=true"}, 1.0);
  // Free, the push carries the pelvis sideways and it rolls and turns as the walker falls.
  EXPECT_GT(free.max_z, 0.1);
  EXPECT_GT(free.max_roll, 3 * kDeg);
  double dx = 0, dy = 0;
  const PelvisTrack unpushed = run_walking({}, 0.3);
  for (size_t k = 0; k < unpushed.com.size(); ++k) {
    dx = std::max(dx, std::fabs(held.com[k].x() - unpushed.com[k].x()));
    dy = std::max(dy, std::fabs(held.com[k].y() - unpushed.com[k].y()));
  }
  std::printf(
      "free: lateral %.3f m, roll %.2f deg; held: lateral %.3e m, roll %.3e deg, "
      "yaw %.3e deg; COM vs the unpushed free walker over 0.3 s: x %.4f m, y %.4f m\n",
      free.max_z, free.max_roll / kDeg, held.max_z, held.max_roll / kDeg, held.max_yaw / kDeg, dx,
      dy);
  // Held: within 10 um and 0.01 deg over the second (measured 1.2 um, 0.0013 and 0.0024 deg:
  // the rows are solved with the contacts by Bullet's iterations, 50 a substep).
  EXPECT_LT(held.max_z, 1e-5);
  EXPECT_LT(held.max_roll, 0.01 * kDeg);
  EXPECT_LT(held.max_yaw, 0.01 * kDeg);
  // Forward and vertical: the free walker's without the push:
  // the COM's paths agree within 1 cm over the first 0.3 s (measured 2.1 mm forward, 6.1 mm
  // vertical).
  for (size_t k = 0; k < unpushed.com.size(); ++k) {
    EXPECT_NEAR(held.com[k].x(), unpushed.com[k].x(), 0.01) << k;
    EXPECT_NEAR(held.com[k].y(), unpushed.com[k].y(), 0.01) << k;
  }
  // and it does move forward (walking.xml's 0.75 m/s start): at least 0.15 m in 0.3 s
  // (measured 0.206 m).
  EXPECT_GT(held.com[29].x() - held.com[0].x(), 0.15);
}

TEST(SagittalPlane, OffIsTheRunWithoutTheKey) {
  const PelvisTrack a = run_walking({}, 0.2, true);
  const PelvisTrack b = run_walking({"test.sagittal_plane=false"}, 0.2, true);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (size_t k = 0; k < a.states.size(); ++k)
    for (size_t s = 0; s < a.states[k].segments.size(); ++s) {
      ASSERT_EQ(a.states[k].segments[s].pose.p_W, b.states[k].segments[s].pose.p_W);
      ASSERT_EQ(a.states[k].segments[s].v_W, b.states[k].segments[s].v_W);
    }
}

TEST(SagittalPlane, ABoundedHoldGivesWayAndReadsItsLoads) {
  // Pushed sideways at 0.3 m/s, the rigid hold carries up to 9.3 kN (measured: the push's
  // momentum removed within a few steps); bounded at 20 N and 5 N m, it gives way: the pelvis moves
  // sideways and the loads read on the channels stay within the bounds.
  Eigen::Vector3d rigid = Eigen::Vector3d::Zero(), bounded = Eigen::Vector3d::Zero();
  const PelvisTrack r =
      run_walking({"initial.root.vz=0.3", "test.sagittal_plane=true"}, 0.5, false, &rigid);
  const PelvisTrack b =
      run_walking({"initial.root.vz=0.3", "test.sagittal_plane=true",
                   "test.sagittal_plane.max_force=20", "test.sagittal_plane.max_torque=5"},
                  0.5, false, &bounded);
  std::printf(
      "largest loads, rigid: %.1f N, %.1f N m, %.1f N m; bounded: %.3f N, %.3f N m, "
      "%.3f N m; lateral move %.3e m (rigid), %.3f m (bounded)\n",
      rigid[0], rigid[1], rigid[2], bounded[0], bounded[1], bounded[2], r.max_z, b.max_z);
  EXPECT_GT(rigid[0], 1000);
  EXPECT_LT(r.max_z, 1e-5);
  EXPECT_NEAR(bounded[0], 20, 1e-9);  // the push saturates it
  EXPECT_LE(bounded[1], 5 + 1e-9);
  EXPECT_LE(bounded[2], 5 + 1e-9);
  EXPECT_GT(b.max_z, 0.05);
  // Bounds of zero: the walker of the free run (measured: the same COM over 0.2 s; over
  // seconds the three idle rows in the solver's sweep change the rounding, so 1e-6 m).
  const PelvisTrack free = run_walking({}, 0.2);
  const PelvisTrack zero =
      run_walking({"test.sagittal_plane=true", "test.sagittal_plane.max_force=0",
                   "test.sagittal_plane.max_torque=0"},
                  0.2);
  double d = 0;
  for (size_t k = 0; k < free.com.size(); ++k) d = std::max(d, (free.com[k] - zero.com[k]).norm());
  std::printf("bounds of zero against the free run: COM within %.3e m over 0.2 s\n", d);
  EXPECT_LT(d, 1e-6);
}

std::string compile_problem(const std::vector<std::string>& sets) {
  try {
    setup::Run run(test::compile_or_throw(kWalking, sets));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(SagittalPlane, BadInputsAreRefused) {
  EXPECT_EQ(compile_problem({"test.sagittal_plane=yes"}),
            "test: error: key 'test.sagittal_plane': must be true or false, got 'yes'\n");
  // The message names the line of <root> in walking.xml.
  std::ifstream in(std::string(VIBWALK_SOURCE_DIR) + "/" + kWalking);
  std::string text;
  int line = 0, root_line = 0;
  while (std::getline(in, text) && root_line == 0) {
    ++line;
    if (text.find("<root ") != std::string::npos) root_line = line;
  }
  ASSERT_GT(root_line, 0);
  EXPECT_EQ(compile_problem({"test.sagittal_plane=true", "root=held"}),
            std::string(VIBWALK_SOURCE_DIR) + "/" + kWalking + ":" + std::to_string(root_line) +
                ": error: test.sagittal_plane needs root=free, the root is held\n");
  // Bounds with the hold off (a bounded walker's file run free): a warning, and the run is
  // built.
  setup::SetupRequest request;
  request.path = std::string(VIBWALK_SOURCE_DIR) + "/" + kWalking;
  request.overrides.push_back(
      *setup::parse_assignment("test.sagittal_plane.max_force=10", nullptr));
  Diagnostics diag;
  EXPECT_TRUE(setup::compile(request, diag));
  EXPECT_EQ(diag.format(),
            std::string(VIBWALK_SOURCE_DIR) + "/" + kWalking + ":" + std::to_string(root_line) +
                ": warning: test.sagittal_plane.max_force and .max_torque bound the hold, and "
                "test.sagittal_plane is false: they are ignored\n");
  EXPECT_EQ(compile_problem({"test.sagittal_plane=true", "test.sagittal_plane.max_torque=-1"}),
            "test: error: key 'test.sagittal_plane.max_torque': must be >= 0, got -1\n");
}

}  // namespace
}  // namespace vibwalk
