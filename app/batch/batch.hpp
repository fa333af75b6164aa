// Many runs in parallel in forked worker processes (one per job, plugins kept loaded): a run that
// crashes its worker (even a plugin that segfaults) is recorded with its reason, the worker is
// replaced and the batch goes on; a run that rejects its input is recorded too; a run that exceeds
// the per-run wall-clock limit is killed and recorded with termination time_limit.
// Results go into the batch's database (results_db.hpp) as they arrive, one row per run keyed by
// the run id, with the run's resume key (resume_key.hpp): rerunning a batch keeps every finished
// run whose key is unchanged and reruns the others, so an interrupted batch — even by kill -9 —
// resumes without losing or duplicating a row.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "results_db.hpp"
#include "shared_path.hpp"

namespace ntrailer {

struct BatchRun {
  std::string id;
  SharedPath config;              // the config file (shared by the runs that name the same one)
  std::vector<std::string> sets;  // KEY.PATH=VALUE overrides
  std::filesystem::path out;      // the run's folder (used only with BatchOptions::keep_runs; a sweep plans it only then)
  std::vector<Cell> columns;      // the values of the batch's own columns (batch_columns)
};

struct BatchOptions {
  int jobs = 0;                                   // 0: all cores
  std::vector<std::string> plugin_paths;          // passed on to every run
  bool progress = true;
  std::string label = "runs";
  bool keep_runs = false;         // write each run's folder (config.yaml, timeseries.csv, summary.json, stderr.log)
  double run_timeout = 0;         // wall-clock seconds per run (0: none); the worker is killed after it
  std::filesystem::path scratch;  // a folder for the workers' stderr (removed at the end)
  std::filesystem::path csv;      // when set: runs.csv exported from the database every few seconds and at the end
  /// Runs per simulation in SIMD lanes (1: none; kLaneWidth: lane_groups.hpp) and the keys each
  /// lane has of its own (overrides under them do not change a run's shape).
  int lanes = 1;
  std::vector<std::string> lane_keys = {"plant.initial", "noise.seed"};
};

/// What a batch did: runs kept from earlier (same resume key), rerun because their key changed,
/// run for the first time.
struct BatchCount {
  std::size_t kept = 0, changed = 0, fresh = 0;
};

/// The columns of a batch's database: its own, then the schema's, then the resume key.
std::vector<Column> batch_columns(std::vector<Column> own);

/// Runs every run of `runs` (ids unique) whose row in `db` is missing or has another resume key;
/// rows of ids not in `runs` are deleted. Returns the counts.
BatchCount run_batch(const std::vector<BatchRun>& runs, const BatchOptions& options, ResultsDb& db);

/// The termination of a run that ended in the given way, as a failure row's summary object.
nlohmann::ordered_json failure_object(const std::string& status, const char* termination);

}  // namespace ntrailer
