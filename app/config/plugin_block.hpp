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
/// The pieces of read_plugin, for a block whose keys live beside others (controller.plugin,
/// controller.params, controller.version): the plugin named by `name` (parameters not yet
/// resolved); the given `params` resolved into c.params; a pinned `version` checked.
PluginChoice load_plugin(const YamlView& name, const PluginKindId& kind, PluginRegistry& reg);
void read_plugin_params(const YamlView& params, PluginChoice& c, const PluginKindId& kind);
void check_plugin_version(const YamlView& version, const PluginChoice& c);
void emit_params(YAML::Emitter& e, const ParameterValues& params);
std::vector<PluginChoice> read_estimators(const YamlView& v, std::size_t modules, PluginRegistry& reg);
/// The block as in a resolved config: every parameter, the version, the file in a comment.
void emit_plugin(YAML::Emitter& e, const PluginChoice& p);

}  // namespace ntrailer
