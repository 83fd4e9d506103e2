#include "session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "vibwalk/io/input_file.hpp"
#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/model/number_format.hpp"
#include "vibwalk/render/scene_builder.hpp"
#include "vibwalk/runner/output_files.hpp"
#include "vibwalk/setup/file_kind.hpp"

namespace vibwalk::app {

namespace {

using setup::Override;

std::string fmt(double v, const char* f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// The diagnostics without the last line break.
std::string messages(const Diagnostics& diag) {
  std::string s = diag.format();
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

/// Adds or replaces the override of `key` (one per key, in the order first set).
void put(std::vector<Override>& list, const std::string& key, const std::string& value) {
  for (Override& o : list)
    if (o.key == key) {
      o.value = value;
      return;
    }
  list.push_back({key, value, "window"});
}

void drop(std::vector<Override>& list, const std::string& prefix) {
  list.erase(std::remove_if(list.begin(), list.end(),
                            [&](const Override& o) { return o.key.rfind(prefix, 0) == 0; }),
             list.end());
}

}  // namespace

Session::Session() = default;
Session::~Session() {
  recorder_.stop(nullptr);
}

bool Session::open(const std::string& path) {
  if (!load(path)) {
    // Keep what was open; still watch the file so that fixing it reloads.
    std::vector<std::string> w = watch_.paths();
    if (std::find(w.begin(), w.end(), path) == w.end()) w.push_back(path);
    watch_.watch(w);
    if (has_model())
      status_ = "could not load " + path + ": keeping " + model().name;
    else
      status_ = "could not load " + path;
    return false;
  }
  return true;
}

bool Session::open_default() {
  const std::string root = VIBWALK_SOURCE_DIR;
  const std::string scenario = root + "/models/scenarios/default.xml";
  if (std::filesystem::exists(scenario)) return open(scenario);
  return open(root + "/models/deleva_male.xml");
}

bool Session::reload() {
  return path_.empty() ? false : open(path_);
}

bool Session::poll_file_changes() {
  if (!watch_.changed()) return false;
  reload();
  return true;
}

std::vector<Override> Session::platform_overrides(const PlatformSettings& p) const {
  std::vector<Override> ov;
  if (!p.on) {
    put(ov, "platform.motion", "still");
    return ov;
  }
  if (p.waveform == Waveform::scenario) return ov;  // the scenario's own motion
  if (p.waveform == Waveform::csv) {
    put(ov, "platform.file", p.csv_path);
  } else {
    put(ov, "platform.motion", "sine");
    put(ov, "platform.amplitude", format_double(p.amplitude_mm * 1e-3));
    put(ov, "platform.frequency", format_double(p.frequency_hz));
    put(ov, "platform.phase", format_double(p.phase_deg));
  }
  if (p.roll_amplitude_deg != 0) {
    put(ov, "platform.roll.amplitude", format_double(p.roll_amplitude_deg));
    put(ov, "platform.roll.frequency", format_double(p.frequency_hz));
    put(ov, "platform.roll.phase", format_double(p.roll_phase_deg));
  }
  return ov;
}

bool Session::load(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    errors_ = path + ": error: cannot open the file";
    return false;
  }
  const bool scenario = setup::is_scenario_file(path);
  if (!scenario && !setup::is_model_file(path)) {  // not a scenario: the model reader says why
    Diagnostics diag;
    load_model(path, diag);
    errors_ = messages(diag);
    return false;
  }
  std::vector<Override> ov;
  PlatformSettings platform = platform_;
  if (!scenario) {
    // A model file alone runs with the window's settings.
    put(ov, "root", settings_.root_held ? "held" : "free");
    if (settings_.posture_pd) put(ov, "controller", "pd_posture");
    // A model file alone gets the standing scenarios' law, so that a rescaled subject
    // stands (issue 18, docs/posture-control.md); its gains follow the subject.
    put(ov, "controller.law", "limited_damping");
    put(ov, "controller.mobility", "simulation");
    if (settings_.solver) put(ov, "solver", to_string(*settings_.solver));
    if (has_model() && !is_scenario_ && path == path_)  // a reload keeps the sliders
      for (const Override& o : overrides_)
        if (o.key.rfind("excitation.", 0) == 0) put(ov, o.key, o.value);
    if (is_scenario_ || !has_model()) {  // a model file starts with a still platform
      platform.on = false;
      if (platform.waveform == Waveform::scenario) platform.waveform = Waveform::sine;
    }
    for (const Override& o : platform_overrides(platform)) put(ov, o.key, o.value);
  }
  Diagnostics diag;
  auto compiled = setup::compile(setup::SetupRequest{path, ov, {}}, diag);
  if (!compiled) {
    errors_ = messages(diag);
    return false;
  }
  errors_ = diag.all().empty() ? std::string() : messages(diag);  // warnings only

  const bool keep_sliders = has_model() && !is_scenario_ && !scenario &&
                            compiled->model->muscles.size() == model().muscles.size();
  const std::vector<double> kept = excitations_.values();
  path_ = path;
  is_scenario_ = scenario;
  overrides_ = ov;
  scenario_controller_ = compiled->scenario.controller;
  platform_ = platform;
  start_run(compiled);
  panels_from_setup(false);
  if (keep_sliders) excitations_.assign(kept);
  watch_.watch(scenario ? std::vector<std::string>{path, setup_->model->source_path}
                        : std::vector<std::string>{path});
  status_ = path + ": " + model().name + ", " + fmt(model().total_mass(), "%.1f") + " kg, " +
            fmt(model().subject.height, "%.3f") + " m" + (scenario ? " (scenario)" : "");
  return true;
}

void Session::panels_from_setup(bool keep_sliders) {
  const setup::RunSetup& su = *setup_;
  const setup::Scenario& sc = su.scenario;
  settings_.substep = su.substep;
  settings_.solver = sc.solver;
  settings_.root_held = sc.root_held;
  settings_.posture_pd = sc.controller != "none";
  if (is_scenario_)
    settings_.record_rate = 1.0 / (static_cast<double>(su.record_every) * su.substep);
  applied_settings_ = settings_;
  if (is_scenario_) {
    const setup::PlatformSpec& ps = sc.platform;
    PlatformSettings platform;
    platform.on = ps.kind != setup::PlatformKind::still || !ps.roll.empty();
    if (ps.kind == setup::PlatformKind::sine && ps.roll.size() <= 1) {
      platform.waveform = Waveform::sine;
      platform.amplitude_mm = ps.sine.amplitude * 1e3;
      platform.frequency_hz = ps.sine.frequency;
      platform.phase_deg = ps.sine.phase_deg;
      if (!ps.roll.empty()) {
        platform.roll_amplitude_deg = ps.roll[0].amplitude;
        platform.roll_phase_deg = ps.roll[0].phase_deg;
        if (ps.roll[0].frequency != ps.sine.frequency) platform.waveform = Waveform::scenario;
      }
    } else if (platform.on) {
      platform.waveform = Waveform::scenario;
    }
    platform_ = platform;
  }
  applied_platform_ = platform_;
  if (!keep_sliders) {
    const bool link = excitations_.link();
    excitations_ = ExcitationPanel(*su.model);
    excitations_.set_link(link);
    std::vector<double> e;
    for (const auto& s : su.schedules) e.push_back(s.at_time(0.0));
    excitations_.assign(e);
  }
  applied_excitations_ = excitations_.values();
  if (plot_muscle >= excitations_.size()) plot_muscle = 0;
}

void Session::start_run(std::shared_ptr<const setup::RunSetup> compiled) {
  recorder_.stop(nullptr);
  drag_.release();
  // Only a body that cannot be built throws; the old run keeps running then.
  std::unique_ptr<setup::Run> run;
  try {
    run = std::make_unique<setup::Run>(compiled, std::vector<Actuator*>{&drag_});
  } catch (const setup::BuildError& e) {
    errors_ = e.what();
    return;
  }
  run_ = std::move(run);
  setup_ = std::move(compiled);
  run_->begin();
  const double h = run_->simulation().substep();
  clock_.reset(h);
  clock_.set_max_steps(std::max(1L, std::lround(settings_.max_frame_sim / h)));
  plot_every_ = std::max(1L, std::lround(plots_.interval / h));
  plots_.clear();
  plots_.resize(static_cast<int>(setup_->model->muscles.size()));
  // Every recorded channel for the plots, as many samples as the fixed traces keep.
  history_.reset(run_->channels().selected(), plots_.platform_z.capacity());
  sample_plots();
}

bool Session::recompile(const std::vector<Override>& overrides) {
  Diagnostics diag;
  auto compiled = setup::compile(setup::SetupRequest{path_, overrides, {}}, diag);
  if (!compiled) {
    errors_ = messages(diag);
    return false;
  }
  errors_.clear();
  overrides_ = overrides;
  start_run(compiled);
  return true;
}

bool Session::set_key(const std::string& key, const std::string& value) {
  if (!has_model()) return false;
  std::vector<Override> ov = overrides_;
  put(ov, key, value);
  if (!recompile(ov)) return false;
  panels_from_setup(false);
  return true;
}

bool Session::apply_platform(bool restart) {
  if (!has_model() || (platform_ == applied_platform_ && !restart)) return true;
  std::vector<Override> ov = overrides_;
  drop(ov, "platform.");
  for (const Override& o : platform_overrides(platform_)) put(ov, o.key, o.value);
  Diagnostics diag;
  auto compiled = setup::compile(setup::SetupRequest{path_, ov, {}}, diag);
  if (!compiled) {
    errors_ = messages(diag);
    platform_ = applied_platform_;
    return false;
  }
  errors_.clear();
  overrides_ = ov;
  if (restart || compiled->options.build_platform != setup_->options.build_platform) {
    start_run(compiled);
  } else {
    run_->change_platform(compiled);
    setup_ = compiled;
  }
  applied_platform_ = platform_;
  return true;
}

void Session::apply_sim_settings() {
  if (!has_model()) return;
  if (settings_.solver != applied_settings_.solver) {
    muscles().set_solver_override(settings_.solver);
    drop(overrides_, "solver");
    if (settings_.solver) put(overrides_, "solver", to_string(*settings_.solver));
    applied_settings_.solver = settings_.solver;
  }
  if (settings_.max_frame_sim != applied_settings_.max_frame_sim) {
    clock_.set_max_steps(
        std::max(1L, std::lround(settings_.max_frame_sim / simulation().substep())));
    applied_settings_.max_frame_sim = settings_.max_frame_sim;
  }
  applied_settings_.running = settings_.running;
  applied_settings_.target_rtf = settings_.target_rtf;
  if (settings_ == applied_settings_) return;
  std::vector<Override> ov = overrides_;
  if (settings_.substep != applied_settings_.substep)
    put(ov, "substep", format_double(settings_.substep));
  if (settings_.root_held != applied_settings_.root_held)
    put(ov, "root", settings_.root_held ? "held" : "free");
  if (settings_.posture_pd != applied_settings_.posture_pd) {
    const std::string own = scenario_controller_ != "none" ? scenario_controller_ : "pd_posture";
    put(ov, "controller", settings_.posture_pd ? own : "none");
  }
  if (settings_.record_rate != applied_settings_.record_rate)
    put(ov, "record.rate", format_double(settings_.record_rate));
  const SimSettings wanted = settings_;
  if (!recompile(ov)) {
    settings_ = applied_settings_;
    return;
  }
  panels_from_setup(true);
  settings_.running = wanted.running;
  settings_.target_rtf = wanted.target_rtf;
  settings_.max_frame_sim = wanted.max_frame_sim;
  applied_settings_ = settings_;
}

void Session::set_muscle_solver(int i, SolverKind s) {
  if (!has_model() || i < 0 || size_t(i) >= model().muscles.size()) return;
  muscles().set_muscle_solver(i, s);
  put(overrides_, "muscle." + model().muscles[size_t(i)].name + ".solver", to_string(s));
}

bool Session::rescale(double height, double mass) {
  if (!has_model()) return false;
  std::vector<Override> ov = overrides_;
  put(ov, "subject.height", format_double(height));
  put(ov, "subject.mass", format_double(mass));
  if (!recompile(ov)) return false;
  status_ = path_ + ": " + model().name + ", " + fmt(model().total_mass(), "%.1f") + " kg, " +
            fmt(model().subject.height, "%.3f") + " m (rescaled)";
  return true;
}

void Session::sync_excitations() {
  const std::vector<double>& v = excitations_.values();
  for (size_t i = 0; i < v.size() && i < applied_excitations_.size(); ++i) {
    if (v[i] == applied_excitations_[i]) continue;
    run_->excitations().set_schedule(int(i), ExcitationSchedule::constant_value(v[i]));
    put(overrides_, "excitation." + model().muscles[i].name, format_double(v[i]));
    applied_excitations_[i] = v[i];
  }
}

long Session::advance(double wall_dt) {
  if (!has_model()) return 0;
  const bool run = settings_.running && !simulation().stopped();
  const long n = clock_.advance(wall_dt, run ? settings_.target_rtf : 0.0);
  long done = 0;
  for (long i = 0; i < n; ++i) {
    if (!step_once()) break;
    ++done;
  }
  if (wall_dt > 0) {
    rtf_wall_ += wall_dt;
    rtf_sim_ += double(done) * simulation().substep();
    if (rtf_wall_ >= 0.5) {
      measured_rtf_ = rtf_sim_ / rtf_wall_;
      rtf_wall_ = rtf_sim_ = 0;
    }
  }
  return done;
}

bool Session::step_once() {
  if (!has_model()) return false;
  const bool stop_at_fall = setup_->scenario.fall.stop;
  if (stop_at_fall && run_->fell()) return false;
  sync_excitations();
  if (!run_->step()) return false;
  after_step();
  if (stop_at_fall && run_->fell())
    errors_ = run_->fall_message() + " (fall.stop: Reset starts again)";
  return true;
}

void Session::after_step() {
  const long s = simulation().steps();
  if (s % plot_every_ == 0) sample_plots();
  if (recorder_.due(s)) recorder_.write(run_->current_row());
}

void Session::sample_plots() {
  const BodyState& st = simulation().state();
  const auto& rec = run_->muscles().records();
  for (size_t i = 0; i < plots_.muscles.size(); ++i) {
    auto& t = plots_.muscles[i];
    const bool have = i < rec.size();
    // The excitation the muscle got (the schedule's, a slider's or the reflexes').
    t.excitation.push(float(have ? rec[i].excitation : excitations_.value(int(i))));
    t.activation.push(float(have ? rec[i].update.activation : model().constants.a_min));
    t.force.push(float(have ? rec[i].update.f_se : 0.0));
    t.l_ce.push(float(have ? rec[i].update.l_ce : 0.0));
  }
  plots_.platform_z.push(float(st.platform.z * 1e3));
  plots_.com_x.push(float(st.com_W.x()));
  plots_.com_y.push(float(st.com_W.y()));
  plots_.com_z.push(float(st.com_W.z()));
  history_.push(run_->current_row());
}

void Session::reset() {
  if (!has_model()) return;
  recompile(overrides_);  // the slider, solver and platform edits kept
}

bool Session::start_recording(const std::string& dir) {
  if (!has_model()) return false;
  const double h = simulation().substep();
  const long every = std::max(1L, std::lround(1.0 / (settings_.record_rate * h)));
  std::string e;
  if (!recorder_.start(run_->channels().selected(), dir, every, &e,
                       runner::storage_name(setup_->scenario.name))) {
    errors_ = e;
    return false;
  }
  recorder_.write(run_->current_row());  // the current state first
  return true;
}

bool Session::stop_recording() {
  std::string e;
  if (!recorder_.stop(&e)) {
    errors_ = e;
    return false;
  }
  return true;
}

std::vector<SegmentPose> Session::poses() const {
  std::vector<SegmentPose> p;
  if (!has_model()) return p;
  for (const SegmentState& s : simulation().state().segments) p.push_back(s.pose);
  return p;
}

render::Scene Session::scene(bool joint_axes) const {
  if (!has_model()) return {};
  const BodyState& st = simulation().state();
  const std::vector<SegmentPose> p = poses();
  render::SceneState ss;
  const auto& rec = run_->muscles().records();
  if (rec.size() == model().muscles.size()) {
    for (const MuscleRecord& r : rec) {
      ss.muscle_paths_W.push_back(r.path_W);
      ss.activations.push_back(r.update.activation);
      ss.forces.push_back(r.update.f_se);
    }
  }
  ss.com_W = st.com_W;
  for (const FootContact& f : st.feet)
    if (f.points > 0) ss.grf.push_back({f.cop_W, f.force_W});
  ss.platform_offset_W = Eigen::Vector3d(0, 0, st.platform.z);
  ss.joint_axes = joint_axes;
  render::Scene scene = render::build_scene(model(), p, ss);
  if (drag_.active()) {
    const SegmentPose& sp = p[size_t(drag_.segment())];
    const Eigen::Vector3d a = sp.point_W(drag_.point_body());
    scene.spheres.push_back({drag_.target(), 0.02, {0.95f, 0.85f, 0.10f, 1.0f}, "drag"});
    scene.capsules.push_back({a, drag_.target(), 0.006, {0.95f, 0.85f, 0.10f, 1.0f}, "drag"});
  }
  return scene;
}

}  // namespace vibwalk::app
