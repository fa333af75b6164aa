// The command line shared by the commands that take a CONFIG: CONFIG [--set K=V]... [--plugin-path D]...
// plus the command's own options, with --help.
#pragma once

#include <boost/program_options.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ntrailer {

struct ConfigCommand {
  std::vector<std::string> sets, plugin_paths;
  std::string config;
};

/// Parses `args` for `ntrailer NAME CONFIG [options]`; `own` holds the command's own options. Prints
/// the help (with `about` when not empty) and returns nullopt for --help; throws InputError when
/// CONFIG is missing.
std::optional<ConfigCommand> parse_config_command(const std::string& name, const std::string& about,
                                                  boost::program_options::options_description own,
                                                  const std::vector<std::string>& args);

}  // namespace ntrailer
