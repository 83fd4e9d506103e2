#include "vibwalk/runner/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>

#include "vibwalk/runner/glob.hpp"
#include "vibwalk/sim/simulation.hpp"
#include "xml_reader.hpp"

namespace vibwalk::runner {

namespace {

using Getter = std::function<std::string()>;
using Setter = std::function<std::string(const std::string&)>;

std::string num(double v) {
  return xml::format_number(v);
}

/// A number setter with an optional range check ("" when fine).
Setter number_into(double& ref, std::function<std::string(double)> check = {}) {
  return [&ref, check](const std::string& text) -> std::string {
    bool non_finite = false;
    const auto v = xml::parse_number(text, &non_finite);
    if (!v)
      return non_finite ? "must be a finite number, got '" + text + "'"
                        : "not a number: '" + text + "'";
    if (check) {
      const std::string problem = check(*v);
      if (!problem.empty()) return problem;
    }
    ref = *v;
    return "";
  };
}

/// Three numbers "x y z" (a point in a segment frame [m]).
Setter vec3_into(Eigen::Vector3d& ref) {
  return [&ref](const std::string& text) -> std::string {
    std::istringstream in(text);
    std::string tok;
    std::vector<double> v;
    while (in >> tok) {
      const auto x = xml::parse_number(tok);
      if (!x) return "needs three finite numbers \"x y z\", got '" + text + "'";
      v.push_back(*x);
    }
    if (v.size() != 3) return "needs three finite numbers \"x y z\", got '" + text + "'";
    ref = Eigen::Vector3d(v[0], v[1], v[2]);
    return "";
  };
}

std::function<std::string(double)> at_least(double lo, bool strict) {
  return [lo, strict](double v) -> std::string {
    if (strict ? v > lo : v >= lo) return "";
    return std::string("must be ") + (strict ? "> " : ">= ") + num(lo) + ", got " + num(v);
  };
}

std::function<std::string(double)> in_unit_interval() {
  return [](double v) -> std::string {
    if (v >= 0 && v <= 1) return "";
    return "must be in [0, 1], got " + num(v);
  };
}

std::optional<bool> parse_bool(const std::string& s) {
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  return std::nullopt;
}

Setter bool_into(bool& ref) {
  return [&ref](const std::string& text) -> std::string {
    const auto b = parse_bool(text);
    if (!b) return "must be true or false, got '" + text + "'";
    ref = *b;
    return "";
  };
}

Getter bool_of(const bool& ref) {
  return [&ref] { return std::string(ref ? "true" : "false"); };
}

Getter number_of(const double& ref) {
  return [&ref] { return num(ref); };
}

std::string solver_problem(const std::string& text) {
  return "must be newton_raphson or velocity_integration, got '" + text + "'";
}

}  // namespace

ParameterTable::ParameterTable(Model& model, Scenario& scenario)
    : model_(model), scenario_(scenario) {
  build();
}

void ParameterTable::build_controller() {
  Model& m = model_;
  ControllerSpec& c = scenario_.control;
  auto add = [this](std::string key, std::string unit, Getter get, Setter set) {
    params_.push_back({std::move(key), std::move(unit), false, std::move(get), std::move(set)});
  };
  add(
      "controller.law", "", [&c] { return std::string(to_string(c.pd.law)); },
      [&c](const std::string& t) -> std::string {
        const auto l = pd_law_from_string(t);
        if (!l) return "must be explicit_pd, implicit_damping or implicit_pd, got '" + t + "'";
        c.pd.law = *l;
        return "";
      });
  add(
      "controller.mobility", "",
      [&c] { return std::string(c.mobility == MobilitySource::model ? "model" : "simulation"); },
      [&c](const std::string& t) -> std::string {
        if (t == "model")
          c.mobility = MobilitySource::model;
        else if (t == "simulation")
          c.mobility = MobilitySource::simulation;
        else
          return "must be model or simulation, got '" + t + "'";
        return "";
      });
  add("controller.kp_scale", "-", number_of(c.kp_scale), number_into(c.kp_scale, check_gain));
  add("controller.kd_scale", "-", number_of(c.kd_scale), number_into(c.kd_scale, check_gain));
  AnkleBalance& b = c.pd.balance;
  add("controller.balance.kp_x", "N m/m", number_of(b.kp_x), number_into(b.kp_x, check_gain));
  add("controller.balance.kd_x", "N m s/m", number_of(b.kd_x), number_into(b.kd_x, check_gain));
  add("controller.balance.kp_z", "N m/m", number_of(b.kp_z), number_into(b.kp_z, check_gain));
  add("controller.balance.kd_z", "N m s/m", number_of(b.kd_z), number_into(b.kd_z, check_gain));

  // Gains: a key shows the gain that acts there (coordinate over joint over kind over the
  // fallback); setting it writes an entry at that level, starting from the acting gains.
  PdPostureParams& pd = c.pd;
  auto acting = [&pd](const std::string& kind, const std::string& joint, const std::string& coord) {
    if (!coord.empty() && pd.coord_gains.count(coord)) return pd.coord_gains.at(coord);
    if (!joint.empty() && pd.joint_gains.count(joint)) return pd.joint_gains.at(joint);
    if (pd.kind_gains.count(kind)) return pd.kind_gains.at(kind);
    return pd.fallback;
  };
  auto gain_keys = [&](const std::string& prefix, std::map<std::string, PdGains>& map,
                       const std::string& name, const std::string& kind, const std::string& joint,
                       const std::string& coord) {
    for (const bool is_kp : {true, false}) {
      add(
          prefix + name + (is_kp ? ".kp" : ".kd"), is_kp ? "N m/rad" : "N m s/rad",
          [=] {
            const PdGains g = acting(kind, joint, coord);
            return num(is_kp ? g.kp : g.kd);
          },
          [=, &map](const std::string& t) -> std::string {
            double v = 0;
            const std::string p = number_into(v, check_gain)(t);
            if (!p.empty()) return p;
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
  auto reflex_key = [&](const std::string& key, const ReflexField& f, const std::string& type) {
    add(
        "controller.reflex." + key, f.unit,
        [&c, key, f, type, defaults] {
          const auto it = c.reflex.values.find(key);
          const double v = it != c.reflex.values.end() ? it->second : *f.get(*defaults, type);
          return std::isnan(v) ? std::string("start") : num(v);
        },
        [&c, key](const std::string& t) { return set_reflex_value(c.reflex, key, t); });
  };
  for (const ReflexField& f : reflex_global_fields()) reflex_key(f.key, f, "");
  for (const std::string& type : types)
    for (const ReflexField& f : reflex_muscle_fields()) reflex_key(type + "." + f.key, f, type);

  std::set<std::string> kinds;
  for (const Joint& j : m.joints)
    if (j.dof() > 0 && kinds.insert(j.kind).second)
      gain_keys("controller.kind.", pd.kind_gains, j.kind, j.kind, "", "");
  for (const Joint& j : m.joints)
    if (j.dof() > 0) gain_keys("controller.joint.", pd.joint_gains, j.name, j.kind, j.name, "");
  for (const Joint& j : m.joints)
    if (j.dof() > 0)
      for (const auto& co : j.coords) {
        const std::string coord = j.name + "." + co.name;
        gain_keys("controller.coordinate.", pd.coord_gains, coord, j.kind, j.name, coord);
      }
}

void ParameterTable::build() {
  Model& m = model_;
  Scenario& s = scenario_;
  auto add = [this](std::string key, std::string unit, bool model_value, Getter get, Setter set) {
    params_.push_back(
        {std::move(key), std::move(unit), model_value, std::move(get), std::move(set)});
  };

  // --- the scenario ---
  add("duration", "s", false, number_of(s.duration), number_into(s.duration, check_duration));
  add(
      "substep", "s", false, [&s, &m] { return num(s.substep.value_or(m.simulation.substep)); },
      [&s](const std::string& t) {
        double v = 0;
        const std::string p = number_into(v, check_substep)(t);
        if (p.empty()) s.substep = v;
        return p;
      });
  add(
      "solver", "", false,
      [&s, &m] { return std::string(to_string(s.solver.value_or(m.simulation.solver))); },
      [&s](const std::string& t) -> std::string {
        const auto v = solver_from_string(t);
        if (!v) return solver_problem(t);
        s.solver = v;
        return "";
      });
  // Bullet's solver and the mobility's reuse (docs/performance.md): whole numbers >= 1,
  // and the residual of the solver's early exit (>= 0; 0: no early exit).
  auto whole_key = [&add](const std::string& key, std::optional<int>& ref, int fallback) {
    add(
        key, "-", false, [&ref, fallback] { return num(ref.value_or(fallback)); },
        [&ref](const std::string& t) -> std::string {
          double v = 0;
          const std::string p = number_into(v)(t);
          if (!p.empty()) return p;
          if (!(v >= 1 && v <= 1e6 && v == std::floor(v)))
            return "must be a whole number in [1, 1000000], got " + num(v);
          ref = static_cast<int>(v);
          return "";
        });
  };
  const SimulationOptions defaults;
  whole_key("simulation.solver_iterations", s.solver_iterations, defaults.solver_iterations);
  whole_key("simulation.mobility_interval", s.mobility_interval, defaults.mobility_interval);
  add(
      "simulation.solver_residual_threshold", "N^2 s^2", false,
      [&s, defaults] {
        return num(s.solver_residual_threshold.value_or(defaults.solver_residual_threshold));
      },
      [&s](const std::string& t) -> std::string {
        double v = 0;
        const std::string p = number_into(v, at_least(0, false))(t);
        if (p.empty()) s.solver_residual_threshold = v;
        return p;
      });
  add(
      "activation.integrator", "", true,
      [&m] { return std::string(to_string(m.constants.integrator)); },
      [&m](const std::string& t) -> std::string {
        const auto v = integrator_from_string(t);
        if (!v) return "must be exact or forward_euler, got '" + t + "'";
        m.constants.integrator = *v;
        return "";
      });
  add(
      "root", "", false, [&s] { return std::string(s.root_held ? "held" : "free"); },
      [&s, &m](const std::string& t) -> std::string {
        if (t == "free") {
          s.root_held = false;
        } else if (t == "held") {
          s.root_held = true;
          if (m.segment_index(s.held_segment) < 0)
            s.held_segment = m.segments.empty() ? "" : m.segments[0].name;
        } else {
          return "must be free or held, got '" + t + "'";
        }
        return "";
      });
  add(
      "controller", "", false, [&s] { return s.controller; },
      [&s](const std::string& t) -> std::string {
        const std::string p = check_controller(t);
        if (p.empty()) s.controller = t;
        return p;
      });
  add(
      "root.segment", "", false,
      [&s, &m] {
        return s.root_held ? s.held_segment : (m.segments.empty() ? "" : m.segments[0].name);
      },
      [&s, &m](const std::string& t) -> std::string {
        if (m.segment_index(t) < 0) {
          std::vector<std::string> names;
          for (const auto& g : m.segments) names.push_back(g.name);
          const std::string near = nearest_name(t, names);
          return "unknown segment '" + t + "'" +
                 (near.empty() ? "" : " (did you mean '" + near + "'?)");
        }
        s.root_held = true;
        s.held_segment = t;
        return "";
      });
  add("record.rate", "Hz", false, number_of(s.record.rate),
      number_into(s.record.rate, check_record_rate));
  auto words = [](const std::vector<std::string>& v) {
    std::string out;
    for (const auto& w : v) out += (out.empty() ? "" : " ") + w;
    return out;
  };
  auto split = [](const std::string& t) {
    std::istringstream in(t);
    std::vector<std::string> out;
    std::string w;
    while (in >> w) out.push_back(w);
    return out;
  };
  add(
      "record.channels", "", false, [&s, words] { return words(s.record.channels); },
      [&s, split](const std::string& t) -> std::string {
        auto v = split(t);
        if (v.empty()) return "needs at least one pattern";
        s.record.channels = v;
        return "";
      });
  add(
      "record.exclude", "", false, [&s, words] { return words(s.record.exclude); },
      [&s, split](const std::string& t) -> std::string {
        s.record.exclude = split(t);
        return "";
      });
  auto platform_sine = [&s](double Sine::*field, std::function<std::string(double)> check) {
    return [&s, field, check](const std::string& t) -> std::string {
      if (s.platform.kind == PlatformKind::sines || s.platform.kind == PlatformKind::csv)
        return std::string(
                   "applies to <platform motion=\"sine\"> or \"still\", this scenario's "
                   "motion is ") +
               to_string(s.platform.kind);
      double v = 0;
      const std::string p = number_into(v, check)(t);
      if (!p.empty()) return p;
      s.platform.sine.*field = v;
      s.platform.kind = PlatformKind::sine;
      return "";
    };
  };
  add("platform.amplitude", "m", false, number_of(s.platform.sine.amplitude),
      platform_sine(&Sine::amplitude, {}));
  add("platform.frequency", "Hz", false, number_of(s.platform.sine.frequency),
      platform_sine(&Sine::frequency, at_least(0, false)));
  add("platform.phase", "deg", false, number_of(s.platform.sine.phase_deg),
      platform_sine(&Sine::phase_deg, {}));
  build_controller();
  add("guard.max_speed", "m/s", false, number_of(s.guard.max_speed),
      number_into(s.guard.max_speed, at_least(0, true)));
  add("guard.max_angular_speed", "rad/s", false, number_of(s.guard.max_angular_speed),
      number_into(s.guard.max_angular_speed, at_least(0, true)));
  add("guard.max_limit_excess", "deg", false, number_of(s.guard.max_limit_excess_deg),
      number_into(s.guard.max_limit_excess_deg, at_least(0, true)));
  for (const Joint& j : m.joints) {
    if (j.dof() == 0) continue;
    for (const auto& c : j.coords) {
      const std::string coord = j.name + "." + c.name;
      add(
          "initial." + coord, "deg", false,
          [&s, coord] {
            for (const auto& kv : s.initial_deg)
              if (kv.first == coord) return num(kv.second);
            return std::string("0");
          },
          [&s, coord](const std::string& t) -> std::string {
            double v = 0;
            const std::string p = number_into(v)(t);
            if (!p.empty()) return p;
            for (auto& kv : s.initial_deg)
              if (kv.first == coord) {
                kv.second = v;
                return "";
              }
            s.initial_deg.emplace_back(coord, v);
            return "";
          });
    }
  }
  for (size_t i = 0; i < m.muscles.size() && i < s.muscle_schedules.size(); ++i) {
    ExcitationSchedule& sc = s.muscle_schedules[i];
    add(
        "excitation." + m.muscles[i].name, "-", false,
        [&sc] { return sc.kind == ScheduleKind::constant ? num(sc.value) : sc.describe(); },
        [&sc](const std::string& t) -> std::string {
          double v = 0;
          const std::string p = number_into(v, in_unit_interval())(t);
          if (!p.empty()) return p;
          sc = ExcitationSchedule::constant_value(v);
          return "";
        });
  }

  // --- the model ---
  add("subject.height", "m", true, number_of(m.subject.height),
      number_into(m.subject.height, at_least(0, true)));
  add("subject.mass", "kg", true, number_of(m.subject.mass),
      number_into(m.subject.mass, at_least(0, true)));
  add("subject.reference_height", "m", true, number_of(m.subject.reference_height),
      number_into(m.subject.reference_height, at_least(0, true)));
  add("subject.reference_mass", "kg", true, number_of(m.subject.reference_mass),
      number_into(m.subject.reference_mass, at_least(0, true)));
  add("scale.length", "-", true, number_of(m.subject.scale_length),
      number_into(m.subject.scale_length, at_least(0, true)));
  add("scale.mass", "-", true, number_of(m.subject.scale_mass),
      number_into(m.subject.scale_mass, at_least(0, true)));

  MuscleConstants& k = m.constants;
  add("constants.w", "-", true, number_of(k.w), number_into(k.w, at_least(0, true)));
  add("constants.c", "-", true, number_of(k.c), number_into(k.c));
  add("constants.N", "-", true, number_of(k.N), number_into(k.N, at_least(0, true)));
  add("constants.K", "-", true, number_of(k.K), number_into(k.K, at_least(0, true)));
  add("constants.eps_ref", "-", true, number_of(k.eps_ref),
      number_into(k.eps_ref, at_least(0, true)));
  add("constants.tau_act", "s", true, number_of(k.tau_act),
      number_into(k.tau_act, at_least(0, true)));
  add("constants.fl_exponent", "-", true, number_of(k.fl_exponent),
      number_into(k.fl_exponent, at_least(0, true)));
  add("constants.a_min", "-", true, number_of(k.a_min), number_into(k.a_min, in_unit_interval()));
  add("constants.neural_delay", "s", true, number_of(k.neural_delay),
      number_into(k.neural_delay, at_least(0, false)));
  add("constants.solver_tolerance", "-", true, number_of(k.solver_tolerance),
      number_into(k.solver_tolerance, at_least(0, true)));
  add(
      "constants.solver_max_iterations", "-", true,
      [&k] { return std::to_string(k.solver_max_iterations); },
      [&k](const std::string& t) -> std::string {
        const auto v = xml::parse_number(t);
        if (!v || std::floor(*v) != *v || *v < 1 || *v > 1e6)
          return "must be a whole number >= 1, got '" + t + "'";
        k.solver_max_iterations = static_cast<int>(*v);
        return "";
      });

  for (Segment& g : m.segments) {
    const std::string p = "segment." + g.name + ".";
    if (g.shape == ShapeKind::capsule)
      add(p + "length", "m", true, number_of(g.length_ref),
          number_into(g.length_ref, at_least(0, true)));
    add(p + "mass_fraction", "-", true, number_of(g.mass_fraction),
        number_into(g.mass_fraction, in_unit_interval()));
    if (g.shape == ShapeKind::capsule)
      add(p + "com", "-", true, number_of(g.com_fraction),
          number_into(g.com_fraction, in_unit_interval()));
    add(p + "radius", "m", true, number_of(g.radius_ref),
        number_into(g.radius_ref, at_least(0, true)));
  }
  for (Joint& j : m.joints) {
    const std::string p = "joint." + j.name + ".";
    add(p + "stiffness", "N m/rad", true, number_of(j.stiffness),
        number_into(j.stiffness, at_least(0, false)));
    add(p + "damping", "N m s/rad", true, number_of(j.damping),
        number_into(j.damping, at_least(0, false)));
    if (j.type != JointType::fixed)
      add(p + "locked", "", true, bool_of(j.locked), bool_into(j.locked));
    for (JointCoordinate& c : j.coords) {
      add(p + c.name + ".lo", "deg", true, number_of(c.lo_deg), number_into(c.lo_deg));
      add(p + c.name + ".hi", "deg", true, number_of(c.hi_deg), number_into(c.hi_deg));
      add(p + c.name + ".rest", "deg", true, number_of(c.rest_deg), number_into(c.rest_deg));
    }
  }
  for (Muscle& u : m.muscles) {
    const std::string p = "muscle." + u.name + ".";
    add(p + "f_max", "N", true, number_of(u.f_max_ref),
        number_into(u.f_max_ref, at_least(0, true)));
    add(p + "l_opt", "m", true, number_of(u.l_opt_ref),
        number_into(u.l_opt_ref, at_least(0, true)));
    add(p + "v_max", "l_opt/s", true, number_of(u.v_max), number_into(u.v_max, at_least(0, true)));
    add(
        p + "l_slack", "m", true,
        [&u] { return u.l_slack_from_geometry ? std::string("geometry") : num(u.l_slack_ref); },
        [&u](const std::string& t) -> std::string {
          if (t == "geometry") {
            u.l_slack_from_geometry = true;
            return "";
          }
          const std::string p2 = number_into(u.l_slack_ref, at_least(0, true))(t);
          if (p2.empty()) u.l_slack_from_geometry = false;
          return p2;
        });
    for (size_t pi = 0; pi < u.points.size(); ++pi) {
      PathPoint& pt = u.points[pi];
      add(
          p + "point." + std::to_string(pi) + ".at", "m", true,
          [&pt] { return xml::format_vec3(pt.at_ref); }, vec3_into(pt.at_ref));
    }
    if (!u.points.empty() && !u.crossed.empty())
      add(
          p + "path", "", true, [&u] { return std::string(to_string(u.path_kind)); },
          [&u](const std::string& t) -> std::string {
            if (t == "points")
              u.path_kind = PathKind::points;
            else if (t == "joint_angle")
              u.path_kind = PathKind::joint_angle;
            else
              return "must be points or joint_angle, got '" + t + "'";
            u.path_given = true;
            return "";
          });
    add(
        p + "solver", "", true, [&u] { return std::string(to_string(u.solver)); },
        [&u](const std::string& t) -> std::string {
          const auto v = solver_from_string(t);
          if (!v) return solver_problem(t);
          u.solver = *v;
          u.solver_given = true;
          return "";
        });
  }
  add("platform.friction", "-", true, number_of(m.platform.friction),
      number_into(m.platform.friction, at_least(0, false)));
  add("platform.restitution", "-", true, number_of(m.platform.restitution),
      number_into(m.platform.restitution, in_unit_interval()));
  add("platform.contact_stiffness", "N/m", true, number_of(m.platform.contact_stiffness),
      number_into(m.platform.contact_stiffness, at_least(0, false)));
  add("platform.contact_damping", "N s/m", true, number_of(m.platform.contact_damping),
      number_into(m.platform.contact_damping, at_least(0, false)));
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    add(std::string("platform.size.") + axes[a], "m", true, number_of(m.platform.size[a]),
        number_into(m.platform.size[a], at_least(0, true)));
  add("simulation.gravity", "m/s^2", true, number_of(m.simulation.gravity),
      number_into(m.simulation.gravity));
  add("simulation.leg_self_collision", "", true, bool_of(m.simulation.leg_self_collision),
      bool_into(m.simulation.leg_self_collision));
}

const Parameter* ParameterTable::find(const std::string& key) const {
  for (const auto& p : params_)
    if (p.key == key) return &p;
  return nullptr;
}

std::string ParameterTable::set(const std::string& key, const std::string& value) {
  std::vector<Parameter*> hits;
  for (auto& p : params_)
    if (is_glob(key) ? glob_match(key, p.key) : p.key == key) hits.push_back(&p);
  if (hits.empty()) {
    if (is_glob(key)) return "key '" + key + "' matches no key";
    std::vector<std::string> keys;
    for (const auto& p : params_) keys.push_back(p.key);
    const std::string near = nearest_name(key, keys);
    return "unknown key '" + key + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)");
  }
  for (Parameter* p : hits) {
    const std::string problem = p->set(value);
    if (!problem.empty()) return "key '" + p->key + "': " + problem;
    model_changed_ = model_changed_ || p->model_value;
  }
  return "";
}

std::string ParameterTable::set_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) return "expected key=value, got '" + assignment + "'";
  return set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

std::vector<std::pair<std::string, std::string>> ParameterTable::values() const {
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(params_.size());
  for (const auto& p : params_) out.emplace_back(p.key, p.get());
  return out;
}

}  // namespace vibwalk::runner
