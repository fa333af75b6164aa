// The structural keys of a config that name plugins: a plugin block {plugin, params, version} and
// the estimators (one block per SCM module, module 1 first, or one block for all). Parameters are
// typed and checked by their declaration with parse_parameter (ntrailer/parameters.hpp), the one
// parser of plugin parameters, located at their key.
#pragma once

#include <yaml-cpp/yaml.h>

#include "config.hpp"
#include "yaml_view.hpp"

namespace ntrailer {

PluginChoice read_plugin(const YamlView& v, const PluginKindId& kind, PluginRegistry& reg);
std::vector<PluginChoice> read_estimators(const YamlView& v, std::size_t modules, PluginRegistry& reg);
/// The block as in a resolved config: every parameter, the version, the file in a comment.
void emit_plugin(YAML::Emitter& e, const PluginChoice& p);

}  // namespace ntrailer
