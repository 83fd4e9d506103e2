// The resolved (scaled, overridden) values of a model must be finite: the file's values
// are range-checked as written, but a product of two in-range values can overflow (a
// height of 1e300 m scales every length to inf).
#include <cmath>
#include <string>

#include "vibwalk/model/loader.hpp"
#include "xml_reader.hpp"

namespace vibwalk {

namespace {

bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

}  // namespace

bool check_resolved_model(const Model& m, const std::string& path, Diagnostics& diag) {
  bool ok = true;
  // The first value only: one overflow (a huge height) makes many values non-finite.
  auto bad = [&](int line, const std::string& owner, const char* what, const std::string& value) {
    if (!ok) return;
    ok = false;
    diag.error(path, line,
               owner + ": " + what + " is " + value +
                   " after scaling to the subject and the overrides (the values as written "
                   "are within range; their product is not)");
  };
  auto num = [&](int line, const std::string& owner, const char* what, double v) {
    if (!std::isfinite(v)) bad(line, owner, what, xml::format_number(v));
  };
  auto vec = [&](int line, const std::string& owner, const char* what, const Eigen::Vector3d& v) {
    if (!finite(v)) bad(line, owner, what, "'" + xml::format_vec3(v) + "'");
  };
  num(0, "subject", "the length factor", m.subject.length_factor());
  num(0, "subject", "the total mass", m.subject.mass_total());
  for (const Segment& s : m.segments) {
    const std::string o = "segment '" + s.name + "'";
    num(s.line, o, "the length", s.length);
    num(s.line, o, "the mass", s.mass);
    num(s.line, o, "the radius", s.radius);
    vec(s.line, o, "the inertia", s.inertia);
  }
  for (const Joint& j : m.joints) {
    const std::string o = "joint '" + j.name + "'";
    vec(j.line, o, "the pivot in the parent", j.position);
    vec(j.line, o, "the pivot in the child", j.child_position);
  }
  for (const Muscle& mu : m.muscles) {
    const std::string o = "muscle '" + mu.name + "'";
    num(mu.line, o, "f_max", mu.f_max);
    num(mu.line, o, "l_opt", mu.l_opt);
    num(mu.line, o, "l_slack", mu.l_slack);
    for (const PathPoint& p : mu.points) vec(mu.line, o, "a path point", p.at);
    for (const CrossedJoint& c : mu.crossed) num(mu.line, o, "a moment arm", c.r);
  }
  return ok;
}

}  // namespace vibwalk
