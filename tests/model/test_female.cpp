// models/deleva_female.xml (issue 18): de Leva's (1996, Table 4) female segment parameters,
// standing as tall as her stature, with the male file's muscles moved with their segments
// (docs/model-format.md "The female subject").
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "model_fixture.hpp"
#include "vibwalk/model/kinematics.hpp"

namespace vibwalk {
namespace {

struct Row {
  const char* segment;
  double length_mm, mass_pct, com_pct;  // de Leva Table 4, female; COM from the proximal end
  double sag, lon;                      // radii of gyration [% of the length]
};

// Whole de Leva segments of the model (the trunk, head and foot are split).
const Row kRows[] = {
    {"thigh_r", 368.5, 14.78, 36.12, 36.9, 16.2},    {"shank_r", 432.3, 4.81, 44.16, 27.1, 9.3},
    {"upper_arm_l", 275.1, 2.55, 57.54, 27.8, 14.8}, {"forearm_l", 264.3, 1.38, 45.59, 26.1, 9.4},
    {"hand_r", 78.0, 0.56, 74.74, 53.1, 33.5},
};

TEST(FemaleModel, SegmentsAreDeLevasFemaleTimesTheStatureFactor) {
  const Model m = test::load_or_die("models/deleva_female.xml");
  EXPECT_DOUBLE_EQ(m.subject.height, 1.735);
  EXPECT_DOUBLE_EQ(m.subject.mass, 61.99);
  const double k = m.subject.length_factor();
  EXPECT_NEAR(k, 1.735 / 1.66053, 1e-12);
  for (const Row& r : kRows) {
    SCOPED_TRACE(r.segment);
    const Segment& s = m.segments[static_cast<size_t>(m.segment_index(r.segment))];
    // The male file's arms are the thesis' (0.28, 0.27 m, not de Leva's 0.2817, 0.2689):
    // there the female/male ratio of de Leva's lengths is kept (docs/model-format.md).
    const std::string n(r.segment);
    const double male_ratio = n == "upper_arm_l" ? 0.28 / 0.2817
                              : n == "forearm_l" ? 0.27 / 0.2689
                                                 : 1.0;
    EXPECT_NEAR(s.length, r.length_mm / 1000 * male_ratio * k, 1e-6);
    EXPECT_NEAR(s.mass, r.mass_pct / 100 * 61.99, 1e-9);  // 4-digit fractions, exact
    EXPECT_NEAR(s.com, r.com_pct / 100, 1e-12);
    EXPECT_NEAR(s.inertia.x(), s.mass * std::pow(r.sag / 100 * s.length, 2), 1e-12);
    EXPECT_NEAR(s.inertia.y(), s.mass * std::pow(r.lon / 100 * s.length, 2), 1e-12);
  }
  // Split segments: head + neck 6.68%, foot + toe 1.29%, lower trunk 12.47%.
  auto mass = [&m](const char* n) {
    return m.segments[static_cast<size_t>(m.segment_index(n))].mass;
  };
  EXPECT_NEAR(mass("head") + mass("neck"), 0.0668 * 61.99, 1e-5);
  EXPECT_NEAR(mass("foot_l") + mass("toe_l"), 0.0129 * 61.99, 1e-5);
  EXPECT_NEAR(mass("sacrum") + mass("hip_l") + mass("hip_r"), 0.1247 * 61.99, 1e-5);
  // de Leva's female fractions sum to 99.99%.
  EXPECT_NEAR(m.total_mass(), 0.9999 * 61.99, 1e-4);  // fractions written to 6 digits
}

TEST(FemaleModel, StandsAsTallAsHerStature) {
  const Model m = test::load_or_die("models/deleva_female.xml");
  const auto pose = standing_pose(m, zero_angles(m));
  EXPECT_NEAR(standing_height(m, pose), 1.735, 1e-4);
}

TEST(FemaleModel, MusclesFitTheirGeometryAndActOnTheMaleSides) {
  const Model f = test::load_or_die("models/deleva_female.xml");
  const Model male = test::load_or_die("models/deleva_male.xml");
  ASSERT_EQ(f.muscles.size(), male.muscles.size());
  for (size_t i = 0; i < f.muscles.size(); ++i) {
    const Muscle& mu = f.muscles[i];
    SCOPED_TRACE(mu.name);
    EXPECT_TRUE(mu.l_slack_from_geometry);
    JointAngles q = zero_angles(f);
    std::map<std::string, double> ref(mu.reference_deg.begin(), mu.reference_deg.end());
    ASSERT_TRUE(set_angles_deg(f, ref, q));
    EXPECT_NEAR(muscle_path_length(f, mu, q), mu.l_opt + mu.l_slack, 1e-12);
    EXPECT_GT(mu.l_slack, 0);
    // F_max: the male file's, scaled from 73 kg by (61.99 / 73)^(2/3).
    EXPECT_NEAR(mu.f_max, male.muscles[i].f_max * std::pow(61.99 / 73.0, 2.0 / 3.0), 1e-9);
  }
}

}  // namespace
}  // namespace vibwalk
