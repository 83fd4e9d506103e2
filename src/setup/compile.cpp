// The compile step: files + overrides -> one immutable RunSetup (docs/architecture.md).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>

#include "vibwalk/io/input_file.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/model/names.hpp"
#include "vibwalk/setup/file_kind.hpp"
#include "vibwalk/setup/parameters.hpp"
#include "vibwalk/setup/run_limits.hpp"
#include "vibwalk/setup/run_setup.hpp"
#include "vibwalk/sim/record_channels.hpp"
#include "xml_reader.hpp"

namespace vibwalk::setup {

namespace {

/// A model file alone: held at its root segment, on a still platform, no controller, 1 s.
Scenario model_only_scenario(const Model& model, const std::string& path) {
  Scenario s;
  s.name = model.name;
  s.path = path;
  s.model_file = path;
  s.root_held = true;
  s.held_segment = model.segments.empty() ? "" : model.segments[0].name;
  return s;
}

/// Applies the scenario's <set> elements and the overrides, in order; re-resolves the
/// model when a model value changed. False on any problem (in `diag`).
bool apply_overrides(const SetupRequest& request, Scenario& s, Model& m, Diagnostics& diag) {
  // Precedence: model < scenario (<simulation>, <set>) < overrides.
  ParameterTable table(m, s);
  for (const ScenarioSet& set : s.sets) {
    const std::string problem = table.set(set.key, set.value);
    if (!problem.empty()) diag.error(s.path, set.line, "<set>: " + problem);
  }
  for (const Override& o : request.overrides) {
    const std::string problem = table.set(o.key, o.value);
    if (!problem.empty()) diag.error(o.source, 0, problem);
  }
  if (diag.has_errors()) return false;
  if (!table.model_changed()) return true;
  // A combination of values the overrides made (each value was checked by its key).
  // Blamed on the overrides (their source, or the scenario for its <set>), not on a line of
  // the model file.
  const std::string who = request.overrides.empty() ? s.path : request.overrides.back().source;
  Diagnostics local;
  check_model(m, m.source_path, local);
  for (const Diagnostic& d : local.all())
    if (d.severity == Severity::error)
      diag.error(who, 0, "the model after the overrides: " + d.message);
  if (diag.has_errors()) return false;
  resolve_model(m);
  check_resolved_model(m, m.source_path, diag);
  for (const auto& mu : m.muscles)
    if (!(mu.l_slack > 0))
      diag.error(who, 0,
                 "muscle '" + mu.name + "': l_slack is not positive (" +
                     xml::format_number(mu.l_slack) + " m) after the overrides");
  return !diag.has_errors();
}

/// Time grid, recording and snapshots.
bool time_grid(const SetupRequest& request, RunSetup& r, Diagnostics& diag) {
  const Scenario& s = r.scenario;
  const double h = r.substep;
  for (const std::string& p :
       {check_step_count(s.duration, h), check_record_rate(s.record.rate, h)})
    if (!p.empty()) diag.error(s.path, s.simulation_line, p);
  if (diag.has_errors()) return false;
  r.total_steps = std::max(1L, std::lround(s.duration / h));
  if (std::fabs(s.duration / h - static_cast<double>(r.total_steps)) > 1e-6)
    diag.warning(s.path, s.simulation_line,
                 "duration " + xml::format_number(s.duration) +
                     " s is not a whole number of substeps: running " +
                     std::to_string(r.total_steps) + " substeps (" +
                     xml::format_number(static_cast<double>(r.total_steps) * h) + " s)");
  const double per_sample = 1.0 / (s.record.rate * h);
  r.record_every = std::max(1L, std::lround(per_sample));
  if (std::fabs(per_sample - static_cast<double>(r.record_every)) > 1e-6 * per_sample)
    diag.warning(s.path, s.record.line,
                 "record rate " + xml::format_number(s.record.rate) +
                     " Hz is not a whole number of substeps: recording every " +
                     std::to_string(r.record_every) + " substeps (" +
                     xml::format_number(1.0 / (static_cast<double>(r.record_every) * h)) + " Hz)");
  r.record_channels = s.record.channels;
  r.record_exclude = s.record.exclude;

  // Snapshots (scenario's and the request's), named by their time to 3 decimals.
  std::vector<double> times = s.snapshots;
  times.insert(times.end(), request.snapshot_times.begin(), request.snapshot_times.end());
  std::sort(times.begin(), times.end());
  std::set<std::string> names;
  const double end = static_cast<double>(r.total_steps) * h;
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
    if (names.insert(snapshot_name(t)).second) r.snapshot_times.push_back(t);
  }
  return !diag.has_errors();
}

/// Body, muscles, platform, controller and measures options.
bool run_options(RunSetup& r, Diagnostics& diag) {
  const Scenario& s = r.scenario;
  const Model& m = *r.model;
  SimulationOptions& o = r.options;
  o.substep = r.substep;
  o.root_held = s.root_held;
  o.held_segment = s.root_held ? std::max(0, m.segment_index(s.held_segment)) : 0;
  o.sagittal_plane = s.sagittal_plane;
  if (s.sagittal_plane && s.root_held) {
    diag.error(s.path, s.root_line, "test.sagittal_plane needs root=free, the root is held");
    return false;
  }
  const bool bounded = std::isfinite(s.sagittal_max_force) || std::isfinite(s.sagittal_max_torque);
  if (bounded && !s.sagittal_plane)  // e.g. a bounded walker's file run with the hold off
    diag.warning(s.path, s.root_line,
                 "test.sagittal_plane.max_force and .max_torque bound the hold, and "
                 "test.sagittal_plane is false: they are ignored");
  o.sagittal_max_force = s.sagittal_max_force;
  o.sagittal_max_torque = s.sagittal_max_torque;
  o.guard = s.guard;
  if (s.solver_iterations) o.solver_iterations = *s.solver_iterations;
  if (s.solver_residual_threshold) o.solver_residual_threshold = *s.solver_residual_threshold;
  if (s.mobility_interval) o.mobility_interval = *s.mobility_interval;
  o.factored_contacts = s.factored_contacts;
  o.factored_limits = s.factored_limits;
  o.row_space = s.row_space;
  o.factored_dynamics = s.factored_dynamics;
  std::string error;
  const auto motion = make_platform_motion(s.platform, &error);
  if (!motion) {
    diag.error(s.path, s.platform.line, "cannot read the platform CSV: " + error);
    return false;
  }
  o.platform_motion = *motion;
  o.build_platform = s.platform.kind != PlatformKind::none;
  std::map<std::string, double> deg(s.initial_deg.begin(), s.initial_deg.end());
  std::string unknown;
  if (!set_angles_deg(m, deg, o.initial_angles, &unknown)) {
    diag.error(s.path, 0, "unknown initial coordinate '" + unknown + "'");
    return false;
  }
  if (!s.initial_rate_deg_s.empty()) {
    // set_angles_deg converts deg to rad: the rates go through it as deg/s -> rad/s.
    std::map<std::string, double> rate(s.initial_rate_deg_s.begin(), s.initial_rate_deg_s.end());
    if (!set_angles_deg(m, rate, o.initial_rates, &unknown)) {
      diag.error(s.path, 0, "unknown initial_rate coordinate '" + unknown + "'");
      return false;
    }
  }
  o.initial_root_velocity = Eigen::Vector3d(s.initial_root_velocity[0], s.initial_root_velocity[1],
                                            s.initial_root_velocity[2]);
  r.schedules = s.muscle_schedules;
  r.muscle_options.solver = s.solver;
  r.muscle_options.excitation_noise = s.noise_excitation;
  r.muscle_options.noise_seed = static_cast<std::uint64_t>(s.noise_seed);
  for (const auto& sc : r.schedules)
    r.muscle_options.initial_activations.push_back(std::clamp(sc.at_time(0.0), 0.0, 1.0));

  if (s.controller == "pd_posture") r.controller = ControllerKind::pd_posture;
  if (s.controller == "reflex") r.controller = ControllerKind::reflex;
  if (s.controller == "walking") r.controller = ControllerKind::walking;
  r.simulation_mobility = s.control.mobility == MobilitySource::simulation;
  r.pd = controller_pd_params(s.control, s.initial_deg);
  if (r.controller == ControllerKind::reflex)
    r.reflex = controller_reflex_params(s.control, m, s.initial_deg);
  if (r.controller == ControllerKind::walking)
    r.walking = controller_walking_params(s.control, s.initial_deg);
  drop_absent_builtin_gains(r.pd, s.control, m);
  drop_absent_builtin_gains(r.reflex.pd, s.control, m);
  drop_absent_builtin_gains(r.walking.pd, s.control, m);

  // The study's measures, from every recorded sample after the first second (or the
  // first quarter of a shorter run); sine fits at the platform's drive frequency.
  r.measures = o.build_platform;
  measures::MeasureOptions& mo = r.measure_options;
  mo.gravity = m.simulation.gravity;
  mo.start_time = std::min(1.0, 0.25 * s.duration);
  if (s.platform.kind == PlatformKind::sine && s.platform.sine.frequency > 0)
    mo.frequencies = {s.platform.sine.frequency};
  mo.fall.com_ratio = s.fall.com_ratio;
  mo.fall.contact_tolerance = s.fall.contact_tolerance;
  mo.fall.com_outside = s.fall.com_outside;
  mo.fall.standing_com_ratio = s.fall.standing_com_ratio;
  mo.substep = r.substep;  // transfer functions: every substep, decimated to the record rate
  mo.decimation = static_cast<int>(r.record_every);

  // Channel patterns that select nothing are probably typos.
  RecordChannels channels(m);
  std::vector<std::string> all_names;
  for (const auto& c : channels.all()) all_names.push_back(c.name);
  if (r.controller == ControllerKind::walking)  // added by the Run (setup/run.cpp)
    all_names.insert(all_names.end(), {"gait.L.stance", "gait.R.stance"});
  if (s.sagittal_plane)  // setup/run.cpp too
    all_names.insert(all_names.end(),
                     {"test.sagittal_plane.force", "test.sagittal_plane.roll_torque",
                      "test.sagittal_plane.yaw_torque"});
  if (!m.muscles.empty()) all_names.push_back("metabolic.power");  // setup/run.cpp too
  for (const auto& p : s.record.channels)
    if (select_names(all_names, {p}, {}).empty())
      diag.warning(s.path, s.record.line,
                   "<record>: channel pattern '" + p + "' matches no channel");
  return true;
}

}  // namespace

std::optional<Override> parse_assignment(const std::string& text, std::string* problem,
                                         const std::string& source) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    if (problem) *problem = "expected key=value, got '" + text + "'";
    return std::nullopt;
  }
  return Override{text.substr(0, eq), text.substr(eq + 1), source};
}

std::vector<std::string> RunSetup::override_texts() const {
  std::vector<std::string> out;
  for (const Override& o : overrides) out.push_back(o.key + "=" + o.value);
  return out;
}

std::string snapshot_name(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "snapshot_%.3f.png", t);
  return buf;
}

SetupRequest with_overrides(SetupRequest request, const std::vector<Override>& more) {
  request.overrides.insert(request.overrides.end(), more.begin(), more.end());
  return request;
}

std::shared_ptr<const RunSetup> compile(const SetupRequest& request, Diagnostics& diag) {
  std::optional<Scenario> scenario;
  std::optional<Model> model;
  const bool model_file = is_model_file(request.path);
  if (model_file) {
    model = load_model(request.path, diag);
    if (!model) return nullptr;
    scenario = model_only_scenario(*model, request.path);
  } else {
    scenario = load_scenario(request.path, diag);
    if (!scenario) return nullptr;
    if (!std::filesystem::is_regular_file(scenario->model_file)) {
      // Why, in the input reader's words (a missing file, a folder, a device: never read).
      io::InputError e;
      io::read_input_file(scenario->model_file, "model file", &e);
      std::string why = e.message;
      const std::string prefix = "cannot open the model file: ";
      if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
      diag.error(scenario->path, scenario->model_line,
                 "cannot open the model file '" + scenario->model_file + "'" +
                     (why.empty() ? "" : ": " + why));
      return nullptr;
    }
    model = load_model(scenario->model_file, diag);
    if (!model) return nullptr;
  }
  auto r = std::make_shared<RunSetup>();
  r->is_model_file = model_file;
  Scenario& s = *scenario;
  Model& m = *model;
  if (!resolve_against_model(s, m, diag)) return nullptr;
  if (s.activation_integrator) m.constants.integrator = *s.activation_integrator;
  if (!apply_overrides(request, s, m, diag)) return nullptr;
  {
    ParameterTable table(m, s);
    r->parameters = table.values();
  }
  r->overrides = request.overrides;
  // Checked where it was read: the scenario's, --set's (key substep) or the model's.
  r->substep = s.substep.value_or(m.simulation.substep);
  r->model = std::make_shared<const Model>(std::move(m));
  r->scenario = std::move(s);
  if (!time_grid(request, *r, diag)) return nullptr;
  if (!run_options(*r, diag)) return nullptr;

  const Scenario& sc = r->scenario;
  r->input_files.push_back(sc.path);
  if (!r->is_model_file) r->input_files.push_back(r->model->source_path);
  std::set<std::string> seen;
  for (const auto& e : sc.excitations)
    if (e.schedule.kind == ScheduleKind::csv && seen.insert(e.schedule.file).second)
      r->input_files.push_back(e.schedule.file);
  if (sc.platform.kind == PlatformKind::csv) r->input_files.push_back(sc.platform.file);
  for (const auto& d : diag.all())
    if (d.severity == Severity::warning) r->warnings.push_back(d.format());
  return r;
}

}  // namespace vibwalk::setup
