// The model's keys: subject, scale, muscle constants, segments, joints, muscles, platform
// and simulation values of the model file. Setting one re-resolves the model.
#include <cmath>

#include "parameter_builder.hpp"
#include "xml_reader.hpp"

namespace vibwalk::setup::keys {

namespace {

Setter solver_into(Muscle& u) {
  return [&u](const std::string& t) -> std::string {
    const auto v = solver_from_string(t);
    if (!v) return word_problem("muscle.<MUSCLE>.solver", t);
    u.solver = *v;
    u.solver_given = true;
    return "";
  };
}

void add_muscle_keys(Adder& add, Muscle& u) {
  const std::string p = "muscle." + u.name + ".";
  add(p + "f_max", "muscle.<MUSCLE>.f_max", number_of(u.f_max_ref),
      number_into(u.f_max_ref, "muscle.<MUSCLE>.f_max"));
  add(p + "l_opt", "muscle.<MUSCLE>.l_opt", number_of(u.l_opt_ref),
      number_into(u.l_opt_ref, "muscle.<MUSCLE>.l_opt"));
  add(p + "v_max", "muscle.<MUSCLE>.v_max", number_of(u.v_max),
      number_into(u.v_max, "muscle.<MUSCLE>.v_max"));
  add(
      p + "l_slack", "muscle.<MUSCLE>.l_slack",
      [&u] {
        return u.l_slack_from_geometry ? std::string("geometry")
                                       : xml::format_number(u.l_slack_ref);
      },
      [&u](const std::string& t) -> std::string {
        if (t == "geometry") {
          u.l_slack_from_geometry = true;
          return "";
        }
        const std::string p2 = number_into(u.l_slack_ref, "muscle.<MUSCLE>.l_slack")(t);
        if (p2.empty()) u.l_slack_from_geometry = false;
        return p2;
      });
  for (size_t pi = 0; pi < u.points.size(); ++pi) {
    PathPoint& pt = u.points[pi];
    add(
        p + "point." + std::to_string(pi) + ".at", "muscle.<MUSCLE>.point.<I>.at",
        [&pt] { return xml::format_vec3(pt.at_ref); }, vec3_into(pt.at_ref));
  }
  if (!u.points.empty() && !u.crossed.empty())
    add(
        p + "path", "muscle.<MUSCLE>.path", [&u] { return std::string(to_string(u.path_kind)); },
        [&u](const std::string& t) -> std::string {
          if (t == "points")
            u.path_kind = PathKind::points;
          else if (t == "joint_angle")
            u.path_kind = PathKind::joint_angle;
          else
            return word_problem("muscle.<MUSCLE>.path", t);
          u.path_given = true;
          return "";
        });
  add(
      p + "solver", "muscle.<MUSCLE>.solver", [&u] { return std::string(to_string(u.solver)); },
      solver_into(u));
}

}  // namespace

void add_model_keys(Adder& add, Model& m) {
  Subject& sj = m.subject;
  for (const auto& [key, ref] : {std::pair<const char*, double*>{"subject.height", &sj.height},
                                 {"subject.mass", &sj.mass},
                                 {"subject.reference_height", &sj.reference_height},
                                 {"subject.reference_mass", &sj.reference_mass},
                                 {"scale.length", &sj.scale_length},
                                 {"scale.mass", &sj.scale_mass}})
    add(key, key, number_of(*ref), number_into(*ref, key));

  MuscleConstants& k = m.constants;
  for (const auto& [key, ref] : {std::pair<const char*, double*>{"constants.w", &k.w},
                                 {"constants.c", &k.c},
                                 {"constants.N", &k.N},
                                 {"constants.K", &k.K},
                                 {"constants.eps_ref", &k.eps_ref},
                                 {"constants.tau_act", &k.tau_act},
                                 {"constants.fl_exponent", &k.fl_exponent},
                                 {"constants.a_min", &k.a_min},
                                 {"constants.neural_delay", &k.neural_delay},
                                 {"constants.solver_tolerance", &k.solver_tolerance}})
    add(key, key, number_of(*ref), number_into(*ref, key));
  add(
      "constants.solver_max_iterations", "constants.solver_max_iterations",
      [&k] { return std::to_string(k.solver_max_iterations); },
      [&k](const std::string& t) -> std::string {
        double v = 0;
        if (std::string p = parse(t, v); !p.empty()) return p;
        if (std::string p = key_spec("constants.solver_max_iterations").range.problem(v);
            !p.empty())
          return p;
        k.solver_max_iterations = static_cast<int>(v);
        return "";
      });

  for (Segment& g : m.segments) {
    const std::string p = "segment." + g.name + ".";
    if (g.shape == ShapeKind::capsule)
      add(p + "length", "segment.<SEGMENT>.length", number_of(g.length_ref),
          number_into(g.length_ref, "segment.<SEGMENT>.length"));
    add(p + "mass_fraction", "segment.<SEGMENT>.mass_fraction", number_of(g.mass_fraction),
        number_into(g.mass_fraction, "segment.<SEGMENT>.mass_fraction"));
    if (g.shape == ShapeKind::capsule)
      add(p + "com", "segment.<SEGMENT>.com", number_of(g.com_fraction),
          number_into(g.com_fraction, "segment.<SEGMENT>.com"));
    add(p + "radius", "segment.<SEGMENT>.radius", number_of(g.radius_ref),
        number_into(g.radius_ref, "segment.<SEGMENT>.radius"));
  }
  for (Joint& j : m.joints) {
    const std::string p = "joint." + j.name + ".";
    add(p + "stiffness", "joint.<JOINT>.stiffness", number_of(j.stiffness),
        number_into(j.stiffness, "joint.<JOINT>.stiffness"));
    add(p + "damping", "joint.<JOINT>.damping", number_of(j.damping),
        number_into(j.damping, "joint.<JOINT>.damping"));
    if (j.type != JointType::fixed)
      add(p + "locked", "joint.<JOINT>.locked", bool_of(j.locked), bool_into(j.locked));
    for (JointCoordinate& c : j.coords) {
      add(p + c.name + ".lo", "joint.<JOINT>.<COORD>.lo", number_of(c.lo_deg),
          number_into(c.lo_deg, "joint.<JOINT>.<COORD>.lo"));
      add(p + c.name + ".hi", "joint.<JOINT>.<COORD>.hi", number_of(c.hi_deg),
          number_into(c.hi_deg, "joint.<JOINT>.<COORD>.hi"));
      add(p + c.name + ".rest", "joint.<JOINT>.<COORD>.rest", number_of(c.rest_deg),
          number_into(c.rest_deg, "joint.<JOINT>.<COORD>.rest"));
    }
  }
  for (Muscle& u : m.muscles) add_muscle_keys(add, u);
  Platform& pl = m.platform;
  for (const auto& [key, ref] : {std::pair<const char*, double*>{"platform.friction", &pl.friction},
                                 {"platform.restitution", &pl.restitution},
                                 {"platform.contact_stiffness", &pl.contact_stiffness},
                                 {"platform.contact_damping", &pl.contact_damping},
                                 {"platform.size.x", &pl.size[0]},
                                 {"platform.size.y", &pl.size[1]},
                                 {"platform.size.z", &pl.size[2]}})
    add(key, key, number_of(*ref), number_into(*ref, key));
  add("simulation.gravity", "simulation.gravity", number_of(m.simulation.gravity),
      number_into(m.simulation.gravity, "simulation.gravity"));
  add("simulation.leg_self_collision", "simulation.leg_self_collision",
      bool_of(m.simulation.leg_self_collision), bool_into(m.simulation.leg_self_collision));
}

}  // namespace vibwalk::setup::keys
