// `ntrailer plugins`: every plugin found on the search path, with its parameters.
#include <boost/program_options.hpp>
#include <iostream>

#include "commands.hpp"
#include "ntrailer/plugin_registry.hpp"

namespace po = boost::program_options;

namespace ntrailer {

int cmd_plugins(const std::vector<std::string>& args) {
  struct {
    std::vector<std::string> plugin_paths;
    bool help = false;
  } c;
  po::options_description d("options");
  d.add_options()("help,h", po::bool_switch(&c.help), "show this help");
  d.add_options()("plugin-path,p", po::value(&c.plugin_paths)->composing(),
                  "folder searched for plugins first (repeatable)");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(d).run(), vm);
  po::notify(vm);
  if (c.help) {
    std::cout << "usage: ntrailer plugins [options]\n\n" << d;
    return 0;
  }
  PluginRegistry reg(paths(c.plugin_paths));
  std::cout << "search path:\n";
  for (const auto& p : reg.search_path()) std::cout << "  " << p.string() << "\n";
  for (const auto& p : reg.discover()) {
    const PluginDescriptor& d = *p->descriptor;
    std::cout << "\n" << to_string(d.kind) << " " << d.name << " " << d.version << "\n  " << d.description
              << "\n  file: " << p->file.string() << "\n  source: " << d.citation << "\n  parameters:";
    if (d.parameters.empty()) std::cout << " none";
    std::cout << "\n";
    for (const auto& s : d.parameters) std::cout << "    " << s.describe() << "\n";
  }
  return 0;
}

}  // namespace ntrailer
