// measures.walking of a run that falls (walking_measures.hpp summary(until)): its steps end at
// the standing span's end, where the XcoM was last inside the base of support before the
// fall, and `steps_until` says so; the events list keeps every event. walking.xml on a walkway
// moving 10 mm at 1.5 Hz falls at 7.0 s (measured; 10 steps close before the fall, 7 of
// them by the span's end at 4.7 s with 10 Hz records).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scenario_files.hpp"
#include "vibwalk/runner/run.hpp"

using namespace vibwalk;
using namespace vibwalk::runner;

TEST(WalkingFallSteps, AFallsStumblingStepsStayOutOfTheMeans) {
  RunRequest req;
  req.scenario_path = std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/walking.xml";
  req.out_dir = test::temp_dir("walking_fall_steps") + "/out";
  req.sets = {"duration=10",    "platform.amplitude=0.01", "platform.frequency=1.5",
              "record.rate=10", "record.channels=com.*",   "snapshots.times="};
  Diagnostics d;
  auto run = prepare_run(req, d);
  ASSERT_TRUE(run) << d.format();
  execute_run(run, req, RunHooks{});
  const nlohmann::json s = nlohmann::json::parse(test::slurp(req.out_dir + "/summary.json"));
  ASSERT_EQ(s["end"], "fell") << s["message"];
  const nlohmann::json& w = s["measures"]["walking"];
  const double until = w["steps_until"]["value"].get<double>();
  EXPECT_EQ(w["steps_until"]["unit"], "s");
  EXPECT_EQ(until, s["measures"]["span"]["end"].get<double>());
  EXPECT_LT(until, s["fall_time"].get<double>());
  // The steps closed by a heel strike of the other foot, over all events and up to `until`.
  int all = 0, kept = 0;
  std::string last_foot;
  double last_t = -1;
  for (const auto& e : w["events"]) {
    if (e["kind"] != "heel_strike") continue;
    const double t = e["t"].get<double>();
    if (!last_foot.empty() && e["foot"] != last_foot && t > last_t) {
      ++all;
      if (t <= until) ++kept;
    }
    last_foot = e["foot"].get<std::string>();
    last_t = t;
  }
  EXPECT_GT(all, kept) << "the fall's last steps are cut";
  EXPECT_EQ(w["steps"].get<int>(), kept);
  EXPECT_EQ(w["step_time"]["n"].get<int>(), kept);
}
