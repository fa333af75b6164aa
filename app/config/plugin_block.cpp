#include "plugin_block.hpp"

#include <stdexcept>

#include "ntrailer/error.hpp"
#include "ntrailer/shortest.hpp"

namespace ntrailer {
namespace {

/// A table parameter: a list of rows, each a list of reals (each read at its own position).
ParameterValue read_table(const YamlView& v, const ParameterSpec& spec) {
  if (!v.node().IsSequence()) v.fail("expected a list of rows, e.g. [[0, 0], [1, 2]] (" + spec.describe() + ")");
  std::vector<std::vector<double>> rows;
  for (std::size_t r = 0; r < v.size(); ++r) {
    const YamlView row = v.item(r);
    if (!row.node().IsSequence()) row.fail("expected a row [" + std::to_string(spec.columns) + " reals]");
    rows.emplace_back();
    for (std::size_t j = 0; j < row.size(); ++j) rows.back().push_back(row.item(j).real());
  }
  ParameterTable t;
  std::size_t bad = 0;
  if (const std::string why = table_from_rows(spec, rows, t, &bad); !why.empty())
    v.item(bad).fail(why + " (" + spec.describe() + ")");
  return t;
}

/// The given parameters of a plugin block, typed and checked by their declarations.
std::map<std::string, ParameterValue> read_params(const YamlView& params, const std::vector<ParameterSpec>& specs,
                                                  const PluginKindId& kind, const std::string& plugin) {
  if (!params.node().IsMap()) params.fail("expected a map of parameters");
  std::map<std::string, ParameterValue> given;
  for (const auto& [key, located] : params.entries()) {
    const ParameterSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == key) spec = &s;
    if (!spec) {
      std::string msg = "unknown parameter of " + std::string(to_string(kind)) + " '" + plugin + "'; declared:";
      for (const auto& s : specs) msg += " " + s.name;
      if (specs.empty()) msg += " (none)";
      located.fail(msg);
    }
    if (spec->type == ParameterType::Table) {
      given[key] = read_table(located, *spec);
      continue;
    }
    if (!located.node().IsScalar()) located.fail("a plugin parameter must be a scalar");
    try {
      given[key] = parse_parameter(*spec, located.node().Scalar(), located.node().Tag() == "!");
    } catch (const std::invalid_argument& e) {
      located.fail(e.what());
    }
  }
  return given;
}

}  // namespace

PluginChoice load_plugin(const YamlView& name, const PluginKindId& kind, PluginRegistry& reg) {
  PluginChoice c;
  try {
    c.plugin = reg.load(kind, name.text());
  } catch (const PluginError& e) {
    name.fail(e.what());
  }
  return c;
}

void read_plugin_params(const YamlView& params, PluginChoice& c, const PluginKindId& kind) {
  const auto& specs = c.plugin->descriptor->parameters;
  c.params = resolve_parameters(specs, read_params(params, specs, kind, c.plugin->descriptor->name), params.where());
  for (const auto& [key, located] : params.entries()) c.where[key] = located.where();
}

void check_plugin_version(const YamlView& ver, const PluginChoice& c) {  // a resolved config pins versions
  if (ver.text() != c.plugin->descriptor->version)
    ver.fail("this config was resolved with " + c.plugin->descriptor->name + " " + ver.text() + ", but " +
             c.plugin->file.string() + " is version " + c.plugin->descriptor->version);
}

PluginChoice read_plugin(const YamlView& v, const PluginKindId& kind, PluginRegistry& reg) {
  v.expect_map({"plugin", "params", "version"});
  PluginChoice c = load_plugin(v.at("plugin"), kind, reg);
  if (auto ver = v.maybe("version")) check_plugin_version(*ver, c);
  if (auto params = v.maybe("params")) read_plugin_params(*params, c, kind);
  else c.params = resolve_parameters(c.plugin->descriptor->parameters, {}, v.where());
  return c;
}

std::vector<PluginChoice> read_estimators(const YamlView& est, std::size_t N, PluginRegistry& reg) {
  if (est.node().IsMap()) return std::vector<PluginChoice>(N, read_plugin(est, kind_of<BetaDotEstimator>(), reg));  // one for all
  if (est.size() != N)
    est.fail("expected " + std::to_string(N) + " estimators (one per SCM module, module 1 first), got " +
             std::to_string(est.size()));
  std::vector<PluginChoice> v;
  for (std::size_t i = 0; i < N; ++i) v.push_back(read_plugin(est.item(i), kind_of<BetaDotEstimator>(), reg));
  return v;
}

void emit_params(YAML::Emitter& e, const ParameterValues& params) {
  e << YAML::BeginMap;
  for (const auto& [k, v] : params.all()) {
    e << YAML::Key << k << YAML::Value;
    std::visit([&](const auto& x) {
      using X = std::decay_t<decltype(x)>;
      if constexpr (std::is_same_v<X, double>) {
        e << shortest(x);
      } else if constexpr (std::is_same_v<X, ParameterTable>) {  // one flow row per line
        e << YAML::BeginSeq;
        for (std::size_t r = 0; r < x.rows(); ++r) {
          e << YAML::Flow << YAML::BeginSeq;
          for (std::size_t c = 0; c < x.columns; ++c) e << shortest(x(r, c));
          e << YAML::EndSeq;
        }
        e << YAML::EndSeq;
      } else {
        e << x;
      }
    }, v);
  }
  e << YAML::EndMap;
}

void emit_plugin(YAML::Emitter& e, const PluginChoice& p) {
  e << YAML::BeginMap << YAML::Key << "plugin" << YAML::Value << p.plugin->descriptor->name;
  e << YAML::Key << "params" << YAML::Value;
  emit_params(e, p.params);
  e << YAML::Key << "version" << YAML::Value << p.plugin->descriptor->version;
  e << YAML::EndMap << YAML::Comment(p.plugin->file.string());
}

}  // namespace ntrailer
