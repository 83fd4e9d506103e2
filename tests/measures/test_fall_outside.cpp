// The optional fall criterion of issue 18: the COM outside the base of support's lateral
// edges (FallOptions::com_outside), on the default model's standing pose by hand.
#include <gtest/gtest.h>

#include "model_files.hpp"
#include "standing_state.hpp"
#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/sim/measures/balance.hpp"

namespace vibwalk::measures {
namespace {

TEST(FallOutside, ComBeyondTheFeetsEdgeByHand) {
  const Model& m = test::deleva();
  BodyState s = test::standing_state(m);
  const double l = s.com_W.y();
  // The base's lateral edges are at +-0.13 m (test MarginOfStability.DefaultModelStandingByHand);
  // the COM moved to z = 0.19 m relative (platform at 0.01 m): 0.06 m outside.
  s.platform.z = 0.01;
  for (auto& g : s.segments) g.pose.p_W.z() += 0.01;
  s.com_W.z() = 0.20;
  FallOptions o;
  EXPECT_FALSE(check_fall(m, s, l, o).fallen);  // off by default
  o.com_outside = 0.049;
  const FallCheck f = check_fall(m, s, l, o);
  EXPECT_TRUE(f.fallen);
  EXPECT_EQ(f.reason, "COM 0.060 m outside the base of support (more than 0.049 m)");
  o.com_outside = 0.061;
  EXPECT_FALSE(check_fall(m, s, l, o).fallen);
  // The other side: z = -0.14 m relative, 0.01 m outside the left edge.
  s.com_W.z() = 0.01 - 0.14;
  o.com_outside = 0.0;
  EXPECT_EQ(check_fall(m, s, l, o).reason,
            "COM 0.010 m outside the base of support (more than 0.000 m)");
}

}  // namespace
}  // namespace vibwalk::measures
