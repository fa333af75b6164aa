// The scenario metrics of a run (docs/scenarios.md, "Vehicle geometry, actuators and metrics"):
// observers of the sampled loop like those of loop_observers.hpp, each keeping its own sums and
// writing its fields of RunSummary in finish().
#pragma once

#include "ntrailer/input_metrics.hpp"
#include "ntrailer/off_tracking.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/run_summary.hpp"
#include "ntrailer/sampled_loop.hpp"
#include "ntrailer/sampled_segments.hpp"

namespace ntrailer {

/// How the last trailer follows the tractor and the reference:
///   cross-track  d_j = sin θ_t e_x − cos θ_t e_y, the last trailer's offset along the reference's
///                left normal (−sin θ_t, cos θ_t) at q̄_t(t_j), every `every`-th sample t_j: max |d_j|,
///                sqrt(Σ d_j²/J);
///   off-tracking the distance from the following end's axle midpoint (the last trailer when the
///                applied v_0 ≥ 0, else the tractor) to the polyline traced by the leading end's,
///                every `every`-th sample, counted where the follower is abreast of that path;
///   completed    an ok run whose last trailer ends within 10 % of Σ L_i of q̄_t(T) (the unicycle
///                reference has no end: its end is the horizon's posture).
class PathMetrics final : public LoopObserver {
 public:
  /// The off-tracking: OffTracking (off_tracking.hpp), fed here unless `off_tracking` is false (the
  /// log's sink measures it from the logged rows, LogBetaT::BySink: off_tracking_max is then left
  /// none). `segments` (before this in the observer list) gives the postures at the sampled times.
  explicit PathMetrics(const SampledSegments& segments, bool off_tracking = true);
  /// on_sample at the sampled times; on_control there too when it feeds the off-tracking.
  LoopHooks hooks() const override {
    return {.sample = segments_.cadence(), .control = off_ ? segments_.cadence() : Cadence::never()};
  }
  std::optional<LoopStop> on_sample(const LoopState& s) override;
  std::optional<LoopStop> on_control(const LoopState& s) override;
  /// jack_knife_margin = limit − out.max_abs_beta (RunMetrics); time_lost = 0 (no governor);
  /// `e_end`: ē at the last sample.
  void finish(RunSummary& out, double jackknife_limit, const Posture<double>& e_end) const;

 private:
  const SampledSegments& segments_;
  std::optional<OffTracking> off_;  // none: measured by the log's sink
  long samples_ = 0;
  double cross_max_ = 0.0, cross_sq_ = 0.0;
};

}  // namespace ntrailer
