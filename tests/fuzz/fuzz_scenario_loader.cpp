// libFuzzer target: the scenario loader, and resolving a loaded scenario against the
// default model, must report problems, never crash, on any input (docs/testing.md
// "Fuzzing").
#include <cstddef>
#include <cstdint>
#include <string>

#include "vibwalk/model/loader.hpp"
#include "vibwalk/setup/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto model = [] {
    vibwalk::Diagnostics d;
    return vibwalk::load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", d);
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  vibwalk::Diagnostics diag;
  auto scenario = vibwalk::setup::load_scenario_from_string(text, "fuzz.xml", diag);
  if (scenario && model) {
    vibwalk::Model m = *model;
    (void)vibwalk::setup::resolve_against_model(*scenario, m, diag);
  }
  (void)diag.format();
  return 0;
}
