// Shared parts of the vibwalk._core extension: the InputError exception, the column
// recorder behind Result.channels and Simulation.history(), and the Ctrl-C check of long
// calls that run without the GIL.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "vibwalk/sim/channels.hpp"
#include "vibwalk/sim/sample_observer.hpp"

namespace vibwalk::python {

namespace py = pybind11;

/// Raised to Python as vibwalk.InputError (a ValueError): bad input, with the CLI's text.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Every recorded sample's row, for numpy. Rows are kept as they come; to_numpy() returns
/// them as a (channels, samples) array so that each channel is one contiguous row.
class ColumnRecorder : public SampleObserver {
 public:
  void set_width(size_t channels) {
    width_ = channels;
    data_.clear();
  }
  void on_sample(const Sample& s) override {
    data_.insert(data_.end(), s.row.begin(), s.row.end());
  }
  size_t rows() const { return width_ ? data_.size() / width_ : 0; }
  /// Needs the GIL.
  py::array_t<double> to_numpy() const;

 private:
  size_t width_ = 0;
  std::vector<double> data_;
};

/// {name: unit} and [names] of a channel list, in order.
py::dict units_of(const std::vector<Channel>& channels);
py::list names_of(const std::vector<Channel>& channels);

/// Polled without the GIL: every `every` calls it takes the GIL and asks Python whether a
/// signal (Ctrl-C) arrived; true from then on. raise_if_interrupted() then raises it.
class InterruptCheck {
 public:
  explicit InterruptCheck(long every = 2000) : every_(every) {}
  bool operator()();
  /// With the GIL: raises KeyboardInterrupt (the pending error) if a signal stopped it.
  void raise_if_interrupted() const;

 private:
  long every_, calls_ = 0;
  bool interrupted_ = false;
};

void bind_run(py::module_& m);
void bind_simulation(py::module_& m);

}  // namespace vibwalk::python
