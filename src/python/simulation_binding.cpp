// vibwalk._core.Simulation: a run stepped from Python (a controller in the loop). The same
// setup::Run the runner steps, with the runner's stopping rules: the divergence guard, a
// non-finite sample, a fall (fall.stop) and the scenario's duration end it.
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "vibwalk/model/names.hpp"
#include "vibwalk/model/number_format.hpp"
#include "vibwalk/runner/run.hpp"
#include "vibwalk/setup/run.hpp"

namespace vibwalk::python {

namespace {

/// The state channels Simulation.state holds (channel units: m, m/s, deg, deg/s).
const std::vector<std::string> kStatePatterns = {"joint.*.angle", "joint.*.rate", "seg.*.pos.*",
                                                 "seg.*.vel.*", "com.*"};
constexpr double kRadToDeg = 57.29577951308232;

class PySimulation {
 public:
  PySimulation(const std::string& scenario, const std::vector<std::string>& sets)
      : path_(scenario) {
    runner::RunRequest request;
    request.scenario_path = scenario;
    request.sets = sets;
    Diagnostics diag;
    {
      py::gil_scoped_release release;
      setup_ = runner::prepare_run(request, diag);
    }
    if (!setup_) {
      std::string text = diag.format();
      while (!text.empty() && text.back() == '\n') text.pop_back();
      throw InputError(text);
    }
    warnings_ = setup_->warnings;
    state_channels_ = std::make_unique<StateChannels>(*setup_->model);
    std::vector<std::string> names;
    for (const Channel& c : state_channels_->channels()) names.push_back(c.name);
    state_index_ = select_names(names, kStatePatterns, {});
    reset();
  }

  void reset() {
    try {
      run_ = std::make_unique<setup::Run>(setup_);
    } catch (const setup::BuildError& e) {
      throw InputError(e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError(path_ + ": error: " + e.what());
    }
    recorder_.set_width(run_->channels().selected().size());
    run_->add_observer(&recorder_);
    end_ = "running";
    message_.clear();
    run_->begin();
    if (!run_->non_finite().empty()) stop_non_finite();
  }

  long step(long n) {
    if (n < 0) throw py::value_error("step: n must be >= 0, got " + std::to_string(n));
    long done = 0;
    InterruptCheck interrupted;
    {
      py::gil_scoped_release release;
      Simulation& sim = run_->simulation();
      while (done < n && end_ == "running") {
        if (interrupted()) break;
        if (sim.steps() >= setup_->total_steps) {
          end_ = "finished";
          break;
        }
        if (!run_->step()) {
          if (!run_->non_finite().empty())
            stop_non_finite();
          else
            stop("diverged", "stopped by the divergence guard at " + sim.stop_message());
          ++done;
          break;
        }
        ++done;
        if (run_->fell() && setup_->scenario.fall.stop) stop("fell", run_->fall_message());
      }
      if (end_ == "running" && sim.steps() >= setup_->total_steps) end_ = "finished";
    }
    interrupted.raise_if_interrupted();
    return done;
  }

  py::dict channels() {
    const auto& row = run_->current_row();
    const auto& ch = run_->channels().selected();
    py::dict d;
    for (size_t i = 0; i < ch.size(); ++i) d[py::str(ch[i].name)] = row[i];
    return d;
  }

  py::dict history() const {
    const auto& ch = run_->channels().selected();
    py::array_t<double> data = recorder_.to_numpy();
    py::dict d;
    for (size_t i = 0; i < ch.size(); ++i) d[py::str(ch[i].name)] = data[py::int_(i)];
    return d;
  }

  py::array_t<double> state() {
    state_channels_->fill(run_->simulation().state(), full_);
    py::array_t<double> out(static_cast<py::ssize_t>(state_index_.size()));
    auto a = out.mutable_unchecked<1>();
    for (size_t i = 0; i < state_index_.size(); ++i)
      a(static_cast<py::ssize_t>(i)) = full_[state_index_[i]];
    return out;
  }

  py::list state_names() const {
    py::list l;
    for (size_t i : state_index_) l.append(state_channels_->channels()[i].name);
    return l;
  }

  py::dict platform() const {
    const PlatformState& p = run_->simulation().state().platform;
    py::dict d;
    d["platform.z"] = p.z;
    d["platform.vz"] = p.vz;
    d["platform.az"] = p.az;
    d["platform.roll"] = p.roll * kRadToDeg;
    d["platform.roll_rate"] = p.roll_rate * kRadToDeg;
    d["platform.roll_acc"] = p.roll_acc * kRadToDeg;
    return d;
  }

  py::list muscle_names() const {
    py::list l;
    for (const auto& m : setup_->model->muscles) l.append(m.name);
    return l;
  }

  py::array_t<double> excitations() const {
    const auto& r = run_->muscles().records();
    py::array_t<double> out(static_cast<py::ssize_t>(r.size()));
    auto a = out.mutable_unchecked<1>();
    for (size_t i = 0; i < r.size(); ++i) a(static_cast<py::ssize_t>(i)) = r[i].excitation;
    return out;
  }

  void set_excitations(const py::array_t<double, py::array::c_style | py::array::forcecast>& e) {
    const auto& muscles = setup_->model->muscles;
    if (setup_->controller == setup::ControllerKind::reflex)
      throw std::runtime_error(
          "set_excitations: the scenario's reflex controller sets the excitations; switch it "
          "off with overrides={'controller': 'none'}");
    if (e.ndim() != 1 || static_cast<size_t>(e.shape(0)) != muscles.size()) {
      std::string names;
      for (const auto& m : muscles) names += (names.empty() ? "" : ", ") + m.name;
      throw py::value_error("set_excitations: expected " + std::to_string(muscles.size()) +
                            " values (the model's muscles in order: " + names + "), got shape (" +
                            shape_text(e) + ")");
    }
    auto a = e.unchecked<1>();
    for (size_t i = 0; i < muscles.size(); ++i) {
      const double v = a(static_cast<py::ssize_t>(i));
      if (!std::isfinite(v))
        throw py::value_error("set_excitations: " + muscles[i].name + " is not finite (" +
                              format_double(v) + ")");
    }
    for (size_t i = 0; i < muscles.size(); ++i)
      run_->excitations().set_schedule(
          static_cast<int>(i), ExcitationSchedule::constant_value(a(static_cast<py::ssize_t>(i))));
  }

  const setup::RunSetup& setup() const { return *setup_; }
  const setup::Run& run() const { return *run_; }
  const std::string& end() const { return end_; }
  const std::string& message() const { return message_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  static std::string shape_text(const py::array& a) {
    std::string s;
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return a.ndim() == 1 ? s + "," : s;
  }
  void stop(const std::string& end, const std::string& message) {
    end_ = end;
    message_ = message;
  }
  void stop_non_finite() {
    stop("diverged",
         "stopped by the divergence guard at t = " + format_double(run_->simulation().time()) +
             " s: channel " + run_->non_finite() + " is not finite");
  }

  std::string path_;
  std::shared_ptr<const setup::RunSetup> setup_;
  std::unique_ptr<setup::Run> run_;
  std::unique_ptr<StateChannels> state_channels_;
  std::vector<size_t> state_index_;
  std::vector<double> full_;
  ColumnRecorder recorder_;
  std::string end_ = "running", message_;
  std::vector<std::string> warnings_;
};

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PySimulation>(m, "Simulation", py::dynamic_attr())
      .def(py::init<const std::string&, const std::vector<std::string>&>(), py::arg("scenario"),
           py::arg("sets"))
      .def("step", &PySimulation::step, py::arg("n") = 1,
           "Advances n substeps (fewer once the run ends: its duration, the divergence guard, "
           "a fall with fall.stop). Returns the substeps done. Runs without the GIL.")
      .def("reset", &PySimulation::reset, "Back to t = 0: a new run from the same setup.")
      .def("channels", &PySimulation::channels,
           "The current sample: {channel: value} in channel units (the CSV's columns).")
      .def("history", &PySimulation::history,
           "Every recorded sample so far: {channel: numpy array}, as Result.channels.")
      .def("set_excitations", &PySimulation::set_excitations, py::arg("excitations"),
           "Sets every muscle's excitation [-] (model order, see muscle_names) from the next "
           "substep on, replacing the scenario's schedules. The muscles clamp to [0, 1]. "
           "Raises RuntimeError under the reflex controller (controller='none' switches it "
           "off).")
      .def_property_readonly("state", &PySimulation::state,
                             "Positions and velocities now (numpy, channel units: m, m/s, deg, "
                             "deg/s), named by state_names.")
      .def_property_readonly("state_names", &PySimulation::state_names,
                             "The channel name of each entry of state.")
      .def_property_readonly("platform", &PySimulation::platform,
                             "The platform now: platform.z [m], vz [m/s], az [m/s^2], roll "
                             "[deg], roll_rate [deg/s], roll_acc [deg/s^2].")
      .def_property_readonly("muscle_names", &PySimulation::muscle_names,
                             "The model's muscles, in the order of set_excitations.")
      .def_property_readonly("excitations", &PySimulation::excitations,
                             "Each muscle's excitation [-] of the last substep.")
      .def_property_readonly(
          "time", [](const PySimulation& s) { return s.run().simulation().time(); },
          "Simulated time [s].")
      .def_property_readonly(
          "steps", [](const PySimulation& s) { return s.run().simulation().steps(); },
          "Substeps done.")
      .def_property_readonly(
          "substep", [](const PySimulation& s) { return s.setup().substep; }, "Substep [s].")
      .def_property_readonly(
          "total_steps", [](const PySimulation& s) { return s.setup().total_steps; },
          "Substeps of the scenario's duration.")
      .def_property_readonly(
          "duration", [](const PySimulation& s) { return s.setup().duration(); },
          "The scenario's duration [s].")
      .def_property_readonly("end", &PySimulation::end,
                             "'running', or how the run ended: 'finished', 'diverged' or 'fell'.")
      .def_property_readonly("message", &PySimulation::message,
                             "The guard's or the fall's message ('' while running).")
      .def_property_readonly(
          "done", [](const PySimulation& s) { return s.end() != "running"; },
          "True once the run ended.")
      .def_property_readonly(
          "fell", [](const PySimulation& s) { return s.run().fell(); },
          "True once the study's measures saw a fall.")
      .def_property_readonly(
          "units", [](const PySimulation& s) { return units_of(s.run().channels().selected()); },
          "{channel: unit} of the recorded channels.")
      .def_property_readonly("warnings", &PySimulation::warnings,
                             "The compile's warnings (path:line: warning: ...).");
}

}  // namespace vibwalk::python
