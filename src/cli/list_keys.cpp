// vibwalk-run --list-keys FILE [PATTERN] (docs/cli.md): every --set key of a scenario or a
// model file with its value and unit, those the run's controller never reads marked.
#include "list_keys.hpp"

#include <iostream>
#include <string>

#include "vibwalk/model/names.hpp"
#include "vibwalk/runner/run.hpp"
#include "vibwalk/setup/parameters.hpp"

namespace vibwalk::cli {

std::string inactive_reason(const std::string& key, const std::string& controller) {
  const std::string prefix = "controller.";
  if (key.rfind(prefix, 0) != 0) return "";
  // The reflex controller keeps a PD part (the coordinates its reflexes leave alone), so
  // every PD key counts under it; pd_posture reads no reflex key; none reads no gain.
  if (controller == "none") return "no controller";
  if (controller == "pd_posture" && key.rfind("controller.reflex.", 0) == 0)
    return "controller is pd_posture";
  return "";
}

bool key_matches(const std::string& pattern, const std::string& key) {
  if (is_glob(pattern)) return glob_match(pattern, key);
  // A plain word lists the key and its family: "platform" lists platform.amplitude, ...
  return key == pattern || key.rfind(pattern + ".", 0) == 0;
}

int list_keys(const char* path, const char* pattern) {
  Diagnostics diag;
  runner::RunRequest request;
  request.scenario_path = path;
  auto run = runner::prepare_run(request, diag);
  std::cerr << diag.format();
  if (!run) return runner::kExitBadInput;
  Model model = *run->model;  // the table edits what it lists: a private copy
  setup::Scenario scenario = run->scenario;
  setup::ParameterTable table(model, scenario);
  int shown = 0;
  for (const auto& p : table.all()) {
    if (pattern && !key_matches(pattern, p.key)) continue;
    ++shown;
    const std::string why = inactive_reason(p.key, scenario.controller);
    std::cout << p.key << " = " << p.get() << (p.unit.empty() ? "" : " [" + p.unit + "]")
              << (why.empty() ? "" : "  (inactive: " + why + ")") << "\n";
  }
  if (pattern && shown == 0) {
    std::vector<std::string> keys;
    for (const auto& p : table.all()) keys.push_back(p.key);
    std::cerr << "vibwalk-run: error: --list-keys: '" << pattern << "' matches no key"
              << (is_glob(pattern) ? "" : did_you_mean(pattern, keys)) << "\n";
    return runner::kExitBadInput;
  }
  return 0;
}

}  // namespace vibwalk::cli
