#include "ntrailer/sampled_segments.hpp"

namespace ntrailer {

std::optional<LoopStop> SampledSegments::on_sample(const LoopState& s) {
  if (sampled(s.k())) latest_ = plant_.segments(s.continuous());
  return std::nullopt;
}

}  // namespace ntrailer
