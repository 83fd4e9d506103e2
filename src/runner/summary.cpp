#include "summary.hpp"

#include "vibwalk/model/describe.hpp"

namespace vibwalk::runner {

const char* vibwalk_git_commit() {
  return VIBWALK_GIT_COMMIT;
}
const char* vibwalk_version() {
  return VIBWALK_VERSION;
}
const char* bullet_version() {
  return VIBWALK_BULLET_VERSION;
}

std::string summary_json(const SummaryInput& in) {
  using json = nlohmann::ordered_json;
  const setup::RunSetup& run = in.run;
  const RunResult& r = in.result;
  json j;
  j["complete"] = r.end == RunEnd::finished;
  j["end"] = to_string(r.end);
  j["message"] = r.message;
  j["exit_code"] = r.exit_code;
  j["fall_time"] = r.fall_time >= 0 ? json(r.fall_time) : json();
  j["scenario"] = run.scenario.name;
  j["steps"] = r.steps;
  j["rows"] = r.rows;
  j["duration"] = run.scenario.duration;
  j["simulated_seconds"] = r.simulated;
  j["wall_seconds"] = r.wall;
  j["real_time_factor"] = r.wall > 0 ? r.simulated / r.wall : 0.0;
  j["solver"] = to_string(run.scenario.solver.value_or(run.model->simulation.solver));
  j["solver_override"] = run.scenario.solver.has_value();
  j["activation_integrator"] = to_string(run.model->constants.integrator);
  j["fl_exponent"] = run.model->constants.fl_exponent;
  j["substep"] = run.substep;
  j["record_every_substeps"] = run.record_every;
  j["record_rate"] = 1.0 / (static_cast<double>(run.record_every) * run.substep);
  j["root"] = run.scenario.root_held ? "held" : "free";
  j["number_format"] = "shortest round-trip decimal (std::to_chars)";
  json channels = json::array();
  for (size_t i = 0; i < in.channels.size(); ++i) {
    json c;
    c["name"] = in.channels[i].name;
    c["unit"] = in.channels[i].unit;
    if (i < in.stats.size() && r.rows > 0) {
      c["min"] = in.stats[i].min;
      c["max"] = in.stats[i].max;
      c["final"] = in.stats[i].final;
    }
    channels.push_back(c);
  }
  j["channels"] = channels;
  j["outputs"] = in.outputs;
  j["warnings"] = in.warnings;
  if (in.measures) j["measures"] = *in.measures;

  json p;
  p["vibwalk_commit"] = vibwalk_git_commit();
  p["vibwalk_version"] = vibwalk_version();
  p["bullet_version"] = bullet_version();
  p["hash_algorithm"] = "FNV-1a 64 of the file bytes";
  json files = json::array();
  for (const auto& [file, hash] : in.inputs) files.push_back({{"file", file}, {"hash", hash}});
  p["model"] = {{"file", run.model->source_path},
                {"hash", in.inputs.size() > 1 ? in.inputs[1].second : ""}};
  p["scenario"] = {{"file", run.scenario.path},
                   {"hash", !in.inputs.empty() ? in.inputs[0].second : ""}};
  p["inputs"] = files;
  json sets = json::array();
  for (const auto& s : run.scenario.sets) sets.push_back(s.key + "=" + s.value);
  p["scenario_set"] = sets;
  p["set"] = run.override_texts();
  p["snapshot_times"] = run.snapshot_times;
  json params;
  for (const auto& [k, v] : run.parameters) params[k] = v;
  p["parameters"] = params;
  p["resolved_model"] = json::parse(describe_json(*run.model), nullptr, false);
  j["provenance"] = p;
  // Every text in it was checked as UTF-8 (inputs at load, the request up front); should
  // one slip through, it is written with U+FFFD rather than ending the run with a throw.
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace vibwalk::runner
