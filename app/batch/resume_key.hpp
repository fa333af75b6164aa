// The resume key of a batch run: a hash of everything its result depends on. A finished run is
// kept on a rerun only when its key is unchanged; otherwise it runs again.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "config.hpp"

namespace ntrailer {

struct BatchRun;
struct BatchOptions;

/// The canonical text of a config's tree (its overrides applied): every key, scalar and tag in
/// file order, without comments, styles or positions (so a reformatted or commented base keeps
/// its runs).
std::string tree_text(const YAML::Node& root);
/// Of a run whose config loaded: `tree` (tree_text of what its config was read from), the base
/// file's path and the plugin folders given (relative paths in the tree resolve against them),
/// each chosen plugin file's path, size and modification time, and the ntrailer binary's (so a
/// rebuilt plugin or ntrailer reruns the run: the defaults and the resolution are the binary's).
std::string resume_key(const Config& c, const std::string& tree, const BatchRun& r, const BatchOptions& o);
/// Of a run whose config was refused: the config file's bytes, the overrides, the plugin folders
/// and the ntrailer binary.
std::string refused_key(const BatchRun& r, const BatchOptions& o);

}  // namespace ntrailer
