#include "ntrailer/compute_time.hpp"

#include <algorithm>

namespace ntrailer {

ComputeTime ComputeTime::of(std::vector<double> s) {
  if (s.empty()) return {};
  double total = 0.0;
  for (double x : s) total += x;
  const auto mid = s.begin() + static_cast<long>(s.size() / 2);
  std::nth_element(s.begin(), mid, s.end());
  return {*mid, *std::max_element(s.begin(), s.end()), total};
}

}  // namespace ntrailer
