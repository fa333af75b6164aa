#include "block_queue.hpp"

namespace ntrailer {

bool BlockQueue::push(Block&& block) {
  std::unique_lock lock(m_);
  changed_.wait(lock, [&] { return stopped_ || queued_.size() < capacity_; });
  if (stopped_) return false;
  queued_.push_back(std::move(block));
  changed_.notify_all();
  return true;
}

std::optional<BlockQueue::Block> BlockQueue::pop() {
  std::unique_lock lock(m_);
  changed_.wait(lock, [&] { return stopped_ || closed_ || !queued_.empty(); });
  if (stopped_ || queued_.empty()) return std::nullopt;
  Block b = std::move(queued_.front());
  queued_.pop_front();
  changed_.notify_all();
  return b;
}

void BlockQueue::recycle(Block&& block) {
  block.clear();
  const std::lock_guard lock(m_);
  spares_.push_back(std::move(block));
}

BlockQueue::Block BlockQueue::spare() {
  const std::lock_guard lock(m_);
  if (spares_.empty()) return {};
  Block b = std::move(spares_.back());
  spares_.pop_back();
  return b;
}

void BlockQueue::drop_spares() {
  const std::lock_guard lock(m_);
  std::vector<Block>().swap(spares_);
}

void BlockQueue::close() {
  const std::lock_guard lock(m_);
  closed_ = true;
  changed_.notify_all();
}

void BlockQueue::stop() {
  const std::lock_guard lock(m_);
  stopped_ = true;
  changed_.notify_all();
}

}  // namespace ntrailer
