// The extension module ntrailer._ntrailer. The Python package (python/ntrailer/__init__.py) is
// the documented interface; this file only converts between Python values and the adapter's.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "adapter.hpp"
#include "bindings.hpp"
#include "ntrailer/error.hpp"
#include "py_tracker.hpp"
#include "yaml_python.hpp"

namespace py = pybind11;
using namespace ntrailer::python;

namespace {

/// One NumPy array per column, owning the column's buffer (no copy).
py::dict column_arrays(Columns&& c) {
  py::dict d;
  for (std::size_t i = 0; i < c.names.size(); ++i) {
    auto* v = new std::vector<double>(std::move(c.values[i]));
    py::capsule owner(v, [](void* p) { delete static_cast<std::vector<double>*>(p); });
    d[py::str(c.names[i])] = py::array_t<double>(static_cast<py::ssize_t>(v->size()), v->data(), owner);
  }
  return d;
}

py::dict termination_dict(const TerminationInfo& t) {
  py::dict d;
  d["reason"] = t.reason;
  d["status"] = t.status;
  d["time"] = t.time;
  d["joint"] = t.joint;
  d["plugin"] = t.plugin;
  d["value"] = t.value;
  return d;
}

RunRequest request(const std::string& config, std::vector<std::string> sets, std::vector<std::string> plugin_paths,
                   std::optional<std::string> out) {
  RunRequest rq;
  rq.config = config;
  rq.sets = std::move(sets);
  for (auto& p : plugin_paths) rq.plugin_paths.emplace_back(p);
  if (out) rq.out = *out;
  return rq;
}

/// On the main thread (the one signals reach): a poll that turns Ctrl-C into KeyboardInterrupt
/// during a run. Other threads get none (they would wait for the GIL for nothing).
std::function<void()> interrupt_poll() {
  const py::module_ threading = py::module_::import("threading");
  if (!threading.attr("current_thread")().is(threading.attr("main_thread")())) return {};
  return [] {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
}

py::dict run_config(const std::string& config, std::vector<std::string> sets, std::vector<std::string> plugin_paths,
             std::optional<std::string> out, std::shared_ptr<ntrailer::Tracker> tracker, const std::string& label) {
  RunRequest rq = request(config, std::move(sets), std::move(plugin_paths), std::move(out));
  rq.tracker = tracker;
  rq.tracker_label = label;
  rq.poll = interrupt_poll();
  RunResult r;
  {
    py::gil_scoped_release simulating;  // Python threads run on meanwhile (a Python tracker re-acquires it)
    r = ntrailer::python::run(rq);
  }
  if (const auto* py_tracker = dynamic_cast<const PyTracker*>(tracker.get())) {
    if (py::object e = py_tracker->take_error(); !e.is_none()) {
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(e.ptr())), e.ptr());
      throw py::error_already_set();
    }
  }
  py::dict d;
  d["name"] = r.name;
  d["summary_json"] = r.summary_json;
  d["config_yaml"] = r.config_yaml;
  d["termination"] = termination_dict(r.termination);
  d["columns"] = column_arrays(std::move(r.columns));
  return d;
}

py::dict plugin_dict(const PluginInfo& p) {
  py::list params;
  for (const ParameterInfo& s : p.parameters) {
    py::dict d;
    d["name"] = s.name, d["type"] = s.type, d["default"] = s.default_text, d["min"] = s.min, d["max"] = s.max;
    d["min_exclusive"] = s.min_exclusive, d["max_exclusive"] = s.max_exclusive, d["choices"] = s.choices;
    d["description"] = s.description, d["unit"] = s.unit, d["describe"] = s.describe;
    params.append(d);
  }
  py::dict d;
  d["kind"] = p.kind, d["interface"] = p.interface, d["capabilities"] = p.capabilities, d["name"] = p.name, d["version"] = p.version, d["description"] = p.description;
  d["citation"] = p.citation, d["file"] = p.file, d["parameters"] = params;
  return d;
}

py::dict plugin_list(std::vector<std::string> plugin_paths) {
  std::vector<std::filesystem::path> paths(plugin_paths.begin(), plugin_paths.end());
  const PluginList l = ntrailer::python::plugins(paths);
  py::list items;
  for (const auto& p : l.plugins) items.append(plugin_dict(p));
  py::list problems;
  for (const auto& b : l.problems) problems.append(py::dict(py::arg("file") = b.file, py::arg("reason") = b.reason));
  py::dict d;
  d["search_path"] = l.search_path;
  d["plugins"] = items;
  d["problems"] = problems;
  return d;
}

/// ntrailer.InputError (python/ntrailer/errors.py) for the C++ InputError, parsed from its message.
void translate_input_error(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const ntrailer::InputError& e) {
    const py::object cls = py::module_::import("ntrailer.errors").attr("InputError");
    const py::object error = cls(e.what());
    PyErr_SetObject(cls.ptr(), error.ptr());
  }
}

}  // namespace

PYBIND11_MODULE(_ntrailer, m) {
  m.doc() = "The compiled part of the ntrailer package (use the package, see docs/python.md).";
  py::register_exception_translator(&translate_input_error);
  bind_jet(m);
  bind_tracker(m);
  m.def("run", &run_config, py::arg("config"), py::arg("sets"), py::arg("plugin_paths"), py::arg("out"), py::arg("tracker"),
        py::arg("tracker_label"), "Runs one config file (see ntrailer.run).");
  m.def("validate", [](const std::string& config, std::vector<std::string> sets, std::vector<std::string> plugin_paths) {
          const RunRequest rq = request(config, std::move(sets), std::move(plugin_paths), std::nullopt);
          py::gil_scoped_release released;
          return validate(rq);
        }, py::arg("config"), py::arg("sets"), py::arg("plugin_paths"), "The resolved config YAML (see ntrailer.validate).");
  m.def("plugins", &plugin_list, py::arg("plugin_paths"), "Every plugin found (see ntrailer.plugins).");
  m.def("schema_json", &schema_json, "The config schema as JSON text (see ntrailer.schema).");
  m.def("yaml_text", &yaml_text, py::arg("value"), py::arg("flow"), "YAML text of a Python value.");
  m.def("python_value", &python_value, py::arg("yaml_text"), "A YAML document as Python values.");
}
