// vibwalk._core.run and describe: a whole run through the runner's run_request (the same
// compile, loop, outputs and summary as vibwalk-run), without the GIL.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "vibwalk/frames/offscreen_frames.hpp"
#include "vibwalk/model/describe.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/runner/run.hpp"

namespace vibwalk::python {

namespace {

/// Remembers the channel list of the run (selected once the run is built) and its rows.
class Columns : public SampleObserver {
 public:
  void on_sample(const Sample& s) override {
    if (recorder_.rows() == 0 && width_ != s.row.size()) recorder_.set_width(width_ = s.row.size());
    recorder_.on_sample(s);
  }
  const ColumnRecorder& recorder() const { return recorder_; }

 private:
  ColumnRecorder recorder_;
  size_t width_ = 0;
};

py::dict run(const std::string& scenario, const std::string& out,
             const std::vector<std::string>& sets, double video_fps) {
  runner::RunRequest request;
  request.scenario_path = scenario;
  request.out_dir = out;
  request.sets = sets;
  request.video_fps = video_fps;
  Columns columns;
  InterruptCheck interrupted;
  frames::OffscreenFrames frames;
  runner::RunHooks hooks;
  hooks.should_stop = [&interrupted] { return interrupted(); };
  hooks.interrupt_exit_code = [] { return runner::kExitInterrupted; };
  hooks.renderer = out.empty() ? nullptr : &frames;
  hooks.observers.push_back(&columns);
  runner::RunOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome = runner::run_request(request, hooks);
  }
  interrupted.raise_if_interrupted();
  if (!outcome.result) {
    std::string text = outcome.messages;
    while (!text.empty() && text.back() == '\n') text.pop_back();
    if (outcome.exit_code == runner::kExitBadInput) throw InputError(text);
    throw std::runtime_error(text);
  }
  py::dict d;
  d["exit_code"] = outcome.exit_code;
  d["messages"] = outcome.messages;
  d["summary"] = outcome.result->summary;
  d["data"] = columns.recorder().to_numpy();
  return d;
}

std::string describe(const std::string& path, const std::vector<std::string>& sets) {
  Diagnostics diag;
  std::string json;
  {
    py::gil_scoped_release release;
    // The model file as vibwalk-run --describe reads it (the same messages); overrides
    // then go through the run's compile step, the model file alone.
    if (const auto model = load_model(path, diag); model && sets.empty()) {
      json = describe_json(*model);
    } else if (model) {
      runner::RunRequest request;
      request.scenario_path = path;
      request.sets = sets;
      if (const auto setup = runner::prepare_run(request, diag))
        json = describe_json(*setup->model);
    }
  }
  if (json.empty()) {
    std::string text = diag.format();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    throw InputError(text);
  }
  return json;
}

/// Compiles without running: "" or the warnings; raises InputError.
std::string check(const std::string& scenario, const std::vector<std::string>& sets) {
  runner::RunRequest request;
  request.scenario_path = scenario;
  request.sets = sets;
  Diagnostics diag;
  std::shared_ptr<const setup::RunSetup> setup;
  {
    py::gil_scoped_release release;
    setup = runner::prepare_run(request, diag);
  }
  std::string text = diag.format();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  if (!setup) throw InputError(text);
  return text;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("scenario"), py::arg("out"), py::arg("sets"),
        py::arg("video_fps") = 0.0,
        "Runs a scenario as vibwalk-run does (out='' writes nothing). Returns a dict: "
        "exit_code, messages (stderr text), summary (summary.json text), data (channels x "
        "samples). Raises InputError on bad input. vibwalk.run wraps it.");
  m.def("check", &check, py::arg("scenario"), py::arg("sets"),
        "Compiles a run without running it (the same checks as vibwalk.run). Returns the "
        "warnings' text ('' if none); raises InputError with vibwalk-run's text.");
  m.def("describe", &describe, py::arg("path"), py::arg("sets"),
        "The resolved model of a model file with overrides, as the JSON text of "
        "vibwalk-run --describe. Raises InputError. vibwalk.describe wraps it.");
}

}  // namespace vibwalk::python
