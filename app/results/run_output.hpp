// The files of one run in its output folder:
//   config.yaml      the fully resolved config (written first)
//   timeseries.csv   one row per logged sample (written as timeseries.csv.partial, renamed at the end)
//   summary.json     the run's summary (written last, atomically)
// An interrupted run therefore never leaves a timeseries.csv or summary.json that looks complete.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "config.hpp"
#include "ntrailer/simulator.hpp"

namespace ntrailer {

/// Writes `text` to `file` atomically (temporary file, then rename).
void write_atomically(const std::filesystem::path& file, const std::string& text);

std::string summary_json(const RunSummary& s, const std::string& name);

class RunOutput {
 public:
  /// `signals`: the controller's signal names, appended to timeseries.csv's columns.
  RunOutput(std::filesystem::path dir, int trailers, const std::string& resolved_config,
            const std::vector<std::string>& signals = {});
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  void record(const LogRecord& r);
  /// Closes the time series and writes the summary.
  void finish(const RunSummary& s, const std::string& name);
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int N_;
  std::FILE* csv_ = nullptr;
};

/// `ntrailer run`: simulates a resolved config and writes config.yaml, timeseries.csv and
/// summary.json into `out`.
RunSummary run_to_folder(const Config& c, const RunSetup& setup, const std::filesystem::path& out);

}  // namespace ntrailer
