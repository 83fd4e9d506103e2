// libFuzzer target: --set. Each line of the input is one --set KEY=VALUE, given with the
// study's base scenario (models/scenarios/standing.xml) to prepare_run, everything a run
// resolves before it writes anything: problems are reported, never a crash
// (docs/testing.md "Fuzzing").
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "vibwalk/runner/run.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  vibwalk::runner::RunRequest request;
  request.scenario_path = std::string(VIBWALK_SOURCE_DIR) + "/models/scenarios/standing.xml";
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  while (std::getline(in, line)) request.sets.push_back(line);
  vibwalk::Diagnostics diag;
  (void)vibwalk::runner::prepare_run(request, diag);
  (void)diag.format();
  return 0;
}
