// The swept path of a run (plant.footprint): the union over time of every segment's footprint,
// from the segments' postures every `every`-th sample (docs/scenarios.md).
//   swept_area       the area of that union: per segment the few polygons of swept_region.hpp
//                    (a footprint and the ribbons its leading edges sweep, per stretch of samples),
//                    built as the samples come in (SweptRegion: only the open stretch's thinned
//                    frames are held) and united by Clipper (swept_union.hpp): the first level's
//                    calls as the polygons come, the levels above at the end of the run;
//   swept_width_max  the max over the same samples of the width of the union along the normal of
//                    the reference at q̄_t(t_k) (swept_width.hpp).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "ntrailer/footprint.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/run_summary.hpp"
#include "ntrailer/sampled_loop.hpp"
#include "ntrailer/sampled_segments.hpp"
#include "ntrailer/swept_region.hpp"
#include "ntrailer/swept_union.hpp"
#include "ntrailer/swept_width.hpp"

namespace ntrailer {

/// The swept path of one run, built from its samples (per segment the region's builder, which keeps
/// only the open stretch's thinned frames, and the reference samples for the width), united as its
/// polygons come and at its end: fed by the loop (SweptSampler) or, with
/// the rows of timeseries.csv on a writer thread (app/results/row_thread.hpp), by that thread from
/// the logged rows (LogRecord::sampled: Plant::segments of their q and their q̄_t), which computes
/// the segments' postures for the off-tracking anyway: the same values in the same order, so the
/// same swept_area and swept_width_max to the bit.
class SweptPath {
 public:
  /// `footprint` has plant.trailers() + 1 segments.
  SweptPath(const Plant& plant, Footprint footprint);
  /// One sample: `segments` tractor first … last trailer (Plant::segments), `reference` q̄_t.
  void add(std::span<const Posture<double>> segments, const Posture<double>& reference);
  /// Writes swept_area and swept_width_max (the union is computed here, at the first call, after
  /// every add(): the builders give their rings away; a later call writes the same values again).
  void finish(RunSummary& out);

 private:
  std::array<double, 2> unite();  // swept_area, swept_width_max

  Footprint footprint_;
  double reach_;      // half the length of the normal line: the vehicle's whole extent
  double tolerance_;  // of the swept region's outline (swept_region.hpp): Footprint::tolerance × the narrowest width
  std::vector<SweptRegion> regions_;  // per segment, fed its postures at the sampled times
  // The union of the segments' polygons, fed each as its piece closes: in time order, the tractor's
  // first at a sample, so that a trailer's ring comes soon after the tractor's rings of the same
  // time (the union's groups are runs of consecutive rings, and a ring that the latest groups hold
  // is left out: swept_union.cpp); segment after segment (before the seventeenth session) cost
  // headland-turn 8.6·10⁶ instructions more, of the metrics' 136 (docs/performance.md).
  SweptUnion union_;
  std::vector<Ring> closed_;  // a region's closed polygons on their way to the union (reused)
  SweptWidth width_;                  // q̄_t at the sampled times
  std::optional<std::array<double, 2>> result_;  // swept_area, swept_width_max once finished
};

/// The loop's feed of a SweptPath: the postures of `segments` (before this in the observer list)
/// and q̄_t at its sampled times.
class SweptSampler final : public LoopObserver {
 public:
  SweptSampler(const SampledSegments& segments, Footprint footprint)
      : segments_(segments), swept_(segments.plant(), std::move(footprint)) {}
  LoopHooks hooks() const override { return {.sample = segments_.cadence(), .control = Cadence::never()}; }
  std::optional<LoopStop> on_sample(const LoopState& s) override;
  void finish(RunSummary& out) { swept_.finish(out); }

 private:
  const SampledSegments& segments_;
  SweptPath swept_;
};

}  // namespace ntrailer
