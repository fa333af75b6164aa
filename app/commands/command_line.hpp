// The command line shared by the commands that take a CONFIG: CONFIG [--set K=V]... [--plugin-path D]...
// plus the command's own options, with --help.
#pragma once

#include <boost/program_options.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace ntrailer {

/// Parses `args` into the `visible` options plus positional arguments named `name` stored in
/// `target` (a string: one; a vector: any number).
template <class T>
void parse_with_positional(const std::vector<std::string>& args, const boost::program_options::options_description& visible,
                           const char* name, T& target) {
  namespace po = boost::program_options;
  constexpr bool many = !std::is_same_v<T, std::string>;
  po::options_description hidden;
  if constexpr (many) hidden.add_options()(name, po::value(&target)->composing());
  else hidden.add_options()(name, po::value(&target));
  po::options_description all;
  all.add(visible).add(hidden);
  po::positional_options_description pos;
  pos.add(name, many ? -1 : 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
  po::notify(vm);
}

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
