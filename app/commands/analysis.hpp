// Linear analysis and design commands: `ntrailer stability` (linearization.hpp) and
// `ntrailer design` (gain_design.hpp).
#pragma once

#include <string>
#include <vector>

namespace ntrailer {

int cmd_stability(const std::vector<std::string>& args);
int cmd_design(const std::vector<std::string>& args);

}  // namespace ntrailer
