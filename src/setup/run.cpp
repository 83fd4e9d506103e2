#include "vibwalk/setup/run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "xml_reader.hpp"

namespace vibwalk::setup {

/// Feeds the study's measures every recorded sample.
class Run::MeasuresObserver : public SampleObserver {
 public:
  MeasuresObserver(const Model& model, const measures::MeasureOptions& options)
      : measures_(model, options) {}
  void on_sample(const Sample& s) override {
    activations_.resize(s.muscles.size());
    for (size_t i = 0; i < s.muscles.size(); ++i) activations_[i] = s.muscles[i].update.activation;
    measures_.add(s.state, activations_);
  }
  const measures::StandingMeasures& measures() const { return measures_; }
  void add_substep(const BodyState& state) { measures_.add_substep(state); }

 private:
  measures::StandingMeasures measures_;
  std::vector<double> activations_;
};

Run::Run(std::shared_ptr<const RunSetup> setup, std::vector<Actuator*> extra)
    : setup_(std::move(setup)), channels_(*setup_->model) {
  const RunSetup& s = *setup_;
  try {
    sim_ = std::make_unique<Simulation>(s.model, s.options);
  } catch (const std::exception& e) {
    throw BuildError(s.model->source_path + ": error: the body cannot be built: " + e.what());
  }
  muscles_ = std::make_unique<MuscleSet>(s.model, s.muscle_options);
  excitation_ = std::make_unique<ExcitationController>(*muscles_, s.schedules);
  auto mobility = [this, &s] {
    return s.simulation_mobility ? simulation_mobility(*sim_) : model_mobility(*s.model);
  };
  try {
    if (s.controller == ControllerKind::pd_posture)
      pd_ = std::make_unique<PdPostureController>(*s.model, s.pd, nullptr, mobility());
    else if (s.controller == ControllerKind::reflex)
      reflex_ = std::make_unique<ReflexController>(*s.model, s.reflex, muscles_.get(), mobility());
    else if (s.controller == ControllerKind::walking)
      walking_ =
          std::make_unique<WalkingController>(*s.model, s.walking, muscles_.get(), mobility());
  } catch (const std::invalid_argument& e) {
    throw BuildError(s.scenario.path + ":" + std::to_string(s.scenario.controller_line) +
                     ": error: <controller>: " + e.what());
  }
  // Order of every substep: the front end's actuators, the schedules, the controller
  // (the reflexes set excitations over the schedules'), then the muscles.
  for (Actuator* a : extra) sim_->add_actuator(a);
  sim_->add_actuator(excitation_.get());
  if (pd_) sim_->add_actuator(pd_.get());
  if (reflex_) sim_->add_actuator(reflex_.get());
  if (walking_) sim_->add_actuator(walking_.get());
  sim_->add_actuator(muscles_.get());
  muscles_->initialise(sim_->state());
  if (walking_)  // issue 16: the walking law's stance flags (0 or 1)
    for (int side : {0, 1})
      channels_.add({side == 0 ? "gait.L.stance" : "gait.R.stance", "-"},
                    [this, side] { return walking_->in_stance(side) ? 1.0 : 0.0; });
  if (s.options.sagittal_plane) {  // the hold's loads on the root (docs/walking.md)
    const char* names[3] = {"test.sagittal_plane.force", "test.sagittal_plane.roll_torque",
                            "test.sagittal_plane.yaw_torque"};
    for (int i = 0; i < 3; ++i)
      channels_.add({names[i], i == 0 ? "N" : "N m"},
                    [this, i] { return sim_->state().sagittal_hold[i]; });
  }
  if (muscles_->size() > 0) {  // docs/walking.md "Measures": Wang 2012, basal included
    metabolic_ = std::make_unique<MetabolicPower>(*s.model);
    channels_.add({"metabolic.power", "W"}, [this] { return metabolic_->watts(*muscles_); });
  }
  channels_.select(s.record_channels, s.record_exclude);
  if (s.measures) {
    measures_ = std::make_unique<MeasuresObserver>(*s.model, s.measure_options);
    observers_.push_back(measures_.get());
  }
}

Run::~Run() = default;

const measures::StandingMeasures* Run::measures() const {
  return measures_ ? &measures_->measures() : nullptr;
}

void Run::add_observer(SampleObserver* observer) {
  observers_.push_back(observer);
}

void Run::remove_observer(SampleObserver* observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), observer), observers_.end());
}

const std::vector<double>& Run::current_row() {
  channels_.fill(sim_->state(), muscles_->records(), row_);
  return row_;
}

bool Run::record() {
  if (!non_finite_.empty()) return false;
  const std::vector<double>& row = current_row();
  for (size_t i = 0; i < row.size(); ++i)
    if (!std::isfinite(row[i])) {
      non_finite_ = channels_.selected()[i].name + " = " +
                    (std::isnan(row[i]) ? "nan"
                     : row[i] > 0       ? "inf"
                                        : "-inf");
      return false;
    }
  const Sample s{sim_->steps(), sim_->state(), muscles_->records(), row};
  for (SampleObserver* o : observers_) o->on_sample(s);
  return true;
}

void Run::change_platform(std::shared_ptr<const RunSetup> setup) {
  sim_->set_platform_motion(setup->options.platform_motion);
  setup_ = std::move(setup);
}

void Run::begin() {
  if (measures_) measures_->add_substep(sim_->state());
  const Model& m = *setup_->model;
  gait_feet_[0] = m.segment_index("foot_l");
  gait_feet_[1] = m.segment_index("foot_r");
  // Only under the walking controller: a standing body that unloads its feet on the moving
  // platform would count steps too (standing.xml at 20 mm, 2 Hz: 41 "steps" in 10 s).
  if (measures_ && setup_->controller == ControllerKind::walking && gait_feet_[0] >= 0 &&
      gait_feet_[1] >= 0) {
    // The trunk: the spine segment, else the root. The XcoM's pendulum: the COM's height
    // above the feet's mean in the first state (the standing measures' choice).
    const int spine = m.segment_index("spine");
    gait_trunk_ = spine >= 0 ? spine : 0;
    const BodyState& st = sim_->state();
    const double feet_y = 0.5 * (st.segments[size_t(gait_feet_[0])].pose.p_W.y() +
                                 st.segments[size_t(gait_feet_[1])].pose.p_W.y());
    const double g = m.simulation.gravity;
    // The events' debounce: the walking phase's own when it has one, else the measures'
    // default (walking_measures.hpp, kDefaultMinPhaseTime).
    measures::GaitDebounce db;
    const WalkingReflexParams& law = setup_->walking.law;
    if (law.min_stance_time > 0) db.min_stance = law.min_stance_time;
    if (law.min_swing_time > 0) db.min_swing = law.min_swing_time;
    gait_ = std::make_unique<measures::WalkingMeasures>(
        measures::stance_threshold(m.total_mass(), g), std::max(1e-3, st.com_W.y() - feet_y), g,
        m.total_mass(), db);
    add_gait_sample();
  }
  record();
}

void Run::add_gait_sample() {
  const BodyState& st = sim_->state();
  measures::WalkingSample w;
  w.t = st.time;
  for (int f = 0; f < 2; ++f) {
    w.load[size_t(f)] = st.feet[size_t(f)].force_W.y();
    const Eigen::Vector3d& p = st.segments[size_t(gait_feet_[f])].pose.p_W;
    w.foot_x[size_t(f)] = p.x();
    w.foot_z[size_t(f)] = p.z();
  }
  w.com_x = st.com_W.x();
  w.com_z = st.com_W.z();
  w.com_vz = st.com_v_W.z();
  w.trunk_z = st.segments[size_t(gait_trunk_)].pose.p_W.z();
  w.walkway_z = st.platform.z;
  w.walkway_vz = st.platform.vz;
  if (metabolic_) w.metabolic_power = metabolic_->watts(*muscles_);
  gait_->add(w);
}

bool Run::step() {
  if (!sim_->step()) return false;
  if (measures_) measures_->add_substep(sim_->state());
  if (gait_) add_gait_sample();
  return sim_->steps() % setup_->record_every != 0 || record();
}

bool Run::fell() const {
  return measures_ && measures_->measures().fell();
}

std::string Run::fall_message() const {
  if (!fell()) return "";
  const auto& m = measures_->measures();
  // Six significant digits: the time is a sum of substeps, so the shortest round-trip form
  // shows rounding noise ("0.41000000000000003").
  char t[32];
  std::snprintf(t, sizeof t, "%.6g", m.summary_fall_time());
  return "fell at t = " + std::string(t) + " s: " + m.fall_reason();
}

}  // namespace vibwalk::setup
