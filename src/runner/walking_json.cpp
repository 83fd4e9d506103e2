#include "walking_json.hpp"

#include <cmath>

namespace vibwalk::runner {

namespace {
nlohmann::ordered_json stat(const measures::StepStat& s) {
  return {{"mean", s.mean}, {"std", s.std}, {"cv", s.cv}, {"n", s.n}, {"unit", s.unit}};
}
}  // namespace

nlohmann::ordered_json walking_json(const measures::WalkingSummary& w) {
  nlohmann::ordered_json j;
  j["steps"] = w.steps;
  // A fallen run's steps end at its standing span's end; every step otherwise (no key).
  if (std::isfinite(w.until)) j["steps_until"] = {{"value", w.until}, {"unit", "s"}};
  j["speed"] = stat(w.speed);
  j["step_length"] = stat(w.step_length);
  j["step_width"] = stat(w.step_width);
  j["step_time"] = stat(w.step_time);
  j["cadence"] = stat(w.cadence);
  j["double_support_fraction"] = stat(w.double_support_fraction);
  j["mos_ml_heel_strike"] = stat(w.mos_ml_heel_strike);
  j["trunk_ml_sway"] = stat(w.trunk_ml_sway);
  j["metabolic_power"] = stat(w.metabolic_power);
  j["cost_of_transport"] = stat(w.cost_of_transport);
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const measures::GaitEvent& e : w.events)
    events.push_back(
        {{"t", e.t},
         {"foot", e.side == 0 ? "L" : "R"},
         {"kind", e.kind == measures::GaitEventKind::heel_strike ? "heel_strike" : "toe_off"}});
  j["events"] = std::move(events);
  return j;
}

}  // namespace vibwalk::runner
