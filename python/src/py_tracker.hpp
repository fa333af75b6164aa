// A Tracker whose law is a Python method (pybind11 trampoline): ntrailer.Tracker subclassed in
// Python. Every call into Python re-acquires the GIL (the simulation runs without it); an
// exception raised by the law ends the run (plugin error) and is kept to be re-raised in Python.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "ntrailer/tracker.hpp"

namespace ntrailer::python {

class PyTracker : public Tracker {
 public:
  int state_size() const override;
  int memory_size() const override;
  bool supports_jets() const override;
  std::vector<std::string> signal_names() const override;
  void initial_state(const TrackerInput<double>& in, std::span<double> x) const override;
  TrackerOutput<double> evaluate(const TrackerInput<double>& in, TrackerContext<double>& ctx) const override;
  TrackerOutput<Jet> evaluate(const TrackerInput<Jet>& in, TrackerContext<Jet>& ctx) const override;

  /// The first Python exception raised by the law since the last call (None if none); clears it.
  pybind11::object take_error() const;

 private:
  template <class T>
  TrackerOutput<T> call_law(const TrackerInput<T>& in, TrackerContext<T>& ctx) const;
  [[noreturn]] void keep(pybind11::error_already_set& e) const;
  mutable pybind11::object error_;  // guarded by the GIL
  mutable int memories_ = -1, states_ = -1, signals_ = -1;  // memory_size(), state_size(), signals, asked once
};

/// The context handed to a Python law: Atan2c memories and continuous states, bounds-checked.
template <class T>
struct ContextView {
  TrackerContext<T>* ctx;
  int memories, states, signals;
  int order;  // of the input's Jets (0 on floats): a plain number given for a Jet becomes a constant of it
};

/// A Python value as T; on Jets a plain number is a constant of the given order.
template <class T>
T scalar_as(pybind11::handle v, int order) {
  if constexpr (std::is_same_v<T, Jet>)
    if (pybind11::isinstance<pybind11::float_>(v) || pybind11::isinstance<pybind11::int_>(v))
      return Jet(v.cast<double>(), order);
  return v.cast<T>();
}

}  // namespace ntrailer::python
