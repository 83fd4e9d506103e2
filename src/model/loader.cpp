// Reads a subject model file into a Model: parse (this file), link and check (check.cpp),
// resolve the scaled values (resolve.cpp).
#include <tinyxml2.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "vibwalk/io/input_file.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/model/names.hpp"
#include "xml_reader.hpp"

namespace vibwalk {

namespace {

using tinyxml2::XMLElement;

// A required value that is missing or unreadable (already reported): range checks skip it.
const double kUnset = std::nan("");

std::optional<Eigen::Vector3d> parse_axis_token(const std::string& t) {
  if (t.size() != 2 || (t[0] != '+' && t[0] != '-')) return std::nullopt;
  const double s = t[0] == '+' ? 1.0 : -1.0;
  switch (t[1]) {
    case 'x':
      return Eigen::Vector3d(s, 0, 0);
    case 'y':
      return Eigen::Vector3d(0, s, 0);
    case 'z':
      return Eigen::Vector3d(0, 0, s);
    default:
      return std::nullopt;
  }
}

std::string default_kind(const std::string& name) {
  const auto n = name.size();
  if (n > 2 && name[n - 2] == '_' && (name[n - 1] == 'l' || name[n - 1] == 'r'))
    return name.substr(0, n - 2);
  return name;
}

const std::vector<std::string>& coord_names(JointType t) {
  static const std::vector<std::string> hinge{"flex"}, dbl{"flex", "abd"},
      ball{"flex", "abd", "rot"}, none{};
  switch (t) {
    case JointType::hinge:
      return hinge;
    case JointType::double_hinge:
      return dbl;
    case JointType::ball:
      return ball;
    case JointType::fixed:
      return none;
  }
  return none;
}

const char* default_axes(JointType t) {
  switch (t) {
    case JointType::hinge:
      return "+z";
    case JointType::double_hinge:
      return "+z +x";
    case JointType::ball:
      return "+z +x +y";
    case JointType::fixed:
      return "";
  }
  return "";
}

class ModelParser {
 public:
  ModelParser(const std::string& path, Diagnostics& diag) : r_(path, diag) {}

  std::optional<Model> parse(const tinyxml2::XMLDocument& doc) {
    const XMLElement* root = r_.root(doc, "vibwalk_model");
    if (!root) return std::nullopt;
    Model m;
    r_.check_attributes(root, {"name", "version"});
    r_.check_children(root, {"subject", "scale", "segments", "joints", "muscle_constants",
                             "muscles", "platform", "simulation"});
    m.name = r_.text(root, "name", false).value_or("");
    subject(root, m);
    segments(root, m);
    joints(root, m);
    constants(root->FirstChildElement("muscle_constants"), m.constants);
    muscles(root, m);
    platform(root->FirstChildElement("platform"), m.platform);
    simulation(root->FirstChildElement("simulation"), m.simulation);
    return m;
  }

 private:
  void subject(const XMLElement* root, Model& m) {
    const XMLElement* e = root->FirstChildElement("subject");
    if (!e) {
      r_.error(root, "<vibwalk_model> is missing required element <subject>");
    } else {
      r_.check_attributes(e, {"height", "mass", "reference_height", "reference_mass"});
      m.subject.height = r_.number(e, "height", true).value_or(kUnset);
      m.subject.mass = r_.number(e, "mass", true).value_or(kUnset);
      m.subject.reference_height = r_.number_or(e, "reference_height", m.subject.height);
      m.subject.reference_mass = r_.number_or(e, "reference_mass", m.subject.mass);
      m.subject.line = e->GetLineNum();
    }
    if (const XMLElement* s = root->FirstChildElement("scale")) {
      r_.check_attributes(s, {"length", "mass"});
      m.subject.scale_length = r_.number_or(s, "length", 1.0);
      m.subject.scale_mass = r_.number_or(s, "mass", 1.0);
    }
  }

  void segments(const XMLElement* root, Model& m) {
    const XMLElement* list = root->FirstChildElement("segments");
    if (!list) {
      r_.error(root, "<vibwalk_model> is missing required element <segments>");
      return;
    }
    r_.check_attributes(list, {"default_radius"});
    r_.check_children(list, {"segment"});
    const auto default_radius = r_.number(list, "default_radius", false);
    for (const XMLElement* e = list->FirstChildElement("segment"); e;
         e = e->NextSiblingElement("segment")) {
      r_.check_attributes(e, {"name", "length", "mass_fraction", "com", "com_from", "gyration",
                              "radius", "axis", "shape"});
      Segment s;
      s.line = e->GetLineNum();
      s.name = r_.text(e, "name", true).value_or("");
      const std::string shape = r_.text(e, "shape", false).value_or("capsule");
      if (shape == "sphere") {
        s.shape = ShapeKind::sphere;
      } else if (shape != "capsule") {
        r_.error(e,
                 "segment '" + s.name + "': shape must be capsule or sphere, got '" + shape + "'");
      }
      const bool capsule = s.shape == ShapeKind::capsule;
      s.length_ref = r_.number(e, "length", capsule).value_or(capsule ? kUnset : 0.0);
      s.mass_fraction = r_.number(e, "mass_fraction", true).value_or(kUnset);
      s.com_fraction = r_.number_or(e, "com", 0.5);
      const std::string from = r_.text(e, "com_from", false).value_or("proximal");
      if (from == "distal") {
        s.com_from_distal = true;
      } else if (from != "proximal") {
        r_.error(
            e, "segment '" + s.name + "': com_from must be proximal or distal, got '" + from + "'");
      }
      s.gyration = r_.vec3(e, "gyration", capsule).value_or(Eigen::Vector3d::Zero());
      const auto radius = r_.number(e, "radius", !default_radius.has_value());
      s.radius_ref = radius ? *radius : default_radius.value_or(0.0);
      if (const auto axis = r_.text(e, "axis", false)) {
        const auto a = parse_axis_token(*axis);
        if (a)
          s.axis = *a;
        else
          r_.error(e, "segment '" + s.name + "': axis must be one of +x -x +y -y +z -z, got '" +
                          *axis + "'");
      }
      m.segments.push_back(s);
    }
  }

  void joints(const XMLElement* root, Model& m) {
    const XMLElement* list = root->FirstChildElement("joints");
    if (!list) {
      r_.error(root, "<vibwalk_model> is missing required element <joints>");
      return;
    }
    r_.check_attributes(list, {});
    r_.check_children(list, {"joint"});
    for (const XMLElement* e = list->FirstChildElement("joint"); e;
         e = e->NextSiblingElement("joint")) {
      r_.check_attributes(e, {"name", "kind", "type", "locked", "parent", "child", "position",
                              "child_position", "axes"});
      r_.check_children(e, {"limits", "passive"});
      Joint j;
      j.line = e->GetLineNum();
      j.name = r_.text(e, "name", true).value_or("");
      j.kind = r_.text(e, "kind", false).value_or(default_kind(j.name));
      if (const auto type = r_.text(e, "type", true)) {
        const auto t = joint_type_from_string(*type);
        if (t)
          j.type = *t;
        else
          r_.error(e, "joint '" + j.name +
                          "': type must be hinge, double_hinge, ball or fixed, got '" + *type +
                          "'");
      }
      j.locked = r_.boolean(e, "locked", false).value_or(false);
      j.parent = r_.text(e, "parent", true).value_or("");
      j.child = r_.text(e, "child", true).value_or("");
      if (const auto p = r_.vec3(e, "position", false)) {
        j.position_ref = *p;
        j.position_given = true;
      }
      if (const auto p = r_.vec3(e, "child_position", false)) {
        j.child_position_ref = *p;
        j.child_position_given = true;
      }
      const auto& names = coord_names(j.type);
      const std::string axes_text = r_.text(e, "axes", false).value_or(default_axes(j.type));
      const auto tokens = split_words(axes_text);
      if (tokens.size() != names.size()) {
        r_.error(e, "joint '" + j.name + "': a " + to_string(j.type) + " joint needs " +
                        std::to_string(names.size()) + " axes, got " +
                        std::to_string(tokens.size()) + " ('" + axes_text + "')");
      }
      for (size_t k = 0; k < names.size(); ++k) {
        JointCoordinate c;
        c.name = names[k];
        c.axis = Eigen::Vector3d::UnitZ();
        if (k < tokens.size()) {
          const auto a = parse_axis_token(tokens[k]);
          if (a)
            c.axis = *a;
          else
            r_.error(e, "joint '" + j.name + "': axis must be one of +x -x +y -y +z -z, got '" +
                            tokens[k] + "'");
        }
        j.coords.push_back(c);
      }
      if (const XMLElement* lim = e->FirstChildElement("limits")) {
        std::vector<std::string> known(names.begin(), names.end());
        r_.check_attributes(lim, known);
        for (auto& c : j.coords) {
          if (const auto v = r_.numbers(lim, c.name.c_str(), false, 2)) {
            c.lo_deg = (*v)[0];
            c.hi_deg = (*v)[1];
          }
        }
      }
      if (const XMLElement* pas = e->FirstChildElement("passive")) {
        r_.check_attributes(pas, {"stiffness", "damping", "rest"});
        j.stiffness = r_.number_or(pas, "stiffness", 0.0);
        j.damping = r_.number_or(pas, "damping", 0.0);
        if (const auto rest = r_.numbers(pas, "rest", false, j.coords.size())) {
          for (size_t k = 0; k < j.coords.size(); ++k) j.coords[k].rest_deg = (*rest)[k];
        }
      }
      m.joints.push_back(j);
    }
  }

  void constants(const XMLElement* e, MuscleConstants& c) {
    if (!e) return;
    c.line = e->GetLineNum();
    r_.check_attributes(
        e, {"w", "c", "N", "K", "eps_ref", "tau_act", "fl_exponent", "a_min", "neural_delay",
            "activation_integrator", "solver_tolerance", "solver_max_iterations"});
    c.w = r_.number_or(e, "w", c.w);
    c.c = r_.number_or(e, "c", c.c);
    c.N = r_.number_or(e, "N", c.N);
    c.K = r_.number_or(e, "K", c.K);
    c.eps_ref = r_.number_or(e, "eps_ref", c.eps_ref);
    c.tau_act = r_.number_or(e, "tau_act", c.tau_act);
    c.fl_exponent = r_.number_or(e, "fl_exponent", c.fl_exponent);
    c.a_min = r_.number_or(e, "a_min", c.a_min);
    c.neural_delay = r_.number_or(e, "neural_delay", c.neural_delay);
    c.solver_tolerance = r_.number_or(e, "solver_tolerance", c.solver_tolerance);
    c.solver_max_iterations =
        r_.integer(e, "solver_max_iterations", false).value_or(c.solver_max_iterations);
    if (const auto s = r_.text(e, "activation_integrator", false)) {
      const auto a = integrator_from_string(*s);
      if (a)
        c.integrator = *a;
      else
        r_.error(e, "activation_integrator must be exact or forward_euler, got '" + *s + "'");
    }
  }

  void path_point(const XMLElement* e, Muscle& mu) {
    r_.check_attributes(e, {"segment", "at"});
    PathPoint p;
    p.line = e->GetLineNum();
    p.segment = r_.text(e, "segment", true).value_or("");
    p.at_ref = r_.vec3(e, "at", true).value_or(Eigen::Vector3d::Zero());
    mu.points.push_back(p);
  }

  void points_path(const XMLElement* path, Muscle& mu) {
    mu.path_line = path->GetLineNum();
    r_.check_children(path, {"origin", "via", "insertion"});
    const XMLElement* o = path->FirstChildElement("origin");
    const XMLElement* in = path->FirstChildElement("insertion");
    if (!o) r_.error(path, "muscle '" + mu.name + "': a points path needs an <origin>");
    if (!in) r_.error(path, "muscle '" + mu.name + "': a points path needs an <insertion>");
    if (o) path_point(o, mu);
    for (const XMLElement* v = path->FirstChildElement("via"); v; v = v->NextSiblingElement("via"))
      path_point(v, mu);
    if (in) path_point(in, mu);
    if (const auto ref = r_.text(path, "reference", false)) {
      for (const auto& tok : split_words(*ref)) {
        const auto eq = tok.find('=');
        const auto v =
            eq == std::string::npos ? std::nullopt : xml::parse_number(tok.substr(eq + 1));
        if (!v) {
          r_.error(path, "muscle '" + mu.name + "': reference entries are joint.coord=deg, got '" +
                             tok + "'");
          continue;
        }
        mu.reference_deg.emplace_back(tok.substr(0, eq), *v);
      }
    }
  }

  void joint_angle_path(const XMLElement* path, Muscle& mu) {
    mu.joint_angle_line = path->GetLineNum();
    r_.check_children(path, {"joint"});
    for (const XMLElement* j = path->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint")) {
      r_.check_attributes(j, {"name", "coordinate", "r", "phi_max", "phi_ref", "rho", "sign",
                              "offset", "direction"});
      CrossedJoint c;
      c.line = j->GetLineNum();
      c.joint = r_.text(j, "name", true).value_or("");
      c.coordinate = r_.text(j, "coordinate", false).value_or("flex");
      c.r_ref = r_.number(j, "r", true).value_or(kUnset);
      const auto pm = r_.number(j, "phi_max", false);
      c.hip_like = !pm.has_value();
      c.phi_max_deg = pm.value_or(0.0);
      c.phi_ref_deg = r_.number(j, "phi_ref", true).value_or(0.0);
      c.rho = r_.number_or(j, "rho", 1.0);
      c.sign = r_.number_or(j, "sign", 1.0);
      c.offset_deg = r_.number_or(j, "offset", 0.0);
      c.direction = r_.number_or(j, "direction", 1.0);
      mu.crossed.push_back(c);
    }
    if (mu.crossed.empty())
      r_.error(path, "muscle '" + mu.name + "': a joint_angle path needs at least one <joint>");
  }

  void muscles(const XMLElement* root, Model& m) {
    const XMLElement* list = root->FirstChildElement("muscles");
    if (!list) return;  // a model without muscles is allowed
    r_.check_attributes(list, {});
    r_.check_children(list, {"muscle"});
    for (const XMLElement* e = list->FirstChildElement("muscle"); e;
         e = e->NextSiblingElement("muscle")) {
      r_.check_attributes(e, {"name", "f_max", "l_opt", "v_max", "l_slack", "solver", "path"});
      r_.check_children(e, {"path"});
      Muscle mu;
      mu.line = e->GetLineNum();
      mu.name = r_.text(e, "name", true).value_or("");
      mu.f_max_ref = r_.number(e, "f_max", true).value_or(kUnset);
      mu.l_opt_ref = r_.number(e, "l_opt", true).value_or(kUnset);
      mu.v_max = r_.number(e, "v_max", true).value_or(kUnset);
      const auto slack = r_.text(e, "l_slack", true);
      if (slack && *slack == "geometry") {
        mu.l_slack_from_geometry = true;
      } else if (slack) {
        mu.l_slack_ref = r_.number(e, "l_slack", true).value_or(kUnset);
      }
      mu.solver = m.simulation.solver;
      if (const auto s = r_.text(e, "solver", false)) {
        const auto k = solver_from_string(*s);
        if (k) {
          mu.solver = *k;
          mu.solver_given = true;
        } else {
          r_.error(e, "muscle '" + mu.name +
                          "': solver must be newton_raphson or velocity_integration, got '" + *s +
                          "'");
        }
      }
      const XMLElement* first = e->FirstChildElement("path");
      if (!first) {
        r_.error(e, "muscle '" + mu.name + "' is missing required element <path>");
        m.muscles.push_back(mu);
        continue;
      }
      bool has_points = false, has_joint_angle = false;
      std::string first_kind;
      for (const XMLElement* path = first; path; path = path->NextSiblingElement("path")) {
        r_.check_attributes(path, {"kind", "reference"});
        const std::string kind = r_.text(path, "kind", true).value_or("points");
        if (first_kind.empty()) first_kind = kind;
        bool& seen = kind == "joint_angle" ? has_joint_angle : has_points;
        if ((kind == "points" || kind == "joint_angle") && seen) {
          r_.error(path, "muscle '" + mu.name + "' has more than one <path kind=\"" + kind + "\">");
          continue;
        }
        if (kind == "points") {
          has_points = true;
          points_path(path, mu);
        } else if (kind == "joint_angle") {
          has_joint_angle = true;
          joint_angle_path(path, mu);
        } else {
          r_.error(path, "muscle '" + mu.name +
                             "': path kind must be points or joint_angle, got '" + kind + "'");
        }
      }
      // The active path: the muscle's `path` attribute, else the first <path>.
      const char* given = e->Attribute("path");
      const std::string active = given ? given : first_kind;
      if (active == "points" && has_points) {
        mu.path_kind = PathKind::points;
      } else if (active == "joint_angle" && has_joint_angle) {
        mu.path_kind = PathKind::joint_angle;
      } else if (given && (active == "points" || active == "joint_angle")) {
        r_.error(e, "muscle '" + mu.name + "': path=\"" + active +
                        "\" but it has no <path kind=\"" + active + "\">");
      } else if (given) {
        r_.error(e, "muscle '" + mu.name + "': path must be points or joint_angle, got '" + active +
                        "'");
      }
      mu.path_given = e->Attribute("path") != nullptr;
      m.muscles.push_back(mu);
    }
  }

  void platform(const XMLElement* e, Platform& p) {
    if (!e) return;
    r_.check_attributes(
        e, {"size", "friction", "restitution", "contact_stiffness", "contact_damping"});
    p.line = e->GetLineNum();
    p.size = r_.vec3(e, "size", false).value_or(p.size);
    p.friction = r_.number_or(e, "friction", p.friction);
    p.restitution = r_.number_or(e, "restitution", p.restitution);
    p.contact_stiffness = r_.number_or(e, "contact_stiffness", p.contact_stiffness);
    p.contact_damping = r_.number_or(e, "contact_damping", p.contact_damping);
  }

  void simulation(const XMLElement* e, SimulationDefaults& s) {
    if (!e) return;
    s.line = e->GetLineNum();
    r_.check_attributes(e, {"substep", "solver", "leg_self_collision", "gravity"});
    s.substep = r_.number_or(e, "substep", s.substep);
    s.gravity = r_.number_or(e, "gravity", s.gravity);
    s.leg_self_collision = r_.boolean(e, "leg_self_collision", false).value_or(false);
    if (const auto v = r_.text(e, "solver", false)) {
      const auto k = solver_from_string(*v);
      if (k)
        s.solver = *k;
      else
        r_.error(e, "solver must be newton_raphson or velocity_integration, got '" + *v + "'");
    }
  }

 public:
  xml::Reader r_;
};

}  // namespace

std::optional<Model> load_model_from_string(const std::string& text, const std::string& path,
                                            Diagnostics& diag) {
  tinyxml2::XMLDocument doc;
  if (!xml::parse_document(doc, text, path, diag)) return std::nullopt;
  ModelParser parser(path, diag);
  auto m = parser.parse(doc);
  if (!m) return std::nullopt;
  m->source_path = path;
  const bool parse_errors = diag.has_errors();
  check_model(*m, path, diag);
  if (parse_errors || diag.has_errors()) return std::nullopt;
  resolve_model(*m);
  if (!check_resolved_model(*m, path, diag)) return std::nullopt;
  for (const auto& mu : m->muscles)
    if (mu.l_slack_from_geometry && !(mu.l_slack > 0))
      diag.error(path, mu.line,
                 "muscle '" + mu.name + "': l_slack from the geometry is not positive (" +
                     xml::format_number(mu.l_slack) +
                     " m): the path is shorter than l_opt at its reference pose");
  if (diag.has_errors()) return std::nullopt;
  return m;
}

std::optional<Model> load_model(const std::string& path, Diagnostics& diag) {
  io::InputError e;
  const auto text = io::read_input_file(path, "model file", &e);
  if (!text) {
    diag.error(path, e.line, e.message);
    return std::nullopt;
  }
  return load_model_from_string(*text, path, diag);
}

}  // namespace vibwalk
