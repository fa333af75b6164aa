#include "batch_command.hpp"

#include <cmath>
#include <iostream>

#include "aggregate.hpp"
#include "ntrailer/error.hpp"

namespace po = boost::program_options;

namespace ntrailer {

void add_batch_options(po::options_description& d, BatchOptions& o) {
  o.run_timeout = kDefaultRunTimeout;
  d.add_options()("jobs,j", po::value(&o.jobs), "parallel runs (default: all cores)")(
      "plugin-path,p", po::value(&o.plugin_paths)->composing(), "plugin folder (repeatable)")(
      "run-timeout", po::value(&o.run_timeout),
      "wall-clock limit of each run in seconds (default 600; 0: none); a run over it ends with termination "
      "time_limit");
}

void finish_batch_options(BatchOptions& o, const std::filesystem::path& out) {
  if (!(o.run_timeout >= 0) || !std::isfinite(o.run_timeout))
    throw InputError("--run-timeout: expected a number of seconds >= 0");
  o.scratch = out / ".batch";
}

int batch_exit(const BatchCount& n, ResultsDb& db, const std::string& where) {
  const std::size_t bad = not_simulated(db);
  std::cerr << n.kept + n.changed + n.fresh << " runs: " << n.kept << " kept, " << n.changed << " changed and rerun, "
            << n.fresh << " new";
  if (bad) std::cerr << "; " << bad << " not simulated (invalid input or crash: exit " << kExitNotSimulated << ")";
  std::cerr << "; " << where << "\n";
  return bad ? kExitNotSimulated : 0;
}

}  // namespace ntrailer
