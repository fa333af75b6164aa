// `ntrailer compare` and `ntrailer sweep`/`merge`: batch experiments built on run_batch().
#pragma once

#include <string>
#include <vector>

namespace ntrailer {

int cmd_compare(const std::vector<std::string>& args);
int cmd_sweep(const std::vector<std::string>& args);
int cmd_merge(const std::vector<std::string>& args);
/// Folder of tools/plot.py: <prefix>/share/ntrailer/tools when installed, else the source tree's.
std::string tools_dir();

}  // namespace ntrailer
