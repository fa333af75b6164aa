#include "row_thread.hpp"

#include <algorithm>

#include "run_output.hpp"

namespace ntrailer {

RowThread::RowThread(CsvWriter& csv, RowLayout layout, const Reference& ref, std::vector<double> lengths,
                     std::size_t rows_per_block, std::size_t queued_blocks, const Plant* off_tracking_of,
                     const std::optional<Footprint>& footprint)
    : csv_(csv),
      layout_(layout),
      beta_t_(ref, std::move(lengths)),
      plant_(off_tracking_of),
      off_(plant_ ? std::optional<OffTracking>(std::in_place, *plant_) : std::nullopt),
      swept_(plant_ && footprint ? std::optional<SweptPath>(std::in_place, *plant_, *footprint) : std::nullopt),
      block_size_(std::max<std::size_t>(rows_per_block, 1) * layout.width()),
      queue_(std::max<std::size_t>(queued_blocks, 1)),
      thread_([this] { run(); }) {
  block_.reserve(block_size_);
}

RowThread::~RowThread() {
  if (!thread_.joinable()) return;
  abandoned_ = true;  // before stop(): the thread sees it once pop() returns none
  queue_.stop();
  thread_.join();
}

void RowThread::record(const LogRecord& r) {
  layout_.append(r, block_);
  if (block_.size() >= block_size_) hand_over();
}

void RowThread::hand_over() {
  if (!queue_.push(std::move(block_))) std::rethrow_exception(error_);  // stopped: the thread failed
  block_ = queue_.spare();
  block_.reserve(block_size_);
}

void RowThread::close() {
  if (!block_.empty()) hand_over();
  std::vector<double>().swap(block_);  // hand_over() took a spare: freed with the others (drop_spares)
  queue_.close();
  thread_.join();
  if (error_) std::rethrow_exception(error_);
}

void RowThread::run() {
  while (std::optional<std::vector<double>> block = queue_.pop()) {
    try {
      write_block(*block);
    } catch (...) {
      error_ = std::current_exception();
      queue_.stop();
      return;
    }
    queue_.recycle(std::move(*block));
  }
  queue_.drop_spares();  // every row is in: the blocks' memory, and the traced paths' below, serve the union
  if (off_) off_max_ = off_->max(), off_.reset();
  if (!swept_ || abandoned_) return;
  try {
    swept_->finish(swept_result_);  // the queue closed: every row is in
  } catch (...) {
    error_ = std::current_exception();
  }
}

void RowThread::write_block(std::vector<double>& block) {
  const std::size_t w = layout_.width();
  for (std::size_t at = 0; at + w <= block.size(); at += w) {
    const std::span<double> row(block.data() + at, w);
    const std::vector<double>& beta = beta_t_.beta(RowLayout::tau(row));  // τ_k, in the order of the run
    std::copy(beta.begin(), beta.end(), layout_.beta_t(row).begin());
    const LogRecord r = layout_.view(row);
    write_timeseries_row(csv_, r);
    if (!plant_ || !r.sampled) continue;
    plant_->segments(r.q, segments_);  // reused: no allocation per row
    if (off_) off_->add(segments_, r.v0);
    if (swept_) swept_->add(segments_, r.ref);
  }
}

}  // namespace ntrailer
