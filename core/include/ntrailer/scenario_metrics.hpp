// The scenario metrics of a run (docs/scenarios.md, "Vehicle geometry, actuators and metrics"):
// observers of the sampled loop like those of loop_observers.hpp, each keeping its own sums and
// writing its fields of RunSummary in finish().
#pragma once

#include "ntrailer/run_summary.hpp"
#include "ntrailer/sampled_loop.hpp"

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

}  // namespace ntrailer
