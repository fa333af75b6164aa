// `ntrailer run` and `ntrailer validate`: one config, simulated into a folder or only checked.
#include <boost/program_options.hpp>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "config.hpp"
#include "run_output.hpp"

namespace po = boost::program_options;

namespace ntrailer {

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
  const RunSummary s = run_to_folder(cfg, setup, out, writer_thread(cfg, true));
  std::cout << summary_json(s, cfg.name);
  std::cerr << "results in " << out.string() << "/\n";
  return 0;
}

}  // namespace ntrailer
