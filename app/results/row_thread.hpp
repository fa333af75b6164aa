// The rows of timeseries.csv formatted and written on a second thread (config key
// output.writer_thread): the simulation thread copies each logged sample into a block of rows
// (row_layout.hpp) and hands full blocks through a bounded queue (block_queue.hpp); the output
// thread computes each row's β_t (the flatness chain on Jets, with a RestingChain of its own: the
// reference is immutable and shared read-only, the chain's held values are the thread's), formats
// the row (write_timeseries_row) and writes it with the run's CsvWriter, which only it touches
// until close(). The loop waits only while the queue is full. Given the plant, the thread also
// measures the run's off-tracking (OffTracking of the rows with LogRecord::sampled: Plant::segments
// of their q and their v_0, the values and order of the loop's PathMetrics), off the loop's thread,
// and with a footprint the swept path (SweptPath of the same segments and the rows' q̄_t; the
// union's first level as its polygons come, the levels above and the width at the end, after the
// last row, while the loop's thread writes the rest of the summary).
//
// Errors: the first failed write (a full disk) or failed measurement (the swept path closes its
// pieces as the rows come, so an exception of its geometry, e.g. std::bad_alloc, is one) stops the
// thread; the simulation thread's next hand over, or close(), throws that same error ("cannot write FILE: REASON"), so the run ends with it
// as a synchronous run would, only a few blocks later; what was written stays in the file.
#pragma once

#include <atomic>
#include <exception>
#include <thread>

#include "block_queue.hpp"
#include "csv.hpp"
#include "ntrailer/off_tracking.hpp"
#include "ntrailer/resting_chain.hpp"
#include "ntrailer/swept_path.hpp"
#include "row_layout.hpp"

namespace ntrailer {

class RowThread {
 public:
  /// Starts the thread. `csv`, `ref` (and `off_tracking_of`) must outlive this object; `lengths`:
  /// L_1 … L_N of β_t's chain; `off_tracking_of`: the plant whose off-tracking the thread measures
  /// (none: not measured); `footprint`: its swept path's (none: not measured; needs the plant).
  RowThread(CsvWriter& csv, RowLayout layout, const Reference& ref, std::vector<double> lengths,
            std::size_t rows_per_block = 256, std::size_t queued_blocks = 8, const Plant* off_tracking_of = nullptr,
            const std::optional<Footprint>& footprint = std::nullopt);
  /// Abandons what is still queued and joins the thread (a run ended by an exception).
  ~RowThread();
  RowThread(const RowThread&) = delete;
  RowThread& operator=(const RowThread&) = delete;

  /// Copies r (its β_t left to the thread) into the current block; hands a full block over.
  /// Throws the thread's write error once it has failed.
  void record(const LogRecord& r);
  /// Hands the last block over and waits until every row is written; throws the thread's error.
  void close();
  /// After close(): the off-tracking of the rows (OffTracking::max; none when not measured).
  std::optional<double> off_tracking_max() const { return off_ ? off_->max() : off_max_; }
  /// After close(): swept_area and swept_width_max of the rows (none when not measured).
  std::optional<double> swept_area() const { return swept_result_.swept_area; }
  std::optional<double> swept_width_max() const { return swept_result_.swept_width_max; }

 private:
  void hand_over();
  void run();  // the output thread
  void write_block(std::vector<double>& block);

  CsvWriter& csv_;
  RowLayout layout_;
  RestingChain beta_t_;  // the output thread's own
  const Plant* plant_;
  std::optional<OffTracking> off_;  // the output thread's own
  std::optional<double> off_max_;   // off_'s max once the rows are in (off_ is then freed)
  std::optional<SweptPath> swept_;  // the output thread's own
  std::vector<Posture<double>> segments_;  // the sampled row's postures (Plant::segments), reused
  RunSummary swept_result_;         // its swept_area, swept_width_max: set by the thread at the end
  std::size_t block_size_;
  BlockQueue queue_;
  std::vector<double> block_;  // the simulation thread's block being filled
  std::exception_ptr error_;   // set by the thread before it stops the queue
  std::atomic<bool> abandoned_ = false;  // the destructor's: no swept path to finish
  std::thread thread_;         // last: started once everything it reads is constructed
};

}  // namespace ntrailer
