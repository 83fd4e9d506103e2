#include "bindings.hpp"

namespace vibwalk::python {

py::array_t<double> ColumnRecorder::to_numpy() const {
  const size_t n = rows();
  py::array_t<double> out({width_, n});
  auto a = out.mutable_unchecked<2>();
  for (size_t r = 0; r < n; ++r)
    for (size_t c = 0; c < width_; ++c)
      a(static_cast<py::ssize_t>(c), static_cast<py::ssize_t>(r)) = data_[r * width_ + c];
  return out;
}

py::dict units_of(const std::vector<Channel>& channels) {
  py::dict d;
  for (const Channel& c : channels) d[py::str(c.name)] = c.unit;
  return d;
}

py::list names_of(const std::vector<Channel>& channels) {
  py::list l;
  for (const Channel& c : channels) l.append(c.name);
  return l;
}

bool InterruptCheck::operator()() {
  if (interrupted_) return true;
  if (++calls_ % every_ != 0) return false;
  py::gil_scoped_acquire gil;
  // Signals reach only the main thread; elsewhere this is 0 at once.
  if (PyErr_CheckSignals() != 0) interrupted_ = true;
  return interrupted_;
}

void InterruptCheck::raise_if_interrupted() const {
  if (interrupted_ && PyErr_Occurred()) throw py::error_already_set();
}

}  // namespace vibwalk::python
