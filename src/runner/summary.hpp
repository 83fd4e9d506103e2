// DIR/summary.json: units and statistics of every recorded channel, the run's figures,
// warnings and provenance (docs/cli.md "summary.json").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vibwalk/runner/output_files.hpp"
#include "vibwalk/runner/run.hpp"
#include "vibwalk/runner/version.hpp"

namespace vibwalk::runner {

struct SummaryInput {
  const setup::RunSetup& run;
  const std::vector<std::pair<std::string, std::string>>& inputs;  ///< file, FNV-1a 64 hash
  const RunRequest& request;
  const RunResult& result;
  const std::vector<Channel>& channels;
  const std::vector<ChannelStats>& stats;
  const std::vector<std::string>& warnings;
  const nlohmann::ordered_json& outputs;
  const nlohmann::ordered_json* measures = nullptr;  ///< issue 8's study measures, if any
};

std::string summary_json(const SummaryInput& in);

}  // namespace vibwalk::runner
