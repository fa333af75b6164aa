// Python values <-> YAML, through yaml-cpp: a config given as a dict becomes the YAML text the
// loader reads, a --set value given as a Python value becomes YAML flow text, and the resolved
// config comes back as a dict (scalars typed as the config loader reads them).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace ntrailer::python {

/// YAML text of a Python value (dict, list, tuple, str, bool, int, float, None, NumPy values,
/// os.PathLike); `flow`: on one line ({a: 1, b: [1, 2]}), else block style.
std::string yaml_text(pybind11::handle value, bool flow);

/// A YAML document as Python values: maps → dict, sequences → list, scalars → bool, int, float,
/// None or str (quoted scalars stay str).
pybind11::object python_value(const std::string& yaml_text);

}  // namespace ntrailer::python
