// Many runs in parallel in forked worker processes (one per job, plugins kept loaded): a run that
// crashes its worker (even a plugin that segfaults) is recorded with its reason, the worker is
// replaced and the batch goes on; a run that rejects its input is recorded too.
// A run is finished when its folder holds summary.json (written atomically by the run) or
// failure.json (written atomically here): rerunning a batch skips finished runs, so an
// interrupted batch — even by kill -9 — resumes without losing or duplicating a row.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "ntrailer/shortest.hpp"

namespace ntrailer {

struct BatchRun {
  std::string id;
  std::filesystem::path config;
  std::vector<std::string> sets;  // KEY.PATH=VALUE overrides
  std::filesystem::path out;      // the run's folder
};

/// The flat fields of a run's summary.json (or failure.json), values as JSON text.
using SummaryFields = std::map<std::string, std::string>;

/// The text of DIR/summary.json, else of DIR/failure.json; empty if the run has not finished.
std::string result_text(const std::filesystem::path& dir);
/// Calls f(key, value) for each field of a result file's text, in order (values as JSON text).
void for_each_field(std::string_view text, const std::function<void(std::string_view, std::string_view)>& f);
/// Reads DIR/summary.json or DIR/failure.json; empty if the run has not finished.
SummaryFields read_result(const std::filesystem::path& dir);
/// A JSON string value without its quotes and escapes.
std::string json_text(std::string_view raw);

struct BatchOptions {
  int jobs = 0;                                   // 0: all cores
  std::vector<std::string> plugin_paths;          // passed on to every run
  bool progress = true;
  std::string label = "runs";
  bool rerun_changed = false;                     // rerun a finished run whose request changed (else refuse)
};

/// Runs every unfinished run; returns the number run now (finished ones are skipped). `results`,
/// if given, receives the text of every run's result file (as result_text reads it), in order:
/// the workers send it back, so the caller need not read a thousand files again.
std::size_t run_batch(const std::vector<BatchRun>& runs, const BatchOptions& options,
                      std::vector<std::string>* results = nullptr);


/// Status class for aggregation: "ok", "jack-knife", "diverged", "non-finite", "plugin error",
/// "crashed", "invalid input", "error".
std::string status_class(const std::string& status);

/// q-quantile (0..1) of sorted values, linear interpolation.
double quantile(const std::vector<double>& sorted, double q);

}  // namespace ntrailer
