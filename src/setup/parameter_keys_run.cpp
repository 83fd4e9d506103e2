// The run's keys: duration, substep, solver, root, controller kind, recording, snapshots,
// platform motion, guard, initial pose, excitations.
#include <algorithm>
#include <limits>

#include "parameter_builder.hpp"
#include "vibwalk/model/names.hpp"
#include "vibwalk/sim/simulation.hpp"
#include "xml_reader.hpp"

namespace vibwalk::setup::keys {

namespace {

/// The sine's fields: a still platform becomes a sine; sines and csv are refused.
Setter platform_sine(Scenario& s, double Sine::*field, const std::string& pattern) {
  const ValueRange range = key_spec(pattern).range;
  return [&s, field, range](const std::string& t) -> std::string {
    if (s.platform.kind == PlatformKind::sines || s.platform.kind == PlatformKind::csv)
      return std::string(
                 "applies to <platform motion=\"sine\"> or \"still\", this scenario's "
                 "motion is ") +
             to_string(s.platform.kind);
    double v = 0;
    if (std::string p = parse(t, v); !p.empty()) return p;
    if (std::string p = range.problem(v); !p.empty()) return p;
    s.platform.sine.*field = v;
    s.platform.kind = PlatformKind::sine;
    return "";
  };
}

/// The platform's roll about +X: one sine (replaces the scenario's <roll> elements).
Setter roll_into(Scenario& s, double Sine::*field, const std::string& pattern) {
  const ValueRange range = key_spec(pattern).range;
  return [&s, field, range](const std::string& t) -> std::string {
    double v = 0;
    if (std::string p = parse(t, v); !p.empty()) return p;
    if (std::string p = range.problem(v); !p.empty()) return p;
    if (s.platform.roll.size() != 1) s.platform.roll.assign(1, Sine{0, 0, 0});
    s.platform.roll[0].*field = v;
    return "";
  };
}

Getter roll_of(Scenario& s, double Sine::*field) {
  return [&s, field] {
    return s.platform.roll.empty() ? xml::format_number(0)
                                   : xml::format_number(s.platform.roll[0].*field);
  };
}

std::string words(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& w : v) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

void add_run_keys(Adder& add, Model& m, Scenario& s) {
  add("duration", "duration", number_of(s.duration), number_into(s.duration, "duration"));
  add(
      "substep", "substep",
      [&s, &m] { return xml::format_number(s.substep.value_or(m.simulation.substep)); },
      [&s](const std::string& t) {
        double v = 0;
        const std::string p = number_into(v, "substep")(t);
        if (p.empty()) s.substep = v;
        return p;
      });
  add(
      "solver", "solver",
      [&s, &m] { return std::string(to_string(s.solver.value_or(m.simulation.solver))); },
      [&s](const std::string& t) -> std::string {
        const auto v = solver_from_string(t);
        if (!v) return word_problem("solver", t);
        s.solver = v;
        return "";
      });
  add(
      "activation.integrator", "activation.integrator",
      [&m] { return std::string(to_string(m.constants.integrator)); },
      [&m](const std::string& t) -> std::string {
        const auto v = integrator_from_string(t);
        if (!v) return word_problem("activation.integrator", t);
        m.constants.integrator = *v;
        return "";
      });
  add(
      "root", "root", [&s] { return std::string(s.root_held ? "held" : "free"); },
      [&s, &m](const std::string& t) -> std::string {
        if (t == "free") {
          s.root_held = false;
        } else if (t == "held") {
          s.root_held = true;
          if (m.segment_index(s.held_segment) < 0)
            s.held_segment = m.segments.empty() ? "" : m.segments[0].name;
        } else {
          return word_problem("root", t);
        }
        return "";
      });
  add(
      "controller", "controller", [&s] { return s.controller; },
      [&s](const std::string& t) -> std::string {
        if (t != "none" && t != "pd_posture" && t != "reflex" && t != "walking")
          return word_problem("controller", t);
        s.controller = t;
        return "";
      });
  add(
      "root.segment", "root.segment",
      [&s, &m] {
        return s.root_held ? s.held_segment : (m.segments.empty() ? "" : m.segments[0].name);
      },
      [&s, &m](const std::string& t) -> std::string {
        if (m.segment_index(t) < 0)
          return "unknown segment '" + t + "'" + did_you_mean(t, m.segment_names());
        s.root_held = true;
        s.held_segment = t;
        return "";
      });
  add("test.sagittal_plane", "test.sagittal_plane", bool_of(s.sagittal_plane),
      bool_into(s.sagittal_plane));
  // The hold's bounds: a number >= 0, or inf (unbounded, the default, as --list-keys shows it).
  auto bound_into = [](double& ref, const std::string& pattern) -> Setter {
    Setter number = number_into(ref, pattern);
    return [&ref, number](const std::string& t) -> std::string {
      if (t != "inf") return number(t);
      ref = std::numeric_limits<double>::infinity();
      return "";
    };
  };
  add("test.sagittal_plane.max_force", "test.sagittal_plane.max_force",
      number_of(s.sagittal_max_force),
      bound_into(s.sagittal_max_force, "test.sagittal_plane.max_force"));
  add("test.sagittal_plane.max_torque", "test.sagittal_plane.max_torque",
      number_of(s.sagittal_max_torque),
      bound_into(s.sagittal_max_torque, "test.sagittal_plane.max_torque"));
  add("record.rate", "record.rate", number_of(s.record.rate),
      number_into(s.record.rate, "record.rate"));
  add(
      "record.channels", "record.channels", [&s] { return words(s.record.channels); },
      [&s](const std::string& t) -> std::string {
        auto v = split_words(t);
        if (v.empty()) return "needs at least one pattern";
        s.record.channels = v;
        return "";
      });
  add(
      "record.exclude", "record.exclude", [&s] { return words(s.record.exclude); },
      [&s](const std::string& t) -> std::string {
        s.record.exclude = split_words(t);
        return "";
      });
  add(
      "snapshots.times", "snapshots.times",
      [&s] {
        std::string out;
        for (double t : s.snapshots) out += (out.empty() ? "" : " ") + xml::format_number(t);
        return out;
      },
      [&s](const std::string& t) -> std::string {
        const ValueRange range = key_spec("snapshots.times").range;
        std::vector<double> times;
        for (const std::string& w : split_words(t)) {
          double v = 0;
          if (std::string p = parse(w, v); !p.empty()) return p;
          if (std::string p = range.problem(v); !p.empty()) return p;
          times.push_back(v);
        }
        s.snapshots = times;  // empty: no snapshots
        return "";
      });
  add("platform.amplitude", "platform.amplitude", number_of(s.platform.sine.amplitude),
      platform_sine(s, &Sine::amplitude, "platform.amplitude"));
  add("platform.frequency", "platform.frequency", number_of(s.platform.sine.frequency),
      platform_sine(s, &Sine::frequency, "platform.frequency"));
  add("platform.phase", "platform.phase", number_of(s.platform.sine.phase_deg),
      platform_sine(s, &Sine::phase_deg, "platform.phase"));
  add(
      "platform.motion", "platform.motion",
      [&s] { return std::string(to_string(s.platform.kind)); },
      [&s](const std::string& t) -> std::string {
        for (PlatformKind k : {PlatformKind::still, PlatformKind::sine, PlatformKind::sines,
                               PlatformKind::csv, PlatformKind::none})
          if (t == to_string(k)) {
            if (k == PlatformKind::sines && s.platform.sines.empty())
              return "motion sines needs the scenario's <sine> elements";
            if (k == PlatformKind::csv && s.platform.file.empty())
              return "motion csv needs a file: set platform.file";
            s.platform.kind = k;
            return "";
          }
        return word_problem("platform.motion", t);
      });
  add(
      "platform.file", "platform.file", [&s] { return s.platform.file; },
      [&s](const std::string& t) -> std::string {
        if (t.empty()) {  // no file: fine unless the motion is csv
          return s.platform.kind == PlatformKind::csv ? "motion csv needs a file name" : "";
        }
        std::string error;
        if (!PlatformMotion::from_csv(t, &error)) return error;
        s.platform.file = t;
        s.platform.kind = PlatformKind::csv;
        return "";
      });
  add("platform.ramp", "platform.ramp", number_of(s.platform.ramp),
      number_into(s.platform.ramp, "platform.ramp"));
  add("platform.roll.amplitude", "platform.roll.amplitude", roll_of(s, &Sine::amplitude),
      roll_into(s, &Sine::amplitude, "platform.roll.amplitude"));
  add("platform.roll.frequency", "platform.roll.frequency", roll_of(s, &Sine::frequency),
      roll_into(s, &Sine::frequency, "platform.roll.frequency"));
  add("platform.roll.phase", "platform.roll.phase", roll_of(s, &Sine::phase_deg),
      roll_into(s, &Sine::phase_deg, "platform.roll.phase"));
  // Bullet's solver and the mobility's reuse (docs/performance.md).
  const SimulationOptions defaults;
  auto whole_key = [&add](const std::string& key, std::optional<int>& ref, int fallback) {
    add(
        key, key, [&ref, fallback] { return xml::format_number(ref.value_or(fallback)); },
        [&ref, key](const std::string& t) -> std::string {
          double v = 0;
          if (std::string p = parse(t, v); !p.empty()) return p;
          if (std::string p = key_spec(key).range.problem(v); !p.empty()) return p;
          ref = static_cast<int>(v);
          return "";
        });
  };
  whole_key("simulation.solver_iterations", s.solver_iterations, defaults.solver_iterations);
  whole_key("simulation.mobility_interval", s.mobility_interval, defaults.mobility_interval);
  add(
      "simulation.solver_residual_threshold", "simulation.solver_residual_threshold",
      [&s, defaults] {
        return xml::format_number(
            s.solver_residual_threshold.value_or(defaults.solver_residual_threshold));
      },
      [&s](const std::string& t) -> std::string {
        double v = 0;
        const std::string p = number_into(v, "simulation.solver_residual_threshold")(t);
        if (p.empty()) s.solver_residual_threshold = v;
        return p;
      });
  add("simulation.factored_contacts", "simulation.factored_contacts", bool_of(s.factored_contacts),
      bool_into(s.factored_contacts));
  add("simulation.factored_limits", "simulation.factored_limits", bool_of(s.factored_limits),
      bool_into(s.factored_limits));
  add("simulation.row_space", "simulation.row_space", bool_of(s.row_space), bool_into(s.row_space));
  add("simulation.factored_dynamics", "simulation.factored_dynamics", bool_of(s.factored_dynamics),
      bool_into(s.factored_dynamics));
  add("guard.max_speed", "guard.max_speed", number_of(s.guard.max_speed),
      number_into(s.guard.max_speed, "guard.max_speed"));
  add("guard.max_angular_speed", "guard.max_angular_speed", number_of(s.guard.max_angular_speed),
      number_into(s.guard.max_angular_speed, "guard.max_angular_speed"));
  add("guard.max_limit_excess", "guard.max_limit_excess", number_of(s.guard.max_limit_excess_deg),
      number_into(s.guard.max_limit_excess_deg, "guard.max_limit_excess"));
  FallSpec& fall = s.fall;
  add("fall.stop", "fall.stop", bool_of(fall.stop), bool_into(fall.stop));
  add("fall.com_ratio", "fall.com_ratio", number_of(fall.com_ratio),
      number_into(fall.com_ratio, "fall.com_ratio"));
  add("fall.contact_tolerance", "fall.contact_tolerance", number_of(fall.contact_tolerance),
      number_into(fall.contact_tolerance, "fall.contact_tolerance"));
  add("fall.standing_com_ratio", "fall.standing_com_ratio", number_of(fall.standing_com_ratio),
      number_into(fall.standing_com_ratio, "fall.standing_com_ratio"));
  add(
      "fall.com_outside", "fall.com_outside",
      [&fall] {
        return fall.com_outside < 0 ? std::string("off") : xml::format_number(fall.com_outside);
      },
      [&fall](const std::string& t) -> std::string {
        if (t == "off") {
          fall.com_outside = -1;
          return "";
        }
        double v = 0;
        const std::string p = number_into(v, "fall.com_outside")(t);
        if (!p.empty()) return p + " (or off)";
        fall.com_outside = v;
        return "";
      });
  for (const Joint& j : m.joints) {
    if (j.dof() == 0) continue;
    for (const auto& c : j.coords) {
      const std::string coord = j.name + "." + c.name;
      add(
          "initial." + coord, "initial.<JOINT>.<COORD>",
          [&s, coord] {
            for (const auto& kv : s.initial_deg)
              if (kv.first == coord) return xml::format_number(kv.second);
            return std::string("0");
          },
          [&s, coord](const std::string& t) -> std::string {
            double v = 0;
            if (std::string p = number_into(v, "initial.<JOINT>.<COORD>")(t); !p.empty()) return p;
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
        "excitation." + m.muscles[i].name, "excitation.<MUSCLE>",
        [&sc] {
          return sc.kind == ScheduleKind::constant ? xml::format_number(sc.value) : sc.describe();
        },
        [&sc](const std::string& t) -> std::string {
          double v = 0;
          if (std::string p = number_into(v, "excitation.<MUSCLE>")(t); !p.empty()) return p;
          sc = ExcitationSchedule::constant_value(v);
          return "";
        });
  }
}

}  // namespace vibwalk::setup::keys
