// The single-config commands of `ntrailer` (one file each): run/validate, schema, plugins.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ntrailer {

/// `ntrailer run CONFIG` / `ntrailer validate CONFIG` (run_command.cpp).
int cmd_config(const std::string& command, const std::vector<std::string>& args);
/// `ntrailer schema [--json | --markdown]` (schema_command.cpp).
int cmd_schema(const std::vector<std::string>& args);
/// `ntrailer plugins` (plugins_command.cpp).
int cmd_plugins(const std::vector<std::string>& args);
/// Command-line folder arguments as paths.
inline std::vector<std::filesystem::path> paths(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

}  // namespace ntrailer
