#include "session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/render/scene_builder.hpp"
#include "vibwalk/runner/parameters.hpp"
#include "vibwalk/runner/scenario.hpp"

namespace vibwalk::app {

namespace {

/// True if the file's root element is <vibwalk_scenario>.
bool looks_like_scenario(const std::string& path) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The root element's name: skip the declaration, comments (which may hold '<') and
  // other <! ... > or <? ... ?> parts before it.
  size_t at = 0;
  while ((at = text.find('<', at)) != std::string::npos) {
    if (text.compare(at, 4, "<!--") == 0) {
      at = text.find("-->", at + 4);
      if (at == std::string::npos) return false;
      continue;
    }
    const char c = at + 1 < text.size() ? text[at + 1] : 0;
    if (c != '?' && c != '!') return text.compare(at + 1, 16, "vibwalk_scenario") == 0;
    ++at;
  }
  return false;
}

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
      status_ = "could not load " + path + ": keeping " + model_.name;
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

bool Session::load(const std::string& path) {
  Diagnostics diag;
  if (!std::filesystem::exists(path)) {
    errors_ = path + ": error: cannot open the file";
    return false;
  }
  const bool scenario = looks_like_scenario(path);
  std::optional<Model> model;
  std::vector<double> excitation;
  JointAngles angles;
  SimSettings settings = settings_;
  PlatformSettings platform = platform_;
  std::optional<PlatformMotion> scenario_motion;
  std::optional<PdPostureParams> scenario_pd;
  std::optional<ReflexParams> scenario_reflex;
  bool scenario_pd_simulation = false;
  std::vector<std::string> watched{path};
  if (!scenario) {
    model = load_model(path, diag);
    if (!model) {
      errors_ = messages(diag);
      return false;
    }
    excitation.assign(model->muscles.size(), 0.0);
    angles = zero_angles(*model);
    if (is_scenario_ || !has_model()) {  // a model file starts with a still platform
      platform.on = false;
      if (platform.waveform == Waveform::scenario) platform.waveform = Waveform::sine;
    }
  } else {
    std::optional<runner::Scenario> sc = runner::load_scenario(path, diag);
    if (!sc) {
      errors_ = messages(diag);
      return false;
    }
    model = load_model(sc->model_file, diag);
    if (!model) {
      errors_ = messages(diag);
      return false;
    }
    watched.push_back(sc->model_file);
    if (!sc->sets.empty()) {
      runner::ParameterTable table(*model, *sc);
      for (const runner::ScenarioSet& s : sc->sets) {
        const std::string e = table.set(s.key, s.value);
        if (!e.empty()) diag.error(path, s.line, e);
      }
      if (table.model_changed()) {
        check_model(*model, sc->model_file, diag);
        resolve_model(*model);
      }
    }
    if (diag.has_errors() || !runner::resolve_against_model(*sc, *model, diag)) {
      errors_ = messages(diag);
      return false;
    }
    std::string e;
    scenario_motion = runner::make_platform_motion(sc->platform, &e);
    if (!scenario_motion) {
      errors_ = e;
      return false;
    }
    for (const auto& s : sc->muscle_schedules) excitation.push_back(s.at_time(0.0));
    angles = zero_angles(*model);
    std::map<std::string, double> deg(sc->initial_deg.begin(), sc->initial_deg.end());
    set_angles_deg(*model, deg, angles);
    if (sc->substep) settings.substep = *sc->substep;
    settings.solver = sc->solver;
    settings.hold_sacrum = sc->root_held;
    // The scenario's posture controller (docs/scenario-format.md <controller>).
    if (sc->controller != "none") settings.posture_pd = true;
    scenario_pd = runner::controller_pd_params(sc->control, sc->initial_deg);
    if (sc->controller == "reflex")
      scenario_reflex = runner::controller_reflex_params(sc->control, *model, sc->initial_deg);
    scenario_pd_simulation = sc->control.mobility == runner::MobilitySource::simulation;
    const runner::PlatformSpec& ps = sc->platform;
    platform = PlatformSettings{};
    platform.on = ps.kind != runner::PlatformKind::still || !ps.roll.empty();
    if (ps.kind == runner::PlatformKind::sine && ps.roll.size() <= 1) {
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
  }
  if (diag.all().size())
    errors_ = messages(diag);  // warnings only
  else
    errors_.clear();

  const bool same_model = has_model() && model->muscles.size() == model_.muscles.size();
  model_ = std::move(*model);
  path_ = path;
  is_scenario_ = scenario;
  initial_angles_ = angles;
  initial_excitations_ = excitation;
  scenario_motion_ = scenario_motion;
  scenario_pd_ = scenario_pd;
  scenario_reflex_ = scenario_reflex;
  scenario_pd_simulation_mobility_ = scenario_pd_simulation;
  settings_ = settings;
  platform_ = platform;
  const bool link = excitations_.link();
  const std::vector<double> keep = excitations_.values();
  excitations_ = ExcitationPanel(model_);
  excitations_.set_link(link);
  // A reloaded model file keeps the sliders; a scenario (or a new model) sets them.
  excitations_.assign(same_model && !scenario ? keep : excitation);
  if (plot_muscle >= excitations_.size()) plot_muscle = 0;
  watch_.watch(watched);
  rebuild();
  status_ = path + ": " + model_.name + ", " + fmt(model_.total_mass(), "%.1f") + " kg, " +
            fmt(model_.subject.height, "%.3f") + " m" + (scenario ? " (scenario)" : "");
  return true;
}

void Session::rebuild() {
  recorder_.stop(nullptr);
  drag_.release();
  std::string e;
  std::optional<PlatformMotion> motion =
      platform_motion(platform_, &e, scenario_motion_ ? &*scenario_motion_ : nullptr);
  if (!motion) {
    errors_ = e;
    platform_.on = false;
    motion = PlatformMotion();
  }
  SimulationOptions o;
  o.substep = settings_.substep > 0 ? settings_.substep : model_.simulation.substep;
  o.base = settings_.hold_sacrum ? BaseMode::fixed : BaseMode::floating;
  o.platform = *motion;
  o.initial_angles = initial_angles_;
  sim_.reset();
  sim_ = std::make_unique<Simulation>(model_, o);
  MuscleSetOptions mo;
  mo.solver = settings_.solver;
  mo.initial_activations = excitations_.values();
  for (double& a : mo.initial_activations) a = std::max(a, model_.constants.a_min);
  host_.set(std::make_unique<MuscleSet>(model_, mo));
  sim_->add_actuator(&drag_);
  posture_.reset();
  reflex_.reset();
  if (settings_.posture_pd && scenario_reflex_) {
    // Before the muscles: the reflexes set their excitations (over the sliders').
    reflex_ = std::make_unique<ReflexController>(
        model_, *scenario_reflex_, host_.get(),
        scenario_pd_simulation_mobility_ ? simulation_mobility(*sim_) : model_mobility(model_));
    sim_->add_actuator(reflex_.get());
  }
  sim_->add_actuator(&host_);
  if (settings_.posture_pd && !scenario_reflex_) {
    // A scenario's own gains, law and targets (docs/scenario-format.md <controller>); a
    // model file gets the defaults.
    PdPostureParams pp = scenario_pd_ ? *scenario_pd_ : pd_default_params();
    pp.muscle_tone = -1;  // the sliders drive the muscles
    // A model file alone: the standing scenarios' law and gain scaling, so that a rescaled
    // subject stands (issue 18, docs/posture-control.md).
    const bool own = !scenario_pd_;
    if (own) {
      pp.law = PdLaw::limited_damping;
      pp.scale_with_subject = true;
    }
    posture_ = std::make_unique<PdPostureController>(model_, pp, nullptr,
                                                     scenario_pd_simulation_mobility_ || own
                                                         ? simulation_mobility(*sim_)
                                                         : model_mobility(model_));
    sim_->add_actuator(posture_.get());
  }
  settings_.substep = sim_->substep();
  applied_settings_ = settings_;
  applied_platform_ = platform_;
  clock_.reset(sim_->substep());
  clock_.set_max_steps(std::max(1L, std::lround(settings_.max_frame_sim / sim_->substep())));
  plot_every_ = std::max(1L, std::lround(plots_.interval / sim_->substep()));
  plots_.resize(static_cast<int>(model_.muscles.size()));
  sample_plots();
}

bool Session::apply_platform() {
  if (!has_model() || platform_ == applied_platform_) return true;
  std::string e;
  if (!platform_motion(platform_, &e, scenario_motion_ ? &*scenario_motion_ : nullptr)) {
    errors_ = e;
    platform_ = applied_platform_;
    return false;
  }
  rebuild();
  return true;
}

void Session::apply_sim_settings() {
  if (!has_model()) return;
  if (settings_.solver != applied_settings_.solver) {
    muscles().set_solver_override(settings_.solver);
    applied_settings_.solver = settings_.solver;
  }
  if (settings_.max_frame_sim != applied_settings_.max_frame_sim) {
    clock_.set_max_steps(std::max(1L, std::lround(settings_.max_frame_sim / sim_->substep())));
    applied_settings_.max_frame_sim = settings_.max_frame_sim;
  }
  if (settings_.substep != applied_settings_.substep ||
      settings_.hold_sacrum != applied_settings_.hold_sacrum ||
      settings_.posture_pd != applied_settings_.posture_pd)
    rebuild();
}

void Session::set_muscle_solver(int i, SolverKind s) {
  if (i < 0 || size_t(i) >= model_.muscles.size()) return;
  model_.muscles[size_t(i)].solver = s;
  model_.muscles[size_t(i)].solver_given = true;
  MuscleSetOptions mo;
  mo.solver = settings_.solver;
  for (const MuscleRecord& r : muscles().records())
    mo.initial_activations.push_back(r.update.activation);
  if (mo.initial_activations.empty()) mo.initial_activations = excitations_.values();
  if (reflex_) {
    rebuild();  // the reflex controller holds the MuscleSet: build both anew
    return;
  }
  host_.set(std::make_unique<MuscleSet>(model_, mo));
}

bool Session::rescale(double height, double mass) {
  if (!(height > 0.3 && height < 3.0) || !(mass > 5 && mass < 500)) {
    errors_ = "subject: error: height must be within (0.3, 3) m and mass within (5, 500) kg";
    return false;
  }
  model_.subject.height = height;
  model_.subject.mass = mass;
  resolve_model(model_);
  errors_.clear();
  rebuild();
  status_ = path_ + ": " + model_.name + ", " + fmt(model_.total_mass(), "%.1f") + " kg, " +
            fmt(model_.subject.height, "%.3f") + " m (rescaled)";
  return true;
}

long Session::advance(double wall_dt) {
  if (!has_model()) return 0;
  const bool run = settings_.running && !sim_->stopped();
  const long n = clock_.advance(wall_dt, run ? settings_.target_rtf : 0.0);
  long done = 0;
  for (long i = 0; i < n; ++i) {
    if (!step_once()) break;
    ++done;
  }
  if (wall_dt > 0) {
    rtf_wall_ += wall_dt;
    rtf_sim_ += done * sim_->substep();
    if (rtf_wall_ >= 0.5) {
      measured_rtf_ = rtf_sim_ / rtf_wall_;
      rtf_wall_ = rtf_sim_ = 0;
    }
  }
  return done;
}

bool Session::step_once() {
  if (!has_model()) return false;
  MuscleSet& m = muscles();
  for (int i = 0; i < excitations_.size() && i < m.size(); ++i)
    m.set_excitation(i, excitations_.value(i));
  if (!sim_->step()) return false;
  after_step();
  return true;
}

void Session::after_step() {
  const long s = sim_->steps();
  if (s % plot_every_ == 0) sample_plots();
  recorder_.sample(s, sim_->state(), muscles().records());
}

void Session::sample_plots() {
  const BodyState& st = sim_->state();
  const auto& rec = muscles().records();
  for (size_t i = 0; i < plots_.muscles.size(); ++i) {
    auto& t = plots_.muscles[i];
    const bool have = i < rec.size();
    // The excitation the muscle got (the slider's, or the reflexes' under reflex control).
    t.excitation.push(float(have ? rec[i].excitation : excitations_.value(int(i))));
    t.activation.push(float(have ? rec[i].update.activation : model_.constants.a_min));
    t.force.push(float(have ? rec[i].update.f_se : 0.0));
    t.l_ce.push(float(have ? rec[i].update.l_ce : 0.0));
  }
  plots_.platform_z.push(float(st.platform.z * 1e3));
  plots_.com_x.push(float(st.com_W.x()));
  plots_.com_y.push(float(st.com_W.y()));
  plots_.com_z.push(float(st.com_W.z()));
}

void Session::reset() {
  if (!has_model()) return;
  recorder_.stop(nullptr);
  sim_->reset();
  clock_.reset();
  plots_.clear();
  sample_plots();
}

bool Session::start_recording(const std::string& dir) {
  if (!has_model()) return false;
  const long every = std::max(1L, std::lround(1.0 / (settings_.record_rate * sim_->substep())));
  std::string e;
  if (!recorder_.start(model_, dir, every, &e)) {
    errors_ = e;
    return false;
  }
  recorder_.sample(0, sim_->state(), muscles().records());  // the current state first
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
  for (const SegmentState& s : sim_->state().segments) p.push_back(s.pose);
  return p;
}

render::Scene Session::scene(bool joint_axes) const {
  if (!has_model()) return {};
  const BodyState& st = sim_->state();
  const std::vector<SegmentPose> p = poses();
  render::SceneState ss;
  const auto& rec = host_.get()->records();
  if (rec.size() == model_.muscles.size()) {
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
  render::Scene scene = render::build_scene(model_, p, ss);
  if (drag_.active()) {
    const SegmentPose& sp = p[size_t(drag_.segment())];
    const Eigen::Vector3d a = sp.point_W(drag_.point_body());
    scene.spheres.push_back({drag_.target(), 0.02, {0.95f, 0.85f, 0.10f, 1.0f}, "drag"});
    scene.capsules.push_back({a, drag_.target(), 0.006, {0.95f, 0.85f, 0.10f, 1.0f}, "drag"});
  }
  return scene;
}

}  // namespace vibwalk::app
