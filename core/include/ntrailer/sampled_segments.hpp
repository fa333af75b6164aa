// The segments' postures (Plant::segments: the chain (3) from the last trailer's posture and the
// joint angles) at every `every`-th sample, computed once for the scenario metrics that read them
// (PathMetrics: the tractor's and the last trailer's axle midpoints; SweptPath: every segment's
// footprint). An observer of the sampled loop placed before its readers in the observer list.
#pragma once

#include <vector>

#include "ntrailer/plant.hpp"
#include "ntrailer/posture.hpp"
#include "ntrailer/sampled_loop.hpp"

namespace ntrailer {

class SampledSegments final : public LoopObserver {
 public:
  SampledSegments(const Plant& plant, long every) : plant_(plant), every_(every) {}
  LoopHooks hooks() const override { return {.sample = cadence(), .control = Cadence::never()}; }
  /// The sampled times, as an observer that reads latest() declares them.
  Cadence cadence() const { return Cadence::every_nth(every_); }
  std::optional<LoopStop> on_sample(const LoopState& s) override;
  /// Whether sample k is one of every `every`-th, where latest() is the postures of.
  bool sampled(long k) const { return cadence().due(k, -1); }
  /// The postures at the latest sampled k, tractor first (empty before the first).
  const std::vector<Posture<double>>& latest() const { return latest_; }
  const Plant& plant() const { return plant_; }

 private:
  const Plant& plant_;
  long every_;
  std::vector<Posture<double>> latest_;
};

}  // namespace ntrailer
