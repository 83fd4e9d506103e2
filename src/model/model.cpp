#include "vibwalk/model/model.hpp"

#include <cmath>

namespace vibwalk {

const char* to_string(JointType t) {
  switch (t) {
    case JointType::hinge:
      return "hinge";
    case JointType::double_hinge:
      return "double_hinge";
    case JointType::ball:
      return "ball";
    case JointType::fixed:
      return "fixed";
  }
  return "?";
}
const char* to_string(PathKind k) {
  return k == PathKind::points ? "points" : "joint_angle";
}
const char* to_string(SolverKind s) {
  return s == SolverKind::newton_raphson ? "newton_raphson" : "velocity_integration";
}
const char* to_string(ActivationIntegrator a) {
  return a == ActivationIntegrator::exact ? "exact" : "forward_euler";
}
const char* to_string(ShapeKind s) {
  return s == ShapeKind::capsule ? "capsule" : "sphere";
}

std::optional<JointType> joint_type_from_string(const std::string& s) {
  if (s == "hinge") return JointType::hinge;
  if (s == "double_hinge") return JointType::double_hinge;
  if (s == "ball") return JointType::ball;
  if (s == "fixed") return JointType::fixed;
  return std::nullopt;
}
std::optional<SolverKind> solver_from_string(const std::string& s) {
  if (s == "newton_raphson") return SolverKind::newton_raphson;
  if (s == "velocity_integration") return SolverKind::velocity_integration;
  return std::nullopt;
}
std::optional<ActivationIntegrator> integrator_from_string(const std::string& s) {
  if (s == "exact") return ActivationIntegrator::exact;
  if (s == "forward_euler") return ActivationIntegrator::forward_euler;
  return std::nullopt;
}

double Subject::force_factor() const {
  return std::pow(mass_total() / reference_mass, 2.0 / 3.0);
}

namespace {
template <class T>
int index_of(const std::vector<T>& v, const std::string& name) {
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i].name == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

std::vector<std::string> Model::segment_names() const {
  std::vector<std::string> n;
  for (const auto& s : segments) n.push_back(s.name);
  return n;
}

int Model::segment_index(const std::string& n) const {
  return index_of(segments, n);
}
int Model::joint_index(const std::string& n) const {
  return index_of(joints, n);
}
int Model::muscle_index(const std::string& n) const {
  return index_of(muscles, n);
}

double Model::total_mass() const {
  double m = 0;
  for (const auto& s : segments) m += s.mass;
  return m;
}

int Model::dof() const {
  int n = 0;
  for (const auto& j : joints) n += j.dof();
  return n;
}

int Model::parent_joint_of(int segment) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].child_index == segment) return static_cast<int>(i);
  return -1;
}

}  // namespace vibwalk
