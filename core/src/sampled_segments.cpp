#include "ntrailer/sampled_segments.hpp"

namespace ntrailer {

std::optional<LoopStop> SampledSegments::on_sample(const LoopState& s) {
  if (sampled(s.k())) plant_.segments(s.continuous(), latest_);
  return std::nullopt;
}

}  // namespace ntrailer
