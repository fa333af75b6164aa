// ntrailer.Jet and ntrailer.math: one law written in Python runs on floats and on Jets.
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.hpp"
#include "ntrailer/atan2c.hpp"
#include "ntrailer/scalar.hpp"

namespace py = pybind11;

namespace ntrailer::python {
namespace {

std::vector<double> coefficients(const Jet& j) {
  std::vector<double> c(j.order() + 1);
  for (int k = 0; k <= j.order(); ++k) c[k] = j[k];
  return c;
}

std::string repr(const Jet& j) {
  std::ostringstream o;
  o.precision(17);
  o << "Jet([";
  for (int k = 0; k <= j.order(); ++k) o << (k ? ", " : "") << j[k];
  o << "])";
  return o.str();
}

Jet from_coefficients(const std::vector<double>& c) {
  if (c.empty()) throw py::value_error("a Jet needs at least one coefficient");
  Jet j(0.0, static_cast<int>(c.size()) - 1);
  for (std::size_t k = 0; k < c.size(); ++k) j[static_cast<int>(k)] = c[k];
  return j;
}

void bind_jet_class(py::module_& m) {
  py::class_<Jet>(m, "Jet", R"(Truncated Taylor series in time: x(t0 + s) = sum_k c_k s^k + O(s^(n+1)).

Jet(value, order) is a constant; Jet.variable(t0, order) is t0 + s; Jet.from_coefficients([c0, c1, ...]).
Arithmetic (+ - * /) with Jets and floats, comparisons read the constant term.)")
      .def(py::init<double, int>(), py::arg("value"), py::arg("order"), "A constant of the given order.")
      .def_static("variable", &Jet::variable, py::arg("value"), py::arg("order"),
                  "The independent variable value + s.")
      .def_static("from_coefficients", &from_coefficients, py::arg("coefficients"),
                  "The jet with coefficients c_0..c_n (order n).")
      .def_property_readonly("order", &Jet::order, "Order n (coefficients c_0..c_n).")
      .def_property_readonly("value", &Jet::value, "The constant term c_0.")
      .def_property_readonly("coefficients", &coefficients, "[c_0, ..., c_n] as a list.")
      .def("__getitem__", [](const Jet& j, int k) {
        if (k < 0 || k > j.order()) throw py::index_error("coefficient " + std::to_string(k) + " of a jet of order " + std::to_string(j.order()));
        return j[k];
      })
      .def("__len__", [](const Jet& j) { return j.order() + 1; })
      .def("derivative", &Jet::derivative, py::arg("k"), "d^k/ds^k at s = 0, i.e. k! c_k.")
      .def("differentiated", &Jet::differentiated, "The jet of dx/ds (one order less).")
      .def("integrated", &Jet::integrated, py::arg("x0"), "The jet of the integral with constant term x0.")
      .def("truncated", &Jet::truncated, py::arg("order"), "The series truncated (or zero-extended).")
      .def("__repr__", &repr)
      .def(py::self + py::self).def(py::self - py::self).def(py::self * py::self).def(py::self / py::self)
      .def(py::self + double()).def(double() + py::self).def(py::self - double()).def(double() - py::self)
      .def(py::self * double()).def(double() * py::self).def(py::self / double()).def(double() / py::self)
      .def(-py::self)
      .def("__pos__", [](const Jet& j) { return j; })
      .def(py::self < py::self).def(py::self > py::self)
      .def(py::self < double()).def(py::self > double()).def(py::self <= double()).def(py::self >= double())
      .def(double() < py::self).def(double() > py::self);
}

// Every function has its Jet overload first: a float never converts to a Jet, and a Jet never
// to a float, so the call dispatches on the argument's type.
template <class F>
void both(py::module_& math, const char* name, F&& on_jet, double (*on_double)(double), const char* doc) {
  math.def(name, on_jet, py::arg("x"), doc);
  math.def(name, on_double, py::arg("x"), doc);
}

void bind_math(py::module_& m) {
  py::module_ math = m.def_submodule("math", R"(sin, cos, atan2, ... on float or Jet alike (dispatch on the type),
so that a tracker law written once runs on floats and on Jets (exact derivatives).)");
  both(math, "sin", [](const Jet& x) { return sin(x); }, [](double x) { return std::sin(x); }, "sin x");
  both(math, "cos", [](const Jet& x) { return cos(x); }, [](double x) { return std::cos(x); }, "cos x");
  both(math, "exp", [](const Jet& x) { return exp(x); }, [](double x) { return std::exp(x); }, "exp x");
  both(math, "sqrt", [](const Jet& x) { return sqrt(x); }, [](double x) { return std::sqrt(x); }, "sqrt x");
  both(math, "abs", [](const Jet& x) { return abs(x); }, [](double x) { return std::abs(x); },
       "|x| (on a Jet: the sign of the constant term)");
  both(math, "sinc", [](const Jet& x) { return sinc(x); }, [](double x) { return sinc(x); },
       "sin x / x, smooth at 0");
  both(math, "value", [](const Jet& x) { return x.value(); }, [](double x) { return x; },
       "The float value (a Jet's constant term).");
  math.def("sin_cos", [](const Jet& x) { auto r = sin_cos(x); return py::make_tuple(r.sin, r.cos); }, py::arg("x"),
           "(sin x, cos x), one series recurrence for a Jet");
  math.def("sin_cos", [](double x) { return py::make_tuple(std::sin(x), std::cos(x)); }, py::arg("x"),
           "(sin x, cos x), one series recurrence for a Jet");
  math.def("atan2", [](const Jet& y, const Jet& x) { return atan2(y, x); }, py::arg("y"), py::arg("x"), "atan2(y, x)");
  math.def("atan2", [](double y, double x) { return std::atan2(y, x); }, py::arg("y"), py::arg("x"), "atan2(y, x)");
  math.def("constant_like", [](const Jet& like, double c) { return constant_like(like, c); }, py::arg("like"),
           py::arg("c"), "The constant c of the same type (and Jet order) as `like`.");
  math.def("constant_like", [](double, double c) { return c; }, py::arg("like"), py::arg("c"),
           "The constant c of the same type (and Jet order) as `like`.");
  math.def("sgn", [](double x) { return sgn(x); }, py::arg("x"), "sgn with sgn(0) = +1 (the paper's sigma).");
  math.def("wrap_angle", &wrap_angle, py::arg("a"), "The angle wrapped to (-pi, pi].");
}

}  // namespace

void bind_jet(py::module_& m) {
  bind_jet_class(m);
  bind_math(m);
}

}  // namespace ntrailer::python
