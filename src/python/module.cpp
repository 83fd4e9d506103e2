// vibwalk._core: the extension module. The package python/vibwalk wraps it (docs/python.md).
#include "bindings.hpp"
#include "vibwalk/runner/run.hpp"
#include "vibwalk/runner/version.hpp"

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using vibwalk::python::InputError;
  m.doc() =
      "vibwalk's C++ core (pybind11). Use the vibwalk package: vibwalk.run, "
      "vibwalk.describe, vibwalk.Simulation.";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad input (a missing file, a bad model or scenario line, an unknown key, a bad value). "
      "The message is the text vibwalk-run prints on stderr for the same input.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });
  m.attr("__version__") = vibwalk::runner::vibwalk_version();
  m.attr("commit") = vibwalk::runner::vibwalk_git_commit();
  m.attr("EXIT_OK") = vibwalk::runner::kExitOk;
  m.attr("EXIT_FAILED") = vibwalk::runner::kExitFailed;
  m.attr("EXIT_BAD_INPUT") = vibwalk::runner::kExitBadInput;
  m.attr("EXIT_DIVERGED") = vibwalk::runner::kExitDiverged;
  m.attr("EXIT_FELL") = vibwalk::runner::kExitFell;
  m.attr("EXIT_INTERRUPTED") = vibwalk::runner::kExitInterrupted;
  vibwalk::python::bind_run(m);
  vibwalk::python::bind_simulation(m);
}
