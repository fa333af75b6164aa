#include "ntrailer/input_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace ntrailer {

void InputMetrics::finish(RunSummary& out) const {
  out.omega0_peak = out.max_abs_omega0;
  out.v0_peak = out.max_abs_v0;
  const double n = static_cast<double>(std::max(1L, samples_));
  out.omega0_rms = std::sqrt(omega_sq_ / n);
  out.v0_rms = std::sqrt(v_sq_ / n);
  out.saturated_fraction = static_cast<double>(saturated_) / n;
}

}  // namespace ntrailer
