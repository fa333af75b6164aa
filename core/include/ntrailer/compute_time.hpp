// The compute time of a controller over a run: the wall-clock time of its step calls, summarised
// as their median and maximum (summary.json's controller_step_median_s, controller_step_max_s).
// Not a result: it differs between identical runs and with the machine's load.
#pragma once

#include <vector>

namespace ntrailer {

struct ComputeTime {
  double median_s = 0.0, max_s = 0.0;  // controller_step_median_s, controller_step_max_s
  double total_s = 0.0;                // summed over the calls
  /// Of the step times `seconds` (the upper median for an even count); zeros for none.
  static ComputeTime of(std::vector<double> seconds);
};

}  // namespace ntrailer
