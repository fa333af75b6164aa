// The only door from the Python module into ntrailer's application layer (config, results,
// plugins): everything the bindings need, in plain types (strings, numbers, vectors), so that a
// change of the C++ API is absorbed here and in columns.cpp, never in the binding code.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "columns.hpp"
#include "ntrailer/tracker.hpp"

namespace ntrailer::python {

struct RunRequest {
  std::filesystem::path config;                      // a YAML file
  std::vector<std::string> sets;                     // KEY.PATH=VALUE, as `--set`
  std::vector<std::filesystem::path> plugin_paths;   // as `--plugin-path`
  std::optional<std::filesystem::path> out;          // none: nothing written, results in memory
  std::shared_ptr<const Tracker> tracker;            // replaces the config's tracker law if set
  std::string tracker_label;                         // what the resolved config says about it
  std::function<void()> poll;                        // called every few hundred logged samples; may throw to stop
};

/// How a run ended (the summary's termination, as plain values).
struct TerminationInfo {
  std::string reason;  // ok, jack_knife, divergence, non_finite, plugin_error, time_limit
  std::string status;  // the human-readable line
  std::optional<double> time, value;
  std::optional<int> joint;
  std::optional<std::string> plugin;
};

struct RunResult {
  std::string name;
  std::string summary_json;  // the text of summary.json
  std::string config_yaml;   // the text of config.yaml (fully resolved)
  TerminationInfo termination;
  Columns columns;           // the time series, one vector per column
};

/// Loads, validates, instantiates and simulates one config. Throws InputError on bad input.
RunResult run(const RunRequest& request);

/// Loads and validates a config without running it; returns the resolved YAML text.
std::string validate(const RunRequest& request);

struct ParameterInfo {
  std::string name, type, description, unit, describe;
  std::optional<std::string> default_text;  // as YAML text
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;
};

struct PluginInfo {
  std::string kind, interface, name, version, description, citation, file;
  std::vector<ParameterInfo> parameters;
  std::vector<std::string> capabilities;  // interfaces of the optional capabilities
};

struct PluginProblemInfo {
  std::string file, reason;  // a file on the search path that is not a usable plugin
};

struct PluginList {
  std::vector<std::string> search_path;
  std::vector<PluginInfo> plugins;
  std::vector<PluginProblemInfo> problems;
};

/// The config schema (every key: path, kind, type, default, bounds, unit, doc) as JSON text, as
/// `ntrailer schema --json` prints it.
std::string schema_json();

/// Every plugin found on the search path (extra folders first), as `ntrailer plugins` lists them.
PluginList plugins(const std::vector<std::filesystem::path>& plugin_paths);

}  // namespace ntrailer::python
