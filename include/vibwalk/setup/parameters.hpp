// Every value a run can override, by key: the scenario's (duration, substep, solver,
// platform.amplitude, ...) and the model's (subject.height, muscle.VAS_L.f_max,
// joint.knee_l.stiffness, constants.fl_exponent, ...). Scenario <set> elements, --set
// key=value, the window's panels, Python and the optimizer use the same keys; values are
// SI, angles in degrees. Each key's unit, range and doc are in the key table
// (key_specs.hpp), which docs/scenario-format.md shows.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "vibwalk/model/model.hpp"
#include "vibwalk/setup/scenario.hpp"

namespace vibwalk::setup {

struct Parameter {
  std::string key;
  std::string pattern;       ///< its family in the key table ("muscle.<MUSCLE>.f_max")
  std::string unit;          ///< "m", "s", "Hz", "deg", "-", ...; "" for a word (solver, bool)
  bool model_value = false;  ///< true: a model file value (the model is re-resolved)
  std::function<std::string()> get;
  /// "" on success, else what is wrong with the value.
  std::function<std::string(const std::string&)> set;
};

class ParameterTable {
 public:
  /// Keys for this model and scenario (names of its muscles, joints, segments). Holds
  /// references to both: keep them alive and do not add or remove their elements.
  ParameterTable(Model& model, Scenario& scenario);

  const std::vector<Parameter>& all() const { return params_; }
  const Parameter* find(const std::string& key) const;
  /// Sets `key` (or every key the glob `key` matches, e.g. joint.*.stiffness). "" on
  /// success; else "unknown key 'x' (did you mean 'y'?)", "key 'x' matches no key" or
  /// "key 'x': <what is wrong with the value>".
  std::string set(const std::string& key, const std::string& value);
  /// "key=value".
  std::string set_assignment(const std::string& assignment);
  /// True once a model value was set (call check_model and resolve_model).
  bool model_changed() const { return model_changed_; }
  /// Every key and its current value, in table order.
  std::vector<std::pair<std::string, std::string>> values() const;

 private:
  void build();
  Model& model_;
  Scenario& scenario_;
  std::vector<Parameter> params_;
  bool model_changed_ = false;
};

}  // namespace vibwalk::setup
