// The swept path of a run (plant.footprint): the union over time of every segment's footprint,
// taken every `every`-th sample (docs/scenarios.md).
//   swept_area       the area of that union (Boost.Geometry: the footprints' polygons merged
//                    pairwise, as a balanced tree, at the end of the run);
//   swept_width_max  the max over the same samples of the width of the union along the normal of
//                    the reference at q̄_t(t_k): the length of the piece of the normal line inside the
//                    union that holds the reference point (or the piece nearest to it). The line's
//                    pieces are the union of its intervals inside each footprint (an R-tree finds the
//                    footprints it crosses), so the width is exact for the sampled footprints.
#pragma once

#include <array>
#include <vector>

#include "ntrailer/footprint.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/run_summary.hpp"
#include "ntrailer/sampled_loop.hpp"

namespace ntrailer {

class SweptPath final : public LoopObserver {
 public:
  /// `footprint` has plant.trailers() + 1 segments.
  SweptPath(const Plant& plant, Footprint footprint, long every);
  std::optional<LoopStop> on_sample(const LoopState& s) override;
  /// Writes swept_area and swept_width_max (the union is computed here).
  void finish(RunSummary& out) const;

 private:
  using Quad = std::array<std::array<double, 2>, 4>;
  const Plant& plant_;
  Footprint footprint_;
  long every_;
  double reach_;  // half the length of the normal line: the vehicle's whole extent
  std::vector<Quad> quads_;
  std::vector<Posture<double>> reference_;  // q̄_t at the sampled times
};

}  // namespace ntrailer
