// The posture controller's keys: law, mobility, scales, ankle balance, PD gains by kind,
// joint and coordinate, and the muscle reflexes (kind reflex).
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "parameter_builder.hpp"
#include "xml_reader.hpp"

namespace vibwalk::setup::keys {

void add_controller_keys(Adder& add, Model& m, Scenario& s) {
  ControllerSpec& c = s.control;
  add(
      "controller.law", "controller.law", [&c] { return std::string(to_string(c.pd.law)); },
      [&c](const std::string& t) -> std::string {
        const auto l = pd_law_from_string(t);
        if (!l) return word_problem("controller.law", t);
        c.pd.law = *l;
        return "";
      });
  add(
      "controller.mobility", "controller.mobility",
      [&c] { return std::string(c.mobility == MobilitySource::model ? "model" : "simulation"); },
      [&c](const std::string& t) -> std::string {
        if (t == "model")
          c.mobility = MobilitySource::model;
        else if (t == "simulation")
          c.mobility = MobilitySource::simulation;
        else
          return word_problem("controller.mobility", t);
        return "";
      });
  add(
      "controller.gain_scaling", "controller.gain_scaling",
      [&c] { return std::string(c.pd.scale_with_subject ? "subject" : "none"); },
      [&c](const std::string& t) -> std::string {
        if (t != "subject" && t != "none") return word_problem("controller.gain_scaling", t);
        c.pd.scale_with_subject = t == "subject";
        return "";
      });
  add("controller.kp_scale", "controller.kp_scale", number_of(c.kp_scale),
      number_into(c.kp_scale, "controller.kp_scale"));
  add("controller.kd_scale", "controller.kd_scale", number_of(c.kd_scale),
      number_into(c.kd_scale, "controller.kd_scale"));
  AnkleBalance& b = c.pd.balance;
  for (const auto& [name, ref] : {std::pair<const char*, double*>{"kp_x", &b.kp_x},
                                  {"kd_x", &b.kd_x},
                                  {"kp_z", &b.kp_z},
                                  {"kd_z", &b.kd_z}}) {
    const std::string key = std::string("controller.balance.") + name;
    add(key, key, number_of(*ref), number_into(*ref, key));
  }

  // Gains: a key shows the gain that acts there (coordinate over joint over kind over the
  // fallback); setting it writes an entry at that level, starting from the acting gains.
  PdPostureParams& pd = c.pd;
  auto acting = [&pd](const std::string& kind, const std::string& joint, const std::string& coord) {
    if (!coord.empty() && pd.coord_gains.count(coord)) return pd.coord_gains.at(coord);
    if (!joint.empty() && pd.joint_gains.count(joint)) return pd.joint_gains.at(joint);
    if (pd.kind_gains.count(kind)) return pd.kind_gains.at(kind);
    return pd.fallback;
  };
  auto gain_keys = [&](const std::string& level, std::map<std::string, PdGains>& map,
                       const std::string& name, const std::string& kind, const std::string& joint,
                       const std::string& coord) {
    const std::string family = level == "kind"    ? "controller.kind.<KIND>"
                               : level == "joint" ? "controller.joint.<JOINT>"
                                                  : "controller.coordinate.<JOINT>.<COORD>";
    for (const bool is_kp : {true, false}) {
      const std::string pattern = family + (is_kp ? ".kp" : ".kd");
      add(
          "controller." + level + "." + name + (is_kp ? ".kp" : ".kd"), pattern,
          [=] {
            const PdGains g = acting(kind, joint, coord);
            return xml::format_number(is_kp ? g.kp : g.kd);
          },
          [=, &map](const std::string& t) -> std::string {
            double v = 0;
            if (std::string p = number_into(v, pattern)(t); !p.empty()) return p;
            PdGains g = acting(kind, joint, coord);
            (is_kp ? g.kp : g.kd) = v;
            map[name] = g;
            return "";
          });
    }
  };
  // Reflex values (kind reflex): a key shows the scenario's value or the default.
  const auto types = reflex_muscle_types(m);
  const bool hab_had = std::find(types.begin(), types.end(), "HAB") != types.end();
  auto defaults = std::make_shared<ReflexParams>(reflex_default_params(hab_had));
  auto reflex_key = [&](const std::string& key, const std::string& pattern, const ReflexField& f,
                        const std::string& type) {
    add(
        "controller.reflex." + key, pattern,
        [&c, key, f, type, defaults] {
          const auto it = c.reflex.values.find(key);
          const double v = it != c.reflex.values.end() ? it->second : *f.get(*defaults, type);
          return std::isnan(v) ? std::string("start") : xml::format_number(v);
        },
        [&c, key](const std::string& t) { return set_reflex_value(c.reflex, key, t); });
  };
  for (const ReflexField& f : reflex_global_fields())
    reflex_key(f.key, "controller.reflex." + f.key, f, "");
  for (const std::string& type : types)
    for (const ReflexField& f : reflex_muscle_fields())
      reflex_key(type + "." + f.key, "controller.reflex.<TYPE>." + f.key, f, type);

  std::set<std::string> kinds;
  for (const Joint& j : m.joints)
    if (j.dof() > 0 && kinds.insert(j.kind).second)
      gain_keys("kind", pd.kind_gains, j.kind, j.kind, "", "");
  for (const Joint& j : m.joints)
    if (j.dof() > 0) gain_keys("joint", pd.joint_gains, j.name, j.kind, j.name, "");
  for (const Joint& j : m.joints)
    if (j.dof() > 0)
      for (const auto& co : j.coords) {
        const std::string coord = j.name + "." + co.name;
        gain_keys("coordinate", pd.coord_gains, coord, j.kind, j.name, coord);
      }
}

}  // namespace vibwalk::setup::keys
