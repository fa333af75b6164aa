// The scenario metrics of a run (docs/scenarios.md, "Vehicle geometry, actuators and metrics"):
// observers of the sampled loop like those of loop_observers.hpp, each keeping its own sums and
// writing its fields of RunSummary in finish().
#pragma once

#include "ntrailer/plant.hpp"
#include "ntrailer/run_summary.hpp"
#include "ntrailer/sampled_loop.hpp"
#include "ntrailer/sampled_segments.hpp"
#include "ntrailer/traced_path.hpp"

namespace ntrailer {

/// Peaks and RMS of the applied ω_0, v_0 and the share of saturated samples, over the control samples:
///   omega0_rms = sqrt(Σ_k ω_0,k² / K), saturated_fraction = #{k : a bound cut the command} / K.
class InputMetrics final : public LoopObserver {
 public:
  std::optional<LoopStop> on_control(const LoopState& s) override;
  void finish(RunSummary& out) const;

 private:
  long samples_ = 0, saturated_ = 0;
  double omega_peak_ = 0.0, v_peak_ = 0.0, omega_sq_ = 0.0, v_sq_ = 0.0;
};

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
  /// The off-tracking is measured within a direction of travel: a gear change (the applied v_0
  /// changes sign; v_0 = 0 keeps the gear) starts both traced paths again, so after a cusp the new
  /// leader is not compared with the path it drove before it.
  /// The traced paths are thinned to chords within 2·10⁻⁵ Σ L_i (traced_path.hpp): the off-tracking
  /// is that close to the one of the polyline through every sample. `segments` (before this in
  /// the observer list) gives the postures at the sampled times.
  explicit PathMetrics(const SampledSegments& segments);
  std::optional<LoopStop> on_sample(const LoopState& s) override;
  std::optional<LoopStop> on_control(const LoopState& s) override;
  /// jack_knife_margin = limit − out.max_abs_beta (RunMetrics); time_lost = 0 (no governor);
  /// `e_end`: ē at the last sample.
  void finish(RunSummary& out, double jackknife_limit, const Posture<double>& e_end) const;

 private:
  const SampledSegments& segments_;
  double tolerance_;
  TracedPath tractor_, trailer_;  // since the last gear change
  int gear_ = 0;                  // sign of the last nonzero applied v_0 (0: none yet)
  std::optional<double> off_max_;
  long samples_ = 0;
  double cross_max_ = 0.0, cross_sq_ = 0.0;
};

}  // namespace ntrailer
