#include "command_line.hpp"

#include <iostream>

#include "ntrailer/error.hpp"

namespace po = boost::program_options;

namespace ntrailer {

std::optional<ConfigCommand> parse_config_command(const std::string& name, const std::string& about,
                                                  po::options_description d, const std::vector<std::string>& args) {
  ConfigCommand c;
  bool help = false;
  d.add_options()("help,h", po::bool_switch(&help), "show this help");
  d.add_options()("set,s", po::value(&c.sets)->composing(),
                  "override a config value: KEY.PATH=VALUE, VALUE in YAML (e.g. controller.gains=[50,20,5])");
  d.add_options()("plugin-path,p", po::value(&c.plugin_paths)->composing(),
                  "folder searched for plugins first (repeatable)");
  parse_with_positional(args, d, "config", c.config);
  if (help) {
    std::cout << "usage: ntrailer " << name << " CONFIG [options]\n\n";
    if (!about.empty()) std::cout << about << "\n\n";
    std::cout << d;
    return std::nullopt;
  }
  if (c.config.empty()) throw InputError("ntrailer " + name + ": missing CONFIG (see --help)");
  return c;
}

}  // namespace ntrailer
