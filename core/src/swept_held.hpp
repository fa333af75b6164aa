// Ground the swept path's union holds already (swept_union.cpp): the latest results of its calls of
// level 0, each with its bounding box and its call's grid (swept_grid.hpp), and an exact test on
// that integer grid of whether one of them holds a ring strictly inside (no vertex of the ring on its outline, no edge crossing it),
// so that the ring adds no ground and is left out of the calls. Where a vehicle wobbles, or its
// trailers follow the tractor over its ground, a quarter to a third of the union's input lies in one
// earlier result (docs/performance.md, "Scenario metrics", sixteenth session).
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
  static bool inside(const Kept& k, const ClipperLib::Path& ring, const GridBox& box);
  std::vector<Kept> kept_;  // the latest last
};

}  // namespace ntrailer::swept_detail
