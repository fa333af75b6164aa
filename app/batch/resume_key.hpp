// The resume key of a batch run: a hash of everything its result depends on. A finished run is
// kept on a rerun only when its key is unchanged; otherwise it runs again.
#pragma once

#include <string>

#include "config.hpp"

namespace ntrailer {

struct BatchRun;
struct BatchOptions;

/// Of a run whose config loaded: the resolved config's text (to_yaml: every default, the plugin
/// versions and files), each chosen plugin file's size and modification time, and the ntrailer
/// binary's (so a rebuilt plugin or ntrailer reruns the run).
std::string resume_key(const Config& c);
/// Of a run whose config was refused: the config file's bytes, the overrides, the plugin folders
/// and the ntrailer binary.
std::string refused_key(const BatchRun& r, const BatchOptions& o);

}  // namespace ntrailer
