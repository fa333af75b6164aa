#include "ntrailer/step_times.hpp"

#include <algorithm>

namespace ntrailer {

ComputeTime StepTimes::result(double seconds_per_tick) const {
  if (count_ == 0) return {};
  const auto seconds = [&](double ticks) { return ticks * seconds_per_tick; };
  const std::size_t mid = count_ / 2;  // the rank of ComputeTime::of's (upper) median
  const std::size_t counted = count_ - long_.size();
  ComputeTime c;
  c.total_s = seconds(static_cast<double>(sum_));
  if (!long_.empty()) c.max_s = seconds(*std::max_element(long_.begin(), long_.end()));
  std::size_t below = 0, highest = 0;  // steps below tick value v; the highest counted value
  for (std::size_t v = 0; v < counts_.size(); ++v) {
    if (counts_[v] == 0) continue;
    if (mid >= below && mid < below + counts_[v]) c.median_s = seconds(static_cast<double>(v));
    below += counts_[v];
    highest = v;
  }
  if (long_.empty()) c.max_s = seconds(static_cast<double>(highest));
  if (mid >= counted) {  // the median is one of the long steps
    std::vector<double> rest = long_;
    const auto at = rest.begin() + static_cast<long>(mid - counted);
    std::nth_element(rest.begin(), at, rest.end());
    c.median_s = seconds(*at);
  }
  return c;
}

}  // namespace ntrailer
