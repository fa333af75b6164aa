// The files of one run in its output folder:
//   .lock            an advisory lock held while the run writes (a second run into DIR is refused)
//   config.yaml      the fully resolved config (written first)
//   timeseries.csv   one row per logged sample (written as timeseries.csv.partial, renamed at the end)
//   summary.json     the run's summary (written last, atomically; fields: summary_schema.hpp)
// An interrupted run therefore never leaves a timeseries.csv or summary.json that looks complete.
// The first failed write (e.g. a full disk) throws "cannot write FILE: REASON" and ends the run.
// The rows are formatted and written either in the simulation's thread or, with the writer thread
// (output.writer_thread, row_thread.hpp), on a second one: the same bytes either way.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "config.hpp"
#include "csv.hpp"
#include "row_thread.hpp"
#include "ntrailer/simulator.hpp"
#include "summary_schema.hpp"

namespace ntrailer {

/// The columns of timeseries.csv for N trailers, the command omega_0_cmd, v_0_cmd when `commanded`
/// (plant.actuator given), the reference clock tau, s when `clock` (plant.actuator.governor), then
/// the controller's signals (e.g. tracker.theta_a).
std::vector<std::string> timeseries_columns(int trailers, const std::vector<std::string>& signals = {},
                                            bool commanded = false, bool clock = false);
/// One row of timeseries.csv.
void write_timeseries_row(CsvWriter& csv, const LogRecord& r);

class RunOutput {
 public:
  /// `signals`: the controller's signal names, appended to timeseries.csv's columns; `commanded`:
  /// the rows carry the controller's command (LogRecord::commanded); `clock`: the reference clock.
  RunOutput(std::filesystem::path dir, int trailers, const std::string& resolved_config,
            const std::vector<std::string>& signals = {}, bool commanded = false, bool clock = false);
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  /// From now on the rows go to a writer thread, which computes their β_t from `ref`, the
  /// off-tracking of `plant` and, given a `footprint`, the swept path (the records then come from
  /// simulate(…, LogBetaT::BySink)); `ref` and `plant` must outlive finish().
  void write_on_thread(const Reference& ref, const Plant& plant, const std::optional<Footprint>& footprint = std::nullopt);
  /// Who computes the records' β_t: the loop, or the writer thread.
  LogBetaT beta_t() const { return rows_ ? LogBetaT::BySink : LogBetaT::InRecord; }

  void record(const LogRecord& r);
  /// Closes the time series and writes the summary: `s` with the writer thread's off_tracking_max,
  /// swept_area and swept_width_max (LogBetaT::BySink), which it returns.
  RunSummary finish(RunSummary s, const std::string& name);
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  FolderLock lock_;
  std::unique_ptr<CsvWriter> csv_;
  std::size_t signals_;
  bool commanded_, clock_;
  std::unique_ptr<RowThread> rows_;  // the writer thread (none: rows written in record())
};

/// Whether a run of `c` writes its rows on a second thread (output.writer_thread): `auto` in a
/// single run (`ntrailer run`, `single_run`) on a machine with two or more hardware threads.
bool writer_thread(const Config& c, bool single_run);

/// `ntrailer run`: simulates a resolved config and writes config.yaml, timeseries.csv and
/// summary.json into `out`; `threaded`: the rows on a writer thread (writer_thread()).
RunSummary run_to_folder(const Config& c, const RunSetup& setup, const std::filesystem::path& out,
                         bool threaded = false);

}  // namespace ntrailer
