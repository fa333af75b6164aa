// What makes a shared library an ntrailer plugin: two exported entries found by Boost.DLL alias,
//  - ntrailer_plugin_abi:        PluginAbi() — the version handshake, read before anything else;
//  - ntrailer_plugin_descriptor: const PluginDescriptor&() — self-description and factory.
// Both are placed in the "ntrailer" section so a library can be recognised without loading it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ntrailer/estimator.hpp"
#include "ntrailer/parameters.hpp"
#include "ntrailer/tracker.hpp"

namespace ntrailer {

/// Bumped whenever Tracker, BetaDotEstimator, their inputs or PluginDescriptor change layout.
inline constexpr std::uint32_t kPluginApiVersion = 2;  // 2: EstimatorOutput, signals

enum class PluginKind : int { Tracker = 1, Estimator = 2 };
const char* to_string(PluginKind k);

struct PluginAbi {
  std::uint32_t api_version;
  std::uint32_t descriptor_size;
  std::uint32_t descriptor_align;
  std::uint32_t jet_max_order;  // Jet::kMaxOrder: the Jet layout crosses the boundary
};

struct PluginDescriptor {
  PluginKind kind = PluginKind::Tracker;
  std::string name;         // as written in YAML: tracker: {plugin: vfo}
  std::string version;      // the plugin's own version
  std::string description;  // one line
  std::string citation;     // where the law comes from
  std::vector<ParameterSpec> parameters;
  std::function<std::unique_ptr<Tracker>(const ParameterValues&)> make_tracker;
  std::function<std::unique_ptr<BetaDotEstimator>(const ParameterValues&)> make_estimator;
};

/// The handshake values of the code being compiled (core and plugin compare theirs).
constexpr PluginAbi current_abi() {
  return {kPluginApiVersion, static_cast<std::uint32_t>(sizeof(PluginDescriptor)),
          static_cast<std::uint32_t>(alignof(PluginDescriptor)), static_cast<std::uint32_t>(Jet::kMaxOrder)};
}

/// File name of a plugin library: libntrailer_<kind>_<name>.so
std::string plugin_file_name(PluginKind kind, const std::string& name);

}  // namespace ntrailer
