// The parts of the extension module, each binding one concept (module.cpp assembles them).
#pragma once

#include <pybind11/pybind11.h>

namespace ntrailer::python {

/// ntrailer.Jet (truncated Taylor series with arithmetic) and ntrailer.math (sin, cos, atan2, …
/// on float or Jet alike).
void bind_jet(pybind11::module_& m);
/// ntrailer.Tracker (subclass it in Python) and the inputs and context its law receives.
void bind_tracker(pybind11::module_& m);

}  // namespace ntrailer::python
