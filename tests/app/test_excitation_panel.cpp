// The Muscles panel's logic: sliders, link left/right, zero all, sides.
#include <gtest/gtest.h>

#include "excitation_panel.hpp"
#include "vibwalk/model/loader.hpp"

namespace vibwalk::app {
namespace {

Model default_model() {
  Diagnostics diag;
  auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
  EXPECT_TRUE(m.has_value()) << diag.format();
  return *m;
}

TEST(ExcitationPanel, SliderSetsOneMuscleWhenUnlinked) {
  ExcitationPanel p(default_model());
  ASSERT_EQ(p.size(), 16);
  p.set_link(false);
  ASSERT_TRUE(p.set("VAS_L", 0.4));
  for (int i = 0; i < p.size(); ++i) EXPECT_EQ(p.value(i), p.name(i) == "VAS_L" ? 0.4 : 0.0);
  EXPECT_FALSE(p.set("VAS_X", 0.4));
  p.set("GLU_R", 1.7);  // clamped
  p.set("TA_L", -0.2);
  EXPECT_EQ(p.values()[size_t(default_model().muscle_index("GLU_R"))], 1.0);
  EXPECT_EQ(p.values()[size_t(default_model().muscle_index("TA_L"))], 0.0);
}

TEST(ExcitationPanel, LinkMirrorsLeftAndRight) {
  const Model m = default_model();
  ExcitationPanel p(m);
  EXPECT_TRUE(p.link());  // on by default
  for (int i = 0; i < p.size(); ++i) {
    ASSERT_GE(p.mirror(i), 0) << p.name(i);
    EXPECT_EQ(p.mirror(p.mirror(i)), i);
    EXPECT_EQ(p.name(i).substr(0, p.name(i).size() - 1),
              p.name(p.mirror(i)).substr(0, p.name(i).size() - 1));
  }
  p.set("SOL_R", 0.25);
  EXPECT_EQ(p.value(m.muscle_index("SOL_L")), 0.25);
  EXPECT_EQ(p.value(m.muscle_index("SOL_R")), 0.25);
  p.set_link(false);
  p.set("SOL_L", 0.75);
  EXPECT_EQ(p.value(m.muscle_index("SOL_L")), 0.75);
  EXPECT_EQ(p.value(m.muscle_index("SOL_R")), 0.25);
}

TEST(ExcitationPanel, ZeroAllAndSides) {
  ExcitationPanel p(default_model(), 0.3);
  p.zero_all();
  for (double v : p.values()) EXPECT_EQ(v, 0.0);
  const auto l = p.side('L'), r = p.side('R');
  ASSERT_EQ(l.size(), 8u);
  ASSERT_EQ(r.size(), 8u);
  for (int i : l) EXPECT_EQ(p.name(i).back(), 'L');
  for (int i : r) EXPECT_EQ(p.name(i).back(), 'R');
}

}  // namespace
}  // namespace vibwalk::app
