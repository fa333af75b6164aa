#include "ntrailer/scenario_metrics.hpp"

#include <cmath>

namespace ntrailer {

std::optional<LoopStop> InputMetrics::on_control(const LoopState& s) {
  const double w = s.input().omega0, v = s.input().v0;
  omega_peak_ = std::max(omega_peak_, std::abs(w));
  v_peak_ = std::max(v_peak_, std::abs(v));
  omega_sq_ += w * w;
  v_sq_ += v * v;
  ++samples_;
  if (s.saturated()) ++saturated_;
  return std::nullopt;
}

void InputMetrics::finish(RunSummary& out) const {
  out.omega0_peak = omega_peak_;
  out.v0_peak = v_peak_;
  const double n = static_cast<double>(std::max(1L, samples_));
  out.omega0_rms = std::sqrt(omega_sq_ / n);
  out.v0_rms = std::sqrt(v_sq_ / n);
  out.saturated_fraction = static_cast<double>(saturated_) / n;
}

}  // namespace ntrailer
