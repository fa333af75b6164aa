// ntrailer — command-line front end.
//   ntrailer run CONFIG [--set KEY.PATH=VALUE]... [--out DIR] [--plugin-path DIR]...
//   ntrailer validate CONFIG [--set ...] [--plugin-path DIR]...
//   ntrailer plugins [--plugin-path DIR]...;  ntrailer schema [--json | --markdown]
//   ntrailer compare CONFIG... [--variant "LABEL: KEY=VALUE; ..."]... [--out DIR] [--jobs J]
//   ntrailer sweep SWEEP.yaml [--out DIR] [--jobs J] [--shard I/N];  ntrailer merge OUT DIR...
//   ntrailer stability CONFIG [--set ...] [--frozen M];  ntrailer design CONFIG [--q Q] [--r R]
// Exit status (the usage text below, docs/configuration.md): 0 done, 2 invalid input, 1 internal error.
#include <boost/program_options.hpp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <malloc.h>

#include "analysis.hpp"
#include "commands.hpp"
#include "compare.hpp"
#include "ntrailer/error.hpp"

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
    "  schema            every config key: type, bounds, default, unit, meaning (--json, --markdown)\n"
    "  compare CONFIG... run configs x variants in parallel, write a table and a plot of |e|\n"
    "  sweep SWEEP.yaml  run a grid/random sweep over a base config (resumable, shardable)\n"
    "  merge OUT DIR...  combine the outputs of sweep shards\n"
    "  stability CONFIG  local stability of the closed loop about its steady motion (eigenvalues)\n"
    "  design CONFIG     SCM gains and outer-loop coefficients realising an LQR design (straight line)\n\n"
    "'ntrailer COMMAND --help' shows the options of a command.\n\n"
    "exit status:\n"
    "  0  the command did its work (a run that ended early included: its summary says why)\n"
    "  2  invalid input: the config, --set, the command line, a plugin missing or incompatible;\n"
    "     the message says FILE:LINE:COL: key.path: what is wrong\n"
    "  1  internal error (e.g. an output file that cannot be written)\n";
    // (the batch commands' status for "some runs not simulated" is listed here too)


}  // namespace

int main(int argc, char** argv) {
  // One malloc arena for every thread of `ntrailer` (the Python module and the tests keep glibc's
  // default): the writer thread's metrics (app/results/row_thread.hpp) then take memory the
  // simulation thread has freed instead of first touches of an arena of their own, ≈ 9 µs a page on
  // this machine (docs/performance.md, "Scenario metrics": the ninth session's fault cost, the
  // thirteenth session's arena). A user's own MALLOC_ARENA_MAX or GLIBC_TUNABLES setting is kept.
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (!std::getenv("MALLOC_ARENA_MAX") && !(tunables && std::strstr(tunables, "arena_max"))) mallopt(M_ARENA_MAX, 1);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "plugins") return cmd_plugins(args);
    if (command == "schema") return cmd_schema(args);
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
