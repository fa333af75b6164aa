// The union of the swept path's rings (swept_region.hpp) as one Boost.Geometry multi-polygon, computed
// by Clipper (Angus Johnson's polygon clipper, version 6, Debian's libpolyclipping): a scan-line sweep
// in exact integer arithmetic over 32 rings at a time (neighbours in time; fewer where they pile up:
// swept_union.cpp, kOverlap; a ring that one of the latest such unions holds strictly inside is left
// out, and a ring's runs of vertices along ground one of them holds are cut to a chord:
// swept_held.hpp), then four results at a time, a tree of such calls, instead of Boost.Geometry's
// pairwise overlay in doubles (docs/performance.md, "Scenario metrics": Sim1's 245 rings with the
// robot's footprint cost the overlay 95·10⁶ instructions, Clipper 43·10⁶ instructions). The first
// level's calls are made as the rings come (SweptUnion::add: while the run goes, on the thread that
// feeds it), the levels above at the end (SweptUnion::finish). A call of the first level snaps its
// rings to a grid of spacing q₀ = 2^(e − bits), with 2^e > half the larger side of their bounding box
// (so |coordinate| < 2^bits about the box's centre); the calls above snap the first level's results
// to the grid of all of them, of spacing q ≥ q₀. Every vertex moves by ≤ q₀/√2 and then ≤ q/√2, and
// so do the crossings Clipper rounds to the grids, so the union's outline lies within 2√2·q of the
// exact union's and its area within 2√2·q × its perimeter (docs/scenarios.md, "How the swept region
// is built"). The result is the geometry model of the rest of the swept path: counter-clockwise
// outer rings, clockwise holes, closed, for bg::area, bg::within and the width's edges.
#pragma once

#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <memory>
#include <span>
#include <vector>

#include "ntrailer/swept_region.hpp"

namespace ntrailer {

namespace swept {
using Point = boost::geometry::model::d2::point_xy<double>;
using Polygon = boost::geometry::model::polygon<Point, false>;  // counter-clockwise, closed
using Area = boost::geometry::model::multi_polygon<Polygon>;
}  // namespace swept

/// The grid's bits (header comment): q ≈ 2⁻²⁹ of the extent, 3.7·10⁻⁹ m on Sim1's 3.7-m region,
/// 2.4·10⁻⁷ m on a 100-m one. With |X|, |Y| ≤ 2²⁹ (rounding included) every coordinate is within
/// Clipper's `loRange` (2³⁰ − 1), where its slope tests multiply in 64 bits; beyond it (40 bits gave
/// 2⁴⁰) Clipper switches to its full range and 128-bit products (docs/performance.md).
inline constexpr int kSweptUnionBits = 29;

/// The union of rings given one at a time (each a simple polygon, either orientation), with the
/// grids of `bits` (1 ≤ bits ≤ 60; std::invalid_argument otherwise). A ring with a non-finite vertex
/// is left out (it has no ground to sweep). The rings of one call of the first level are held until
/// that call (a ring is freed then); the calls' results until finish().
class SweptUnion {
 public:
  explicit SweptUnion(int bits = kSweptUnionBits);
  ~SweptUnion();
  SweptUnion(SweptUnion&&) noexcept;
  SweptUnion& operator=(SweptUnion&&) noexcept;
  /// The next ring (in time order: the groups of the first level are runs of consecutive rings).
  void add(Ring&& ring);
  /// The union of every ring added; the object is empty after (as newly made).
  swept::Area finish();

  /// What the union was given since it was made or last finished: the rings added (finite, three
  /// vertices at least), those left out as held, the vertices the calls of the first level were
  /// given, and those dropped from rings that run over held ground (swept_held.hpp, trim).
  struct Counts {
    std::size_t rings = 0, held = 0, vertices = 0, trimmed = 0;
  };
  const Counts& counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The union of `rings` (each a simple polygon, either orientation), with the grid of `bits`
/// (1 ≤ bits ≤ 60). A ring with a non-finite vertex is left out (it has no ground to sweep).
swept::Area swept_union(std::span<const Ring> rings, int bits = kSweptUnionBits);

/// The same union, the rings consumed: each freed once it is on Clipper's grid, so that its memory
/// serves the union's own (`rings` is left empty). The same outline, to the bit.
swept::Area swept_union(std::vector<Ring>&& rings, int bits = kSweptUnionBits);

}  // namespace ntrailer
