#include "vibwalk/runner/run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "measures_json.hpp"
#include "progress.hpp"
#include "summary.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/runner/excitation.hpp"
#include "vibwalk/runner/glob.hpp"
#include "vibwalk/runner/output_files.hpp"
#include "vibwalk/runner/parameters.hpp"
#include "vibwalk/runner/run_channels.hpp"
#include "vibwalk/sim/control/pd_posture.hpp"
#include "vibwalk/sim/control/reflex.hpp"
#include "xml_reader.hpp"

namespace vibwalk::runner {

const char* to_string(RunEnd e) {
  switch (e) {
    case RunEnd::finished:
      return "finished";
    case RunEnd::interrupted:
      return "interrupted";
    case RunEnd::diverged:
      return "diverged";
    case RunEnd::failed:
      return "failed";
  }
  return "?";
}

namespace {

std::string snapshot_name(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "snapshot_%.3f.png", t);
  return buf;
}

}  // namespace

std::optional<PreparedRun> prepare_run(const RunRequest& request, Diagnostics& diag) {
  auto scenario = load_scenario(request.scenario_path, diag);
  if (!scenario) return std::nullopt;
  if (!std::filesystem::is_regular_file(scenario->model_file)) {
    diag.error(scenario->path, scenario->model_line,
               "cannot open the model file '" + scenario->model_file + "'");
    return std::nullopt;
  }
  auto model = load_model(scenario->model_file, diag);
  if (!model) return std::nullopt;

  PreparedRun run;
  run.scenario = std::move(*scenario);
  run.model = std::move(*model);
  Scenario& s = run.scenario;
  Model& m = run.model;
  if (!resolve_against_model(s, m, diag)) return std::nullopt;
  if (s.activation_integrator) m.constants.integrator = *s.activation_integrator;

  // Precedence: model < scenario (<simulation>, <set>) < --set.
  ParameterTable table(m, s);
  for (const ScenarioSet& set : s.sets) {
    const std::string problem = table.set(set.key, set.value);
    if (!problem.empty()) diag.error(s.path, set.line, "<set>: " + problem);
  }
  for (const std::string& a : request.sets) {
    const std::string problem = table.set_assignment(a);
    if (!problem.empty()) diag.error("--set", 0, problem);
  }
  if (diag.has_errors()) return std::nullopt;
  if (table.model_changed()) {
    check_model(m, m.source_path, diag);
    if (diag.has_errors()) return std::nullopt;
    resolve_model(m);
    for (const auto& mu : m.muscles)
      if (!(mu.l_slack > 0))
        diag.error(m.source_path, mu.line,
                   "muscle '" + mu.name + "': l_slack is not positive (" +
                       xml::format_number(mu.l_slack) + " m) after the overrides");
    if (diag.has_errors()) return std::nullopt;
  }
  run.sets = request.sets;
  run.parameters = table.values();

  // Time grid.
  const double h = s.substep.value_or(m.simulation.substep);
  if (const std::string p = check_substep(h); !p.empty()) {
    diag.error(s.path, s.simulation_line, p);
    return std::nullopt;
  }
  run.substep = h;
  run.total_steps = std::max(1L, std::lround(s.duration / h));
  if (std::fabs(s.duration / h - static_cast<double>(run.total_steps)) > 1e-6)
    diag.warning(s.path, s.simulation_line,
                 "duration " + xml::format_number(s.duration) +
                     " s is not a whole number of substeps: running " +
                     std::to_string(run.total_steps) + " substeps (" +
                     xml::format_number(static_cast<double>(run.total_steps) * h) + " s)");
  const double per_sample = 1.0 / (s.record.rate * h);
  run.record_every = std::max(1L, std::lround(per_sample));
  if (std::fabs(per_sample - static_cast<double>(run.record_every)) > 1e-6 * per_sample)
    diag.warning(s.path, s.record.line,
                 "record rate " + xml::format_number(s.record.rate) +
                     " Hz is not a whole number of substeps: recording every " +
                     std::to_string(run.record_every) + " substeps (" +
                     xml::format_number(1.0 / (static_cast<double>(run.record_every) * h)) +
                     " Hz)");

  // Snapshots (scenario's and the command line's), named by their time to 3 decimals.
  std::vector<double> times = s.snapshots;
  times.insert(times.end(), request.snapshot_times.begin(), request.snapshot_times.end());
  std::sort(times.begin(), times.end());
  std::set<std::string> names;
  const double end = static_cast<double>(run.total_steps) * h;
  for (double t : times) {
    if (t < 0) {
      diag.error("--snapshot", 0, "snapshot times must be >= 0 s, got " + xml::format_number(t));
      continue;
    }
    if (t > end + 0.5 * h) {
      diag.warning(s.path, s.snapshots_line,
                   "snapshot at " + xml::format_number(t) + " s is after the end of the run (" +
                       xml::format_number(end) + " s): not taken");
      continue;
    }
    if (names.insert(snapshot_name(t)).second) run.snapshot_times.push_back(t);
  }
  if (diag.has_errors()) return std::nullopt;

  // Simulation and muscle options.
  SimulationOptions& o = run.options;
  o.substep = h;
  o.base = s.root_held ? BaseMode::fixed : BaseMode::floating;
  o.held_segment = s.root_held ? std::max(0, m.segment_index(s.held_segment)) : 0;
  o.guard = s.guard;
  if (s.solver_iterations) o.solver_iterations = *s.solver_iterations;
  if (s.solver_residual_threshold) o.solver_residual_threshold = *s.solver_residual_threshold;
  if (s.mobility_interval) o.mobility_interval = *s.mobility_interval;
  std::string error;
  const auto motion = make_platform_motion(s.platform, &error);
  if (!motion) {
    diag.error(s.path, s.platform.line, "cannot read the platform CSV: " + error);
    return std::nullopt;
  }
  o.platform = *motion;
  o.build_platform = s.platform.kind != PlatformKind::none;
  std::map<std::string, double> deg(s.initial_deg.begin(), s.initial_deg.end());
  std::string unknown;
  if (!set_angles_deg(m, deg, o.initial_angles, &unknown)) {
    diag.error(s.path, 0, "unknown initial coordinate '" + unknown + "'");
    return std::nullopt;
  }
  run.muscle_options.solver = s.solver;
  for (const auto& sc : s.muscle_schedules)
    run.muscle_options.initial_activations.push_back(std::clamp(sc.at_time(0.0), 0.0, 1.0));

  // Channel patterns that select nothing are probably typos.
  RunChannels channels(m);
  std::vector<std::string> all_names;
  for (const auto& c : channels.all()) all_names.push_back(c.name);
  for (const auto& p : s.record.channels)
    if (select_names(all_names, {p}, {}).empty())
      diag.warning(s.path, s.record.line,
                   "<record>: channel pattern '" + p + "' matches no channel");

  run.inputs.emplace_back(s.path, fnv1a64_file(s.path));
  run.inputs.emplace_back(m.source_path, fnv1a64_file(m.source_path));
  std::set<std::string> seen;
  for (const auto& e : s.excitations)
    if (e.schedule.kind == ScheduleKind::csv && seen.insert(e.schedule.file).second)
      run.inputs.emplace_back(e.schedule.file, fnv1a64_file(e.schedule.file));
  if (s.platform.kind == PlatformKind::csv)
    run.inputs.emplace_back(s.platform.file, fnv1a64_file(s.platform.file));

  for (const auto& d : diag.all())
    if (d.severity == Severity::warning) run.warnings.push_back(d.format());
  return run;
}

RunResult execute_run(PreparedRun& run, const RunRequest& request, const RunHooks& hooks) {
  RunResult r;
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(run.model, run.options);
  } catch (const std::exception& e) {
    r.exit_code = kExitBadInput;
    r.end = RunEnd::failed;
    r.message = run.model.source_path + ": error: the body cannot be built: " + e.what();
    return r;
  }
  MuscleSet muscles(sim->model(), run.muscle_options);
  ExcitationController controller(muscles, run.scenario.muscle_schedules);
  std::unique_ptr<Actuator> posture;
  const ControllerSpec& c = run.scenario.control;
  auto mobility = [&c, &sim] {
    return c.mobility == MobilitySource::simulation ? simulation_mobility(*sim)
                                                    : model_mobility(sim->model());
  };
  try {
    if (run.scenario.controller == "pd_posture")
      posture = std::make_unique<PdPostureController>(
          sim->model(), controller_pd_params(c, run.scenario.initial_deg), nullptr, mobility());
    else if (run.scenario.controller == "reflex")
      posture = std::make_unique<ReflexController>(
          sim->model(), controller_reflex_params(c, sim->model(), run.scenario.initial_deg),
          &muscles, mobility());
  } catch (const std::invalid_argument& e) {
    r.exit_code = kExitBadInput;
    r.end = RunEnd::failed;
    r.message = run.scenario.path + ":" + std::to_string(run.scenario.controller_line) +
                ": error: <controller>: " + e.what();
    return r;
  }
  sim->add_actuator(&controller);
  if (posture) sim->add_actuator(posture.get());
  sim->add_actuator(&muscles);
  muscles.initialise(sim->state());

  RunChannels channels(sim->model());
  channels.select(run.scenario.record.channels, run.scenario.record.exclude);

  // Issue 8's study measures, from every recorded sample after the first second (or the
  // first quarter of a shorter run); sine fits at the platform's drive frequency.
  measures::MeasureOptions mo;
  mo.gravity = sim->model().simulation.gravity;
  mo.start_time = std::min(1.0, 0.25 * run.scenario.duration);
  if (run.scenario.platform.kind == PlatformKind::sine && run.scenario.platform.sine.frequency > 0)
    mo.frequencies = {run.scenario.platform.sine.frequency};
  std::unique_ptr<measures::StandingMeasures> study;
  if (run.options.build_platform)
    study = std::make_unique<measures::StandingMeasures>(sim->model(), mo);
  std::vector<double> activations(muscles.records().size());

  const std::string dir = request.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    r.exit_code = kExitBadInput;
    r.end = RunEnd::failed;
    r.message = dir + ": error: cannot create the output folder: " + ec.message();
    return r;
  }
  OutputFiles files;
  std::string error;
  if (!files.open(dir, channels.selected(), &error)) {
    r.exit_code = kExitFailed;
    r.end = RunEnd::failed;
    r.message = error;
    return r;
  }
  std::vector<std::string> warnings = run.warnings;
  std::vector<std::string> snapshots_written;
  std::vector<double> row;
  bool write_ok = true;
  auto sample = [&] {
    channels.fill(sim->state(), muscles.records(), row);
    write_ok = files.write_row(row) && write_ok;
    if (study) {
      for (size_t i = 0; i < activations.size(); ++i)
        activations[i] = muscles.records()[i].update.activation;
      study->add(sim->state(), activations);
    }
  };

  // Frames: snapshots at the substep nearest each time; video frame k at substep
  // round(k / (fps h)).
  const double h = run.substep;
  std::vector<std::pair<long, double>> snaps;
  for (double t : run.snapshot_times) snaps.emplace_back(std::lround(t / h), t);
  size_t next_snap = 0;
  FrameRenderer* renderer = hooks.renderer;
  bool video = request.video_fps > 0;
  long next_frame = 0;
  bool renderer_failed = false;
  auto frame_warning = [&](const std::string& what) {
    warnings.push_back(what);
    if (hooks.progress) *hooks.progress << "vibwalk-run: warning: " << what << "\n";
  };
  if ((!snaps.empty() || video) && !renderer) {
    frame_warning("no off-screen renderer: snapshots and video frames are not written");
    snaps.clear();
    video = false;
  }
  if (video) {
    if (!renderer->begin_video(dir + "/frames", request.video_fps, &error)) {
      frame_warning("video: " + error);
      video = false;
    }
  }
  auto frames_due = [&](long step) {
    const FrameContext ctx{sim->model(), sim->state(), muscles.records()};
    while (next_snap < snaps.size() && snaps[next_snap].first <= step) {
      const std::string name = snapshot_name(snaps[next_snap].second);
      if (!renderer_failed) {
        if (renderer->snapshot(ctx, dir + "/" + name, &error)) {
          snapshots_written.push_back(name);
        } else {
          frame_warning("snapshot " + name + ": " + error);
          renderer_failed = true;
        }
      }
      ++next_snap;
    }
    if (video && !renderer_failed) {
      const double per_frame = 1.0 / (request.video_fps * h);
      while (std::lround(static_cast<double>(next_frame) * per_frame) <= step) {
        if (!renderer->video_frame(ctx, &error)) {
          frame_warning("video frame: " + error);
          video = false;
          break;
        }
        ++next_frame;
      }
    }
  };

  Progress progress(hooks.progress, hooks.progress_is_terminal, run.scenario.duration);
  sample();
  frames_due(0);
  for (long step = 1; step <= run.total_steps; ++step) {
    if ((hooks.should_stop && hooks.should_stop()) ||
        (hooks.stop_at >= 0 && sim->time() >= hooks.stop_at - 0.5 * h)) {
      r.end = RunEnd::interrupted;
      r.message = "interrupted at t = " + xml::format_number(sim->time()) + " s";
      break;
    }
    try {
      if (!sim->step()) {
        r.end = RunEnd::diverged;
        r.message = "stopped by the divergence guard at " + sim->stop_message();
        break;
      }
    } catch (const std::exception& e) {
      r.end = RunEnd::failed;
      r.message = "t = " + xml::format_number(sim->time()) + " s: " + e.what();
      break;
    }
    if (step % run.record_every == 0) sample();
    frames_due(step);
    progress.update(sim->time());
  }
  r.wall = progress.wall();
  progress.clear();
  r.steps = sim->steps();
  r.simulated = sim->time();
  r.rows = files.rows();
  if (!write_ok && r.end == RunEnd::finished) {
    r.end = RunEnd::failed;
    r.message = dir + ": error: writing the channel files failed";
  }
  if (!files.finish(&error)) {
    r.end = RunEnd::failed;
    r.message = error;
  }

  nlohmann::ordered_json outputs;
  outputs["csv"] = "channels.csv";
  outputs["sto"] = "channels.sto";
  outputs["snapshots"] = snapshots_written;
  if (request.video_fps > 0 && renderer && !renderer_failed) {
    bool written = false;
    const std::string what = renderer->end_video(dir + "/video.mp4", &written);
    outputs["frames"] = "frames";
    outputs["video"] = written ? nlohmann::ordered_json("video.mp4") : nlohmann::ordered_json();
    outputs["video_message"] = what;
    if (!written) warnings.push_back("video: " + what);
  }

  switch (r.end) {
    case RunEnd::finished:
      r.exit_code = kExitOk;
      break;
    case RunEnd::interrupted:
      r.exit_code = hooks.interrupt_exit_code ? hooks.interrupt_exit_code() : kExitInterrupted;
      break;
    case RunEnd::diverged:
      r.exit_code = kExitDiverged;
      break;
    case RunEnd::failed:
      r.exit_code = kExitFailed;
      break;
  }
  nlohmann::ordered_json measures_out;
  if (study) measures_out = measures_json(study->summary());
  SummaryInput in{run,           request,  r,       channels.selected(),
                  files.stats(), warnings, outputs, study ? &measures_out : nullptr};
  if (!write_file_atomically(dir + "/summary.json", summary_json(in), &error)) {
    r.end = RunEnd::failed;
    r.exit_code = kExitFailed;
    r.message = error;
  }
  return r;
}

int run_scenario(const RunRequest& request, const RunHooks& hooks, std::ostream& err) {
  Diagnostics diag;
  auto run = prepare_run(request, diag);
  err << diag.format();
  if (!run) return kExitBadInput;
  const RunResult r = execute_run(*run, request, hooks);
  if (r.exit_code == kExitBadInput) {
    err << r.message << "\n";
    return r.exit_code;
  }
  char line[256];
  std::snprintf(line, sizeof line,
                "%.3f s simulated in %.2f s (real-time factor %.3g), %ld steps, %ld rows",
                r.simulated, r.wall, r.wall > 0 ? r.simulated / r.wall : 0.0, r.steps, r.rows);
  err << "vibwalk-run: " << to_string(r.end) << ": " << line;
  if (!r.message.empty()) err << "; " << r.message;
  err << " -> " << request.out_dir << "\n";
  return r.exit_code;
}

}  // namespace vibwalk::runner
