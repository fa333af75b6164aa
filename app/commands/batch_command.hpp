// What `sweep` and `compare` share: their batch options and their report and exit status.
#pragma once

#include <boost/program_options.hpp>
#include <filesystem>
#include <string>

#include "batch.hpp"

namespace ntrailer {

/// The default of --run-timeout [s]: far above any run of the project (the longest, N = 10 over
/// 200 s, takes a few seconds), low enough that a hanging plugin costs minutes, not a cluster job.
inline constexpr double kDefaultRunTimeout = 600;

/// Adds --jobs, --plugin-path and --run-timeout, stored into `o`.
void add_batch_options(boost::program_options::options_description& d, BatchOptions& o);

/// Prepares `o` for a batch into `out`: the scratch folder; checks --run-timeout.
void finish_batch_options(BatchOptions& o, const std::filesystem::path& out);

/// Prints "N runs: K kept, C changed and rerun, F new[, B not simulated]" and returns the exit
/// status of a batch command: 0 when every run was simulated (whatever its termination), 3 when
/// some run was not (invalid input, crashed, internal error).
int batch_exit(const BatchCount& n, ResultsDb& db, const std::string& where);

/// The exit status of a batch command with a run that was not simulated.
inline constexpr int kExitNotSimulated = 3;

}  // namespace ntrailer
