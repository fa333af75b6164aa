// `ntrailer plugins`: every plugin found on the search path (kind, name, version, interface, file,
// capabilities, parameters), then every file or folder that could not be loaded, with the reason.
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
  const PluginDiscovery found = reg.discover();
  for (const auto& p : found.plugins) {
    const PluginDescriptor& d = *p->descriptor;
    std::cout << "\n" << d.kind << " " << d.name << " " << d.version << "\n  " << d.description
              << "\n  interface: " << d.interface << "\n  file: " << p->file.string() << "\n  source: " << d.citation;
    if (!d.capabilities.empty()) {
      std::cout << "\n  capabilities:";
      for (const auto& cap : d.capabilities) std::cout << " " << cap.interface;
    }
    std::cout << "\n  parameters:";
    if (d.parameters.empty()) std::cout << " none";
    std::cout << "\n";
    for (const auto& s : d.parameters) std::cout << "    " << s.describe() << "\n";
  }
  // One bad file does not hide the others: each is listed with the reason it was not loaded.
  if (!found.problems.empty()) std::cout << "\nnot loaded:\n";
  for (const auto& bad : found.problems) std::cout << "  " << bad.file.string() << ": " << bad.reason << "\n";
  return 0;
}

}  // namespace ntrailer
