// Ground the swept path's union holds already (swept_union.cpp): the latest results of its calls of
// level 0, each with its bounding box and its call's grid (swept_grid.hpp), and an exact test on
// that integer grid of whether one of them holds a ring strictly inside (no vertex of the ring on its outline, no edge crossing it),
// so that the ring adds no ground and is left out of the calls. Where a vehicle wobbles, or its
// trailers follow the tractor over its ground, a quarter to a third of the union's input lies in one
// earlier result (docs/performance.md, "Scenario metrics", sixteenth session). A ring that is not
// held may still run inside one of them over part of its outline: those vertices are dropped
// (HeldGround::trim, eighteenth session), 28 to 45 % of what the calls were given where a vehicle
// wobbles (figure-eight, s-turn with the study's robot limits, headland-turn).
#pragma once

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "swept_grid.hpp"

namespace ntrailer::swept_detail {

/// The latest outlines of level 0, for HeldGround::holds. Its products of two coordinate differences
/// are exact in 64 bits where |X|, |Y| ≤ 2²⁹ + 1 (the default grid, kSweptUnionBits: each product
/// ≤ 2⁶⁰, a difference of two ≤ 2⁶¹).
class HeldGround {
 public:
  /// The most outlines kept (the oldest is dropped for a new one).
  static constexpr std::size_t kLatest = 16;
  /// Keeps an outline on grid `g` (Clipper's union: outer rings and holes, none crossing another):
  /// its edges and per path its box and first vertex.
  void keep(const ClipperLib::Paths& outline, const UnionGrid& g);
  /// Whether a kept outline holds `ring` (of box `box`) strictly inside, on the outline's grid: the
  /// ring's box inside the outline's, each of its vertices inside the outline by the even-odd rule,
  /// no path of the outline inside the ring, and no edge of the outline near the ring meeting one of
  /// the ring's (crossing or touching). The latest outline first.
  bool holds(const Ring& ring, const RingBox& box) const;
  /// Drops the vertices of `ring` (of box `box`) along which it bounds only ground a kept outline
  /// holds (swept_held.cpp, "Trimming"): a run of its consecutive vertices inside one outline,
  /// closed by the chord between the run's ends, is a polygon; where that polygon lies strictly
  /// inside the outline, the run's inner vertices go and the ring runs along the chord. Its union
  /// with the outline is the same set; its winding changes only inside the outline. The latest
  /// outline first; a run whose polygon is not inside is halved, down to three vertices. Returns 0
  /// when no vertex went, else the orientation the ring had (+1 counter-clockwise, −1 clockwise, by
  /// its signed area), by which the union orients it (the trimmed ring's own area may change sign).
  int trim(Ring& ring, const RingBox& box) const;

 private:
  static constexpr std::size_t kBands = 32;
  /// A kept outline: its box, per path its box and first vertex (whether the path lies inside a
  /// ring that crosses none of its edges), and its edges by horizontal band (each edge in every
  /// band its y-range meets: start[k] … start[k + 1] − 1 are band k's).
  struct Kept {
    Kept(const ClipperLib::Paths& o, const UnionGrid& g);
    std::size_t band(ClipperLib::cInt y) const {
      return static_cast<std::size_t>(std::clamp<ClipperLib::cInt>((y - box.y0) / height, 0, kBands - 1));
    }
    UnionGrid grid;
    GridBox box;
    RingBox extent;  // box in doubles
    std::vector<GridBox> boxes;
    std::vector<ClipperLib::IntPoint> firsts;
    ClipperLib::cInt height = 1;
    std::vector<std::size_t> start;
    std::vector<std::array<ClipperLib::IntPoint, 2>> edges;
  };
  bool inside(const Kept& k, const ClipperLib::Path& ring, const GridBox& box) const;
  /// Whether grid point p lies inside k's outline by the even-odd rule over its band's edges.
  static bool point_inside(const Kept& k, const ClipperLib::IntPoint& p);
  /// Whether a path of k starts where closed path `ring` (of box `box`) winds a nonzero number of
  /// times (for a simple ring: inside it).
  static bool holds_a_path(const Kept& k, const ClipperLib::Path& ring, const GridBox& box);
  /// Whether an edge of closed path `ring` (of box `box`) meets an edge of k (crossing or touching).
  bool meets_outline(const Kept& k, const ClipperLib::Path& ring, const GridBox& box) const;
  /// trim() with one outline: whether a vertex went.
  bool trim_in(const Kept& k, Ring& ring) const;
  /// Marks in scratch_.drop the inner vertices of the run of `len` vertices from `a` (cyclic) of
  /// scratch_.path where the run's polygon lies strictly inside k, else tries its two halves;
  /// whether any was marked.
  bool drop_run(const Kept& k, std::size_t a, std::size_t len) const;

  /// Buffers reused from test to test (a HeldGround serves one union, on one thread).
  struct Scratch {
    ClipperLib::Path path, run;      // a ring on a kept outline's grid; a run of it
    std::vector<GridBox> sides;      // a path's edges' boxes
    std::vector<char> in, drop;      // per vertex: inside the outline; to be dropped
  };
  std::vector<Kept> kept_;  // the latest last
  mutable Scratch scratch_;
};

}  // namespace ntrailer::swept_detail
