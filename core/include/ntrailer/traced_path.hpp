// The path an axle midpoint has traced: a polyline grown one point at a time, asked for the distance
// of a point to it (off-tracking). The samples are thinned to chords within a tolerance (chord.hpp;
// a run's circle of radius R sampled every Δt is a polyline within R(ωΔt)²/8 of it anyway), so a
// straight or gently curved path keeps few vertices. The finished chords are kept in order with a
// bounding box per 16 consecutive chords (consecutive chords lie close together, so the boxes are
// tight) and one per 8 consecutive boxes: a query first measures the last query's nearest chord and
// its neighbours (the follower moves on along the path by a sample), then opens only the groups of
// boxes, the boxes and their quarters (a box per 4 chords) nearer than the best chord so far — the
// nearest chord exactly, as an R-tree's nearest query finds it (the lowest index among equals), at
// a fraction of its cost (no allocation per query; runs in SIMD lanes ask every lane's paths every
// logged sample). Lower bounds carried from query to query skip most of those measurements: a
// chord's tangent of its (convex) distance at the query that last measured it, a box's distance
// then less the length the query point has moved since. The last chord, which still grows, is kept
// beside them.
#pragma once

#include <memory>
#include <optional>

namespace ntrailer {

class TracedPath {
 public:
  /// `tolerance` ≥ 0: how far a skipped sample may lie from its chord (0: keep every sample).
  explicit TracedPath(double tolerance = 0.0);
  ~TracedPath();
  TracedPath(TracedPath&&) noexcept;
  TracedPath& operator=(TracedPath&&) noexcept;

  void append(double x, double y);
  /// The distance from (x, y) to the polyline when (x, y) is abreast of it, i.e. its nearest point
  /// is neither the first nor the last point of the polyline; none otherwise (or before 2 points).
  /// Within the tolerance of the distance to the polyline through every sample.
  std::optional<double> abreast_distance(double x, double y);
  /// abreast_distance(x, y) when it is beyond `floor`, none otherwise (a maximum's next candidate):
  /// the same bits, but a query already within `floor` of the last query's nearest chord, one of
  /// the few after it or the growing last chord (the polyline's distance is at most theirs) is
  /// answered without the search; it moves the search's starting chord on to the nearest of them.
  std::optional<double> abreast_distance_beyond(double x, double y, double floor);

 private:
  struct Index;
  std::unique_ptr<Index> index_;
};

}  // namespace ntrailer
