#include "yaml_python.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace py = pybind11;

namespace ntrailer::python {
namespace {

YAML::Node node_of(py::handle v) {
  if (v.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(v)) return YAML::Node(py::str(v).cast<std::string>());
  if (py::isinstance<py::float_>(v)) {
    const double x = v.cast<double>();
    if (std::isnan(x)) return YAML::Node(".nan");
    if (std::isinf(x)) return YAML::Node(x > 0 ? ".inf" : "-.inf");
    return YAML::Node(py::repr(v).cast<std::string>());  // the shortest text that reads back as x
  }
  if (py::isinstance<py::str>(v)) return YAML::Node(v.cast<std::string>());
  if (py::hasattr(v, "__fspath__")) return YAML::Node(py::str(v.attr("__fspath__")()).cast<std::string>());
  if (py::hasattr(v, "tolist")) return node_of(v.attr("tolist")());  // NumPy scalars and arrays
  if (py::isinstance<py::dict>(v)) {
    YAML::Node m(YAML::NodeType::Map);
    for (auto [key, item] : v.cast<py::dict>()) m[py::str(key).cast<std::string>()] = node_of(item);
    return m;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    YAML::Node s(YAML::NodeType::Sequence);
    for (py::handle item : v) s.push_back(node_of(item));
    return s;
  }
  throw py::type_error("cannot write a " + py::str(v.get_type().attr("__name__")).cast<std::string>() +
                       " as YAML (give dict, list, str, bool, int or float)");
}

void flow_everywhere(YAML::Node n) {
  if (n.IsMap() || n.IsSequence()) n.SetStyle(YAML::EmitterStyle::Flow);
}

template <class T>
bool parse_all(const std::string& s, T& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

py::object scalar_of(const YAML::Node& n) {
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return py::str(s);  // quoted: a string
  if (s == "true" || s == "false") return py::bool_(s == "true");
  if (s.empty() || s == "~" || s == "null") return py::none();
  if (long long i = 0; parse_all(s, i)) return py::int_(i);
  if (double d = 0; parse_all(s, d)) return py::float_(d);
  if (s == ".inf" || s == "-.inf" || s == ".nan") return py::float_(s == ".nan" ? NAN : s == ".inf" ? INFINITY : -INFINITY);
  return py::str(s);
}

py::object value_of(const YAML::Node& n) {
  if (n.IsMap()) {
    py::dict d;
    for (auto it = n.begin(); it != n.end(); ++it) d[py::str(it->first.Scalar())] = value_of(it->second);
    return d;
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& item : n) l.append(value_of(item));
    return l;
  }
  if (n.IsScalar()) return scalar_of(n);
  return py::none();
}

}  // namespace

std::string yaml_text(py::handle value, bool flow) {
  YAML::Node n = node_of(value);
  if (flow) flow_everywhere(n);
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

py::object python_value(const std::string& text) {
  try {
    return value_of(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("not valid YAML: " + e.msg);
  }
}

}  // namespace ntrailer::python
