// The time of every controller step of a run (LoopState::step_ticks), summarised in seconds by
// result() as summary.json's controller_step_median_s and controller_step_max_s. Kept as a count
// per tick value below kBins ticks (a few µs: every step of the cascade, ~0.4 µs on Sim1) and a
// list of the longer ones (a preempted step, an NMPC's): 64 kB however long the run, no sort at
// the end (60,000 step times of a 60-s run were 480 kB and an nth_element of 0.5 ms). The median
// and the maximum are those of ComputeTime::of over every step's seconds, to the bit: ticks → s is
// one multiplication, monotone, so the tick of rank n/2 times s per tick is the seconds' median.
#pragma once

#include <cstdint>
#include <vector>

#include "ntrailer/compute_time.hpp"
#include "ntrailer/loop_state.hpp"
#include "ntrailer/sampled_loop.hpp"
#include "ntrailer/step_clock.hpp"

namespace ntrailer {

class StepTimes final : public LoopObserver {
 public:
  static constexpr std::uint64_t kBins = 16384;  // ticks counted per value: [0, kBins)
  /// `expected_steps` ≤ 0: no counts allocated (lanes time their steps themselves); every step is
  /// then kept in the list.
  explicit StepTimes(long expected_steps) : counts_(expected_steps > 0 ? kBins : 0) {}
  LoopHooks hooks() const override { return {.sample = Cadence::never(), .control = Cadence::each()}; }
  std::optional<LoopStop> on_control(const LoopState& s) override {
    add(s.step_ticks());
    return std::nullopt;
  }
  /// One step of `ticks` (step_clock.hpp).
  void add(std::uint64_t ticks) {
    if (ticks < counts_.size()) ++counts_[ticks];
    else long_.push_back(static_cast<double>(ticks));
    ++count_;
    sum_ += ticks;
  }
  /// The steps so far at the tick rate measured since construction (TickRate).
  ComputeTime result() const { return result(rate_.seconds_per_tick()); }
  /// …at `seconds_per_tick`; total_s is Σ ticks × seconds_per_tick.
  ComputeTime result(double seconds_per_tick) const;
  std::size_t count() const { return count_; }

 private:
  TickRate rate_;
  std::vector<std::uint32_t> counts_;  // steps per tick value < kBins (empty: no steps expected)
  std::vector<double> long_;           // the ticks ≥ kBins, in order
  std::size_t count_ = 0;
  std::uint64_t sum_ = 0;
};

}  // namespace ntrailer
