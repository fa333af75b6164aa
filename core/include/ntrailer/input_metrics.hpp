// The input metrics of a run (docs/scenarios.md, "Vehicle geometry, actuators and metrics"): the RMS
// of the applied u_0 and the share of saturated control samples, summed as the run goes.
#pragma once

#include "ntrailer/controller.hpp"
#include "ntrailer/run_summary.hpp"

namespace ntrailer {

/// Peaks and RMS of the applied ω_0, v_0 and the share of saturated samples, over the control samples:
///   omega0_rms = sqrt(Σ_k ω_0,k² / K), saturated_fraction = #{k : a bound cut the command} / K.
/// Not an observer: RunMetrics, which reads u_0 at every control sample for its peaks anyway, feeds
/// it (RunMetrics' `inputs`), and the peaks omega0_peak, v0_peak are its max_abs_omega0, max_abs_v0
/// (the same maxima of the same samples, to the bit).
class InputMetrics {
 public:
  /// One control sample: u_0 applied; whether a bound cut the command.
  void add(const ControlOutput& u, bool saturated) {
    omega_sq_ += u.omega0 * u.omega0;
    v_sq_ += u.v0 * u.v0;
    ++samples_;
    saturated_ += saturated;
  }
  /// After RunMetrics has written out.max_abs_omega0 and out.max_abs_v0.
  void finish(RunSummary& out) const;

 private:
  long samples_ = 0, saturated_ = 0;
  double omega_sq_ = 0.0, v_sq_ = 0.0;
};

}  // namespace ntrailer
