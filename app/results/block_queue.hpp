// A bounded queue of blocks (vectors of doubles) from one producer, the simulation thread, to one
// consumer, the output thread (row_thread.hpp). The producer waits only while `capacity` blocks are
// queued; either side can end the exchange: the producer closes (no more blocks), the consumer
// stops (it takes no more, e.g. after a failed write), which wakes a producer waiting on a full
// queue. Used blocks come back through recycle() so that a run allocates about capacity + 2 blocks.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <vector>

namespace ntrailer {

class BlockQueue {
 public:
  using Block = std::vector<double>;
  explicit BlockQueue(std::size_t capacity) : capacity_(capacity) {}

  /// Hands `block` over, waiting while the queue is full; false (nothing handed) once stopped.
  bool push(Block&& block);
  /// The next block, waiting for one; none once closed and drained, or stopped.
  std::optional<Block> pop();
  /// A used block back, for spare().
  void recycle(Block&& block);
  /// An emptied used block (its storage kept), or a new one.
  Block spare();
  void close();  // the producer: no more blocks
  /// The used blocks freed: once the queue is closed and drained nothing asks for a spare again, and
  /// their memory serves what the consumer allocates next (with the process's one malloc arena).
  void drop_spares();
  void stop();   // the consumer: takes no more

 private:
  std::size_t capacity_;
  std::mutex m_;
  std::condition_variable changed_;
  std::deque<Block> queued_;
  std::vector<Block> spares_;
  bool closed_ = false, stopped_ = false;
};

}  // namespace ntrailer
