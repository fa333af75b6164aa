// ntrailer — command-line front end.
//   ntrailer run CONFIG [--set KEY.PATH=VALUE]... [--out DIR] [--plugin-path DIR]...
//   ntrailer validate CONFIG [--set ...] [--plugin-path DIR]...
//   ntrailer plugins [--plugin-path DIR]...
//   ntrailer compare CONFIG... [--variant "LABEL: KEY=VALUE; ..."]... [--out DIR] [--jobs J]
//   ntrailer sweep SWEEP.yaml [--out DIR] [--jobs J] [--shard I/N];  ntrailer merge OUT DIR...
//   ntrailer stability CONFIG [--set ...] [--frozen M];  ntrailer design CONFIG [--q Q] [--r R]
// Exit status: 0 when the command did its work (a run that ended early included), 2 for invalid
// input, 1 for an internal failure.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>

#include "compare.hpp"
#include "config.hpp"
#include "ntrailer/error.hpp"
#include "run_output.hpp"
#include "analysis.hpp"
#include "command_line.hpp"

namespace po = boost::program_options;
using namespace ntrailer;

namespace {

constexpr const char* kUsage =
    "ntrailer — tracking control of N-trailer vehicles (SCM cascade + pluggable last-trailer tracker)\n\n"
    "usage: ntrailer COMMAND [options]\n\n"
    "commands:\n"
    "  run CONFIG        simulate the closed loop described by CONFIG, write results to --out\n"
    "  validate CONFIG   check CONFIG (keys, types, ranges, plugins and their parameters) without running\n"
    "  plugins           list every plugin found: kind, name, version, file, parameters\n"
    "  compare CONFIG... run configs x variants in parallel, write a table and a plot of |e|\n"
    "  sweep SWEEP.yaml  run a grid/random sweep over a base config (resumable, shardable)\n"
    "  merge OUT DIR...  combine the outputs of sweep shards\n"
    "  stability CONFIG  local stability of the closed loop about its steady motion (eigenvalues)\n"
    "  design CONFIG     SCM gains and outer-loop coefficients realising an LQR design (straight line)\n\n"
    "'ntrailer COMMAND --help' shows the options of a command.\n";


std::vector<std::filesystem::path> paths(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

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

int cmd_config(const std::string& command, const std::vector<std::string>& args) {
  std::string out_dir;
  po::options_description d("options");
  if (command == "run") d.add_options()("out,o", po::value(&out_dir), "output folder (default results/<config name>)");
  const auto c = parse_config_command(command, "", d, args);
  if (!c) return 0;
  const Config cfg = load_config(c->config, c->sets, paths(c->plugin_paths));
  const RunSetup setup = instantiate(cfg);  // plugins constructed: combined checks happen here too
  if (command == "validate") {
    std::cout << to_yaml(cfg);
    std::cerr << c->config << ": valid (" << cfg.trailers() << " trailers, tracker " << cfg.tracker.plugin->descriptor->name
              << ")\n";
    return 0;
  }
  const std::filesystem::path out = out_dir.empty() ? std::filesystem::path("results") / cfg.name : std::filesystem::path(out_dir);
  const RunSummary s = run_to_folder(cfg, setup, out);
  std::cout << summary_json(s, cfg.name);
  std::cerr << "results in " << out.string() << "/\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "plugins") return cmd_plugins(args);
    if (command == "run" || command == "validate") return cmd_config(command, args);
    if (command == "compare") return cmd_compare(args);
    if (command == "sweep") return cmd_sweep(args);
    if (command == "merge") return cmd_merge(args);
    if (command == "stability") return cmd_stability(args);
    if (command == "design") return cmd_design(args);
    std::cerr << "error: unknown command '" << command << "'\n\n" << kUsage;
    return 2;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const po::error& e) {
    std::cerr << "error: " << e.what() << " (see 'ntrailer " << command << " --help')\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
}
