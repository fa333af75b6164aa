#include "py_tracker.hpp"

#include <pybind11/stl.h>

#include <stdexcept>

#include "bindings.hpp"

namespace py = pybind11;

namespace ntrailer::python {

int PyTracker::state_size() const { PYBIND11_OVERRIDE(int, Tracker, state_size, ); }
int PyTracker::memory_size() const { PYBIND11_OVERRIDE(int, Tracker, memory_size, ); }
bool PyTracker::supports_jets() const { PYBIND11_OVERRIDE(bool, Tracker, supports_jets, ); }
std::vector<std::string> PyTracker::signal_names() const {
  PYBIND11_OVERRIDE(std::vector<std::string>, Tracker, signal_names, );
}

void PyTracker::keep(py::error_already_set& e) const {
  const std::string what = e.what();
  if (!error_ || error_.is_none()) error_ = e.value();
  throw std::runtime_error("Python tracker: " + what);
}

py::object PyTracker::take_error() const {
  py::object e = error_ ? error_ : py::none();
  error_ = py::none();
  return e;
}

namespace {
int jet_order(double) { return 0; }
int jet_order(const Jet& t) { return t.order(); }

/// A broken contract of the law, raised in Python as a TypeError once the run has ended.
[[noreturn]] void contract_error(const std::string& message) {
  PyErr_SetString(PyExc_TypeError, message.c_str());
  throw py::error_already_set();
}

}  // namespace

void PyTracker::initial_state(const TrackerInput<double>& in, std::span<double> x) const {
  if (x.empty()) return;
  py::gil_scoped_acquire gil;
  try {
    py::function f = py::get_override(static_cast<const Tracker*>(this), "initial_state");
    if (!f) return;  // zeros
    const auto v = f(py::cast(&in, py::return_value_policy::reference)).cast<std::vector<double>>();
    if (v.size() != x.size())
      contract_error("initial_state() returned " + std::to_string(v.size()) + " values, state_size() is " +
                     std::to_string(x.size()));
    std::copy(v.begin(), v.end(), x.begin());
  } catch (py::error_already_set& e) {
    keep(e);
  }
}

template <class T>
TrackerOutput<T> PyTracker::call_law(const TrackerInput<T>& in, TrackerContext<T>& ctx) const {
  py::gil_scoped_acquire gil;
  try {
    py::function law = py::get_override(static_cast<const Tracker*>(this), "law");
    if (!law) contract_error("a Python tracker must define law(self, inp, ctx)");
    if (memories_ < 0) memories_ = memory_size(), states_ = state_size(), signals_ = int(signal_names().size());
    const int order = jet_order(in.t);
    ContextView<T> view{&ctx, memories_, states_, signals_, order};
    const py::object out = law(py::cast(&in, py::return_value_policy::reference),
                               py::cast(&view, py::return_value_policy::reference));
    const auto wrong = [&] {
      return std::string("law() must return (omega, v) of the input's type (") +
             (std::is_same_v<T, double> ? "float" : "Jet") + "), got " + py::repr(out).cast<std::string>();
    };
    if (!py::isinstance<py::tuple>(out) || py::len(out) != 2) contract_error(wrong());
    try {
      return {scalar_as<T>(out[py::int_(0)], order), scalar_as<T>(out[py::int_(1)], order)};
    } catch (const py::cast_error&) {
      contract_error(wrong());
    }
  } catch (py::error_already_set& e) {
    keep(e);
  }
}

TrackerOutput<double> PyTracker::evaluate(const TrackerInput<double>& in, TrackerContext<double>& ctx) const {
  return call_law(in, ctx);
}
TrackerOutput<Jet> PyTracker::evaluate(const TrackerInput<Jet>& in, TrackerContext<Jet>& ctx) const {
  return call_law(in, ctx);
}

namespace {

void check(int i, int size, const char* what, const char* declared_by) {
  if (i < 0 || i >= size)
    throw py::index_error(std::string(what) + " " + std::to_string(i) + " outside [0, " + std::to_string(size) +
                          ") (declare it with " + declared_by + ")");
}

template <class T>
void bind_scalar_types(py::module_& m, const std::string& suffix) {
  const auto ro = py::return_value_policy::reference_internal;
  py::class_<Posture<T>>(m, ("Posture" + suffix).c_str(), "A posture (theta, x, y).")
      .def_property_readonly("theta", [](const Posture<T>& p) -> const T& { return p.theta; }, ro)
      .def_property_readonly("x", [](const Posture<T>& p) -> const T& { return p.x; }, ro)
      .def_property_readonly("y", [](const Posture<T>& p) -> const T& { return p.y; }, ro);
  py::class_<ReferenceSample<T>>(m, ("ReferenceSample" + suffix).c_str(),
                                 "The reference q_t (q), its derivatives (dq, ddq), v_t and omega_t.")
      .def_readonly("q", &ReferenceSample<T>::q)
      .def_readonly("dq", &ReferenceSample<T>::dq)
      .def_readonly("ddq", &ReferenceSample<T>::ddq)
      .def_property_readonly("v", [](const ReferenceSample<T>& r) -> const T& { return r.v; }, ro)
      .def_property_readonly("omega", [](const ReferenceSample<T>& r) -> const T& { return r.omega; }, ro);
  py::class_<TrackerInput<T>>(m, ("TrackerInput" + suffix).c_str(),
                              "What a law reads: ref (ReferenceSample), q (measured last-trailer posture), t, sigma.")
      .def_readonly("ref", &TrackerInput<T>::ref)
      .def_readonly("q", &TrackerInput<T>::q)
      .def_property_readonly("t", [](const TrackerInput<T>& i) -> const T& { return i.t; }, ro)
      .def_readonly("sigma", &TrackerInput<T>::sigma);
  py::class_<ContextView<T>>(m, ("TrackerContext" + suffix).c_str(),
                             "The law's memories (Atan2c) and continuous states, kept by the controller.")
      .def("atan2c", [](ContextView<T>& c, int slot, const T& y, const T& x, double anchor) {
             check(slot, c.memories, "Atan2c slot", "memory_size()");
             return c.ctx->atan2c(slot, y, x, anchor);
           }, py::arg("slot"), py::arg("y"), py::arg("x"), py::arg("anchor"),
           "Atan2c(y, x) of instance `slot`: the branch nearest its previous output (the first call: nearest anchor).")
      .def("state", [](const ContextView<T>& c, int i) {
             check(i, c.states, "state", "state_size()");
             return c.ctx->state(i);
           }, py::arg("i"), "Continuous state x_c[i].")
      .def("set_state_dot", [](ContextView<T>& c, int i, py::handle v) {
             check(i, c.states, "state", "state_size()");
             c.ctx->set_state_dot(i, scalar_as<T>(v, c.order));
           }, py::arg("i"), py::arg("value"), "Sets dx_c[i]/dt.")
      .def("signal", [](ContextView<T>& c, int i, py::handle v) {
             check(i, c.signals, "signal", "signal_names()");
             c.ctx->signal(i, scalar_as<T>(v, c.order));
           }, py::arg("i"), py::arg("value"),
           "Publishes signal i (signal_names()[i]): a column tracker.<name> of the time series (floats only).")
      .def("logging", [](const ContextView<T>& c) { return c.ctx->logging(); },
           "True when this evaluation's signals are logged (compute costly signals only then).");
}

}  // namespace

void bind_tracker(py::module_& m) {
  bind_scalar_types<double>(m, "");
  bind_scalar_types<Jet>(m, "Jet");
  py::class_<Tracker, PyTracker, std::shared_ptr<Tracker>>(m, "Tracker", R"(A last-trailer tracker (LTPT) written in Python.

Subclass it, call super().__init__(), and define
    law(self, inp, ctx) -> (omega, v)
written with ntrailer.math so it runs on floats and on Jets (inp.t, inp.q.theta, ... are then
Jets: the exact beta-dot estimator works). Optionally memory_size(self) (Atan2c instances used
through ctx.atan2c), state_size(self) with initial_state(self, inp) -> list and
ctx.state(i) / ctx.set_state_dot(i, v), signal_names(self) with ctx.signal(i, v) (columns
tracker.<name> of the time series), supports_jets(self).)")
      .def(py::init<>())
      .def("state_size", &Tracker::state_size, "Number of continuous states x_c (default 0).")
      .def("memory_size", &Tracker::memory_size, "Number of Atan2c memories (default 0).")
      .def("supports_jets", &Tracker::supports_jets, "False if the law cannot run on Jets (default True).")
      .def("signal_names", &Tracker::signal_names,
           "Names of the signals the law publishes with ctx.signal(i, value) (default none).");
}

}  // namespace ntrailer::python
