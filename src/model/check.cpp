// Links a parsed model's names to indices and checks ranges, references and the tree.
#include <cmath>
#include <set>

#include "vibwalk/model/loader.hpp"
#include "vibwalk/model/names.hpp"
#include "xml_reader.hpp"

namespace vibwalk {

namespace {

using xml::format_number;

// Not > 0, and readable (NaN marks a value already reported as missing or unreadable).
bool bad_positive(double v) {
  return !std::isnan(v) && !(v > 0);
}

class Checker {
 public:
  Checker(Model& m, const std::string& path, Diagnostics& d) : m_(m), path_(path), d_(d) {}

  void run() {
    subject();
    segments();
    order_tree();
    joints();
    muscles();
    constants();
    platform_and_simulation();
  }

 private:
  void err(int line, const std::string& msg) { d_.error(path_, line, msg); }
  /// A value that has a --set key, in the key table's words (src/setup/key_specs.cpp):
  /// "key 'constants.a_min': must be in [0, 1), got 1".
  void key_err(int line, const std::string& key, const std::string& rule, double v) {
    err(line, "key '" + key + "': must be " + rule + ", got " + format_number(v));
  }
  void fraction(int line, const std::string& owner, const std::string& name, double v) {
    if (std::isnan(v)) return;  // unreadable: already reported
    if (!(v >= 0 && v <= 1))
      err(line, owner + ": " + name + " must be in [0, 1], got " + format_number(v));
  }
  int find_segment(int line, const std::string& owner, const std::string& name) {
    const int i = m_.segment_index(name);
    if (i < 0) {
      err(line,
          owner + ": unknown segment '" + name + "'" + did_you_mean(name, m_.segment_names()));
    }
    return i;
  }

  void subject() {
    const auto& s = m_.subject;
    const int line = s.line;
    if (bad_positive(s.height)) key_err(line, "subject.height", "> 0", s.height);
    if (bad_positive(s.mass)) key_err(line, "subject.mass", "> 0", s.mass);
    // The references default to the subject's own values: report them only when written.
    if (s.reference_height != s.height && bad_positive(s.reference_height))
      key_err(line, "subject.reference_height", "> 0", s.reference_height);
    if (s.reference_mass != s.mass && bad_positive(s.reference_mass))
      key_err(line, "subject.reference_mass", "> 0", s.reference_mass);
    if (!(s.scale_length > 0))
      err(line, "scale length must be > 0, got " + format_number(s.scale_length));
    if (!(s.scale_mass > 0))
      err(line, "scale mass must be > 0, got " + format_number(s.scale_mass));
  }

  void segments() {
    std::set<std::string> seen;
    double sum = 0;
    for (const auto& s : m_.segments) {
      const std::string owner = "segment '" + s.name + "'";
      if (s.name.empty()) continue;  // reported as a missing attribute
      if (!seen.insert(s.name).second) err(s.line, "segment '" + s.name + "' is defined twice");
      if (s.shape == ShapeKind::capsule && bad_positive(s.length_ref))
        err(s.line, owner + ": length must be > 0, got " + format_number(s.length_ref));
      if (!(s.radius_ref > 0))
        err(s.line, owner + ": radius must be > 0, got " + format_number(s.radius_ref));
      fraction(s.line, owner, "mass_fraction", s.mass_fraction);
      fraction(s.line, owner, "com", s.com_fraction);
      for (int k = 0; k < 3; ++k)
        if (!(s.gyration[k] >= 0 && s.gyration[k] <= 1)) {
          err(s.line,
              owner + ": gyration values must be in [0, 1], got " + xml::format_vec3(s.gyration));
          break;
        }
      if (s.mass_fraction == 0 && s.shape == ShapeKind::capsule)
        err(s.line, owner +
                        ": mass_fraction must be > 0 for a capsule (only contact spheres may "
                        "be massless)");
      sum += s.mass_fraction;
    }
    if (!m_.segments.empty() && std::fabs(sum - 1.0) > 0.01)
      d_.warning(
          path_, m_.segments.front().line,
          "segment mass fractions sum to " + format_number(sum) + ", not 1 (more than 1% off)");
  }

  // Links joint ends, checks that the joints form one tree, and moves its root first.
  void order_tree() {
    const size_t n = m_.segments.size();
    std::vector<int> parent_joint(n, -1);
    std::set<std::string> seen;
    bool linked = true;
    for (size_t ji = 0; ji < m_.joints.size(); ++ji) {
      auto& j = m_.joints[ji];
      const std::string owner = "joint '" + j.name + "'";
      if (!j.name.empty() && !seen.insert(j.name).second)
        err(j.line, "joint '" + j.name + "' is defined twice");
      j.parent_index = j.parent.empty() ? -1 : find_segment(j.line, owner, j.parent);
      j.child_index = j.child.empty() ? -1 : find_segment(j.line, owner, j.child);
      if (j.parent_index < 0 || j.child_index < 0) {
        linked = false;
        continue;
      }
      if (j.parent_index == j.child_index) {
        err(j.line, owner + ": parent and child are the same segment '" + j.parent + "'");
        linked = false;
        continue;
      }
      if (parent_joint[j.child_index] >= 0) {
        err(j.line, "segment '" + j.child + "' is the child of more than one joint ('" +
                        m_.joints[parent_joint[j.child_index]].name + "' and '" + j.name +
                        "'): the joints must form one tree");
        linked = false;
        continue;
      }
      parent_joint[j.child_index] = static_cast<int>(ji);
    }
    if (!linked || n == 0) return;
    std::vector<int> roots;
    for (size_t i = 0; i < n; ++i)
      if (parent_joint[i] < 0) roots.push_back(static_cast<int>(i));
    if (roots.size() != 1) {
      if (roots.empty()) {
        // Every segment has a parent joint: report the one above the first segment.
        err(m_.joints[parent_joint[0]].line, "the joints form a cycle: no segment is the root");
      } else {
        std::string names;
        for (size_t k = 0; k < roots.size(); ++k)
          names += (k ? ", '" : "'") + m_.segments[roots[k]].name + "'";
        err(m_.segments[roots[1]].line,
            "the joints do not form one tree: " + std::to_string(roots.size()) +
                " segments have no parent joint (" + names + ")");
      }
      return;
    }
    // Reachability from the root (a cycle elsewhere leaves segments unreached).
    std::vector<bool> reached(n, false);
    reached[roots[0]] = true;
    bool progress = true;
    while (progress) {
      progress = false;
      for (const auto& j : m_.joints)
        if (reached[j.parent_index] && !reached[j.child_index]) {
          reached[j.child_index] = true;
          progress = true;
        }
    }
    for (size_t i = 0; i < n; ++i)
      if (!reached[i]) {
        err(m_.segments[i].line, "segment '" + m_.segments[i].name +
                                     "' is not connected to the root '" +
                                     m_.segments[roots[0]].name + "' (the joints form a cycle)");
        return;
      }
    if (roots[0] != 0) {
      Segment root = m_.segments[roots[0]];
      m_.segments.erase(m_.segments.begin() + roots[0]);
      m_.segments.insert(m_.segments.begin(), root);
    }
    for (auto& j : m_.joints) {
      j.parent_index = m_.segment_index(j.parent);
      j.child_index = m_.segment_index(j.child);
    }
    tree_ok_ = true;
  }

  void joints() {
    for (const auto& j : m_.joints) {
      const std::string owner = "joint '" + j.name + "'";
      for (const auto& c : j.coords)
        if (c.lo_deg > c.hi_deg)
          err(j.line, owner + ": limit '" + c.name + "' has lo " + format_number(c.lo_deg) +
                          " > hi " + format_number(c.hi_deg));
      if (!(j.stiffness >= 0))
        err(j.line, owner + ": stiffness must be >= 0, got " + format_number(j.stiffness));
      if (!(j.damping >= 0))
        err(j.line, owner + ": damping must be >= 0, got " + format_number(j.damping));
    }
  }

  void muscles() {
    std::set<std::string> seen;
    for (auto& mu : m_.muscles) {
      const std::string owner = "muscle '" + mu.name + "'";
      if (!mu.name.empty() && !seen.insert(mu.name).second)
        err(mu.line, "muscle '" + mu.name + "' is defined twice");
      if (bad_positive(mu.f_max_ref))
        err(mu.line, owner + ": f_max must be > 0, got " + format_number(mu.f_max_ref));
      if (bad_positive(mu.l_opt_ref))
        err(mu.line, owner + ": l_opt must be > 0, got " + format_number(mu.l_opt_ref));
      if (bad_positive(mu.v_max))
        err(mu.line, owner + ": v_max must be > 0, got " + format_number(mu.v_max));
      if (!mu.l_slack_from_geometry && bad_positive(mu.l_slack_ref))
        err(mu.line, owner + ": l_slack must be > 0 (or \"geometry\"), got " +
                         format_number(mu.l_slack_ref));
      for (auto& p : mu.points)
        if (!p.segment.empty()) p.segment_index = find_segment(p.line, owner, p.segment);
      for (const auto& [key, value] : mu.reference_deg) {
        (void)value;
        if (!coordinate_exists(key))
          err(mu.path_line, owner + ": reference names unknown joint coordinate '" + key + "'");
      }
      if (mu.l_slack_from_geometry && mu.points.empty())
        err(mu.line, owner + ": l_slack=\"geometry\" needs a points path");
      for (auto& c : mu.crossed) {
        c.joint_index = m_.joint_index(c.joint);
        if (c.joint_index < 0) {
          std::vector<std::string> names;
          for (const auto& j : m_.joints) names.push_back(j.name);
          err(c.line, owner + ": unknown joint '" + c.joint + "'" + did_you_mean(c.joint, names));
          continue;
        }
        c.coord_index = -1;
        const auto& coords = m_.joints[c.joint_index].coords;
        for (size_t k = 0; k < coords.size(); ++k)
          if (coords[k].name == c.coordinate) c.coord_index = static_cast<int>(k);
        if (c.coord_index < 0)
          err(c.line, owner + ": joint '" + c.joint + "' has no coordinate '" + c.coordinate + "'");
        if (bad_positive(c.r_ref))
          err(c.line, owner + ": r must be > 0, got " + format_number(c.r_ref));
        if (!(c.rho > 0)) err(c.line, owner + ": rho must be > 0, got " + format_number(c.rho));
        if (c.sign != 1 && c.sign != -1)
          err(c.line, owner + ": sign must be 1 or -1, got " + format_number(c.sign));
        if (c.direction != 1 && c.direction != -1)
          err(c.line, owner + ": direction must be 1 or -1, got " + format_number(c.direction));
      }
    }
  }

  bool coordinate_exists(const std::string& key) const {
    const auto dot = key.find('.');
    if (dot == std::string::npos) return false;
    const int j = m_.joint_index(key.substr(0, dot));
    if (j < 0) return false;
    for (const auto& c : m_.joints[j].coords)
      if (c.name == key.substr(dot + 1)) return true;
    return false;
  }

  void constants() {
    const auto& c = m_.constants;
    // The ranges of the key table's constants.* keys.
    const auto check = [&](bool ok, const char* name, const char* rule, double v) {
      if (!ok) key_err(c.line, std::string("constants.") + name, rule, v);
    };
    check(c.w > 0, "w", "> 0", c.w);
    check(c.c < 0, "c", "< 0", c.c);
    check(c.N > 1, "N", "> 1", c.N);
    check(c.K > 0, "K", "> 0", c.K);
    check(c.eps_ref > 0, "eps_ref", "> 0", c.eps_ref);
    check(c.tau_act > 0, "tau_act", "> 0", c.tau_act);
    check(c.fl_exponent > 0, "fl_exponent", "> 0", c.fl_exponent);
    check(c.a_min >= 0 && c.a_min < 1, "a_min", "in [0, 1)", c.a_min);
    check(c.neural_delay >= 0, "neural_delay", ">= 0", c.neural_delay);
    check(c.solver_tolerance > 0, "solver_tolerance", "> 0", c.solver_tolerance);
    check(c.solver_max_iterations >= 1 && c.solver_max_iterations <= 1000000,
          "solver_max_iterations", "a whole number in [1, 1000000]", c.solver_max_iterations);
  }

  void platform_and_simulation() {
    const auto& p = m_.platform;
    for (int k = 0; k < 3; ++k)
      if (!(p.size[k] > 0)) {
        err(p.line, "platform size must be > 0 in x, y and z, got " + xml::format_vec3(p.size));
        break;
      }
    if (!(p.friction >= 0)) key_err(p.line, "platform.friction", ">= 0", p.friction);
    if (!(p.restitution >= 0 && p.restitution <= 1))
      key_err(p.line, "platform.restitution", "in [0, 1]", p.restitution);
    if (!(p.contact_stiffness >= 0))
      key_err(p.line, "platform.contact_stiffness", ">= 0", p.contact_stiffness);
    if (!(p.contact_damping >= 0))
      key_err(p.line, "platform.contact_damping", ">= 0", p.contact_damping);
    const auto& s = m_.simulation;
    if (!(s.substep > 0 && s.substep <= 0.1))
      err(s.line, "simulation substep must be in (0, 0.1] s, got " + format_number(s.substep));
    if (!(s.gravity >= 0)) key_err(s.line, "simulation.gravity", ">= 0", s.gravity);
  }

  Model& m_;
  const std::string& path_;
  Diagnostics& d_;
  bool tree_ok_ = false;
};

}  // namespace

void check_model(Model& model, const std::string& path, Diagnostics& diag) {
  Checker(model, path, diag).run();
}

}  // namespace vibwalk
