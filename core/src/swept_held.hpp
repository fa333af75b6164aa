// Ground the swept path's union holds already (swept_union.cpp): the latest results of its calls of
// level 0, each with its bounding box, and an exact test on the union's integer grid of whether one
// of them holds a ring strictly inside (no vertex of the ring on its outline, no edge crossing it),
// so that the ring adds no ground and is left out of the calls. Where a vehicle wobbles, or its
// trailers follow the tractor over its ground, a quarter to a third of the union's input lies in one
// earlier result (docs/performance.md, "Scenario metrics", sixteenth session).
#pragma once

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace ntrailer::swept_detail {

/// A bounding box on the union's grid.
struct GridBox {
  ClipperLib::cInt x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  /// The box of a path with a point at least.
  static GridBox of(const ClipperLib::Path& p);
  bool inside(const GridBox& o) const { return x0 > o.x0 && x1 < o.x1 && y0 > o.y0 && y1 < o.y1; }
  bool meets(const GridBox& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  /// This box grown to cover `o` too.
  void cover(const GridBox& o) { x0 = std::min(x0, o.x0), x1 = std::max(x1, o.x1), y0 = std::min(y0, o.y0), y1 = std::max(y1, o.y1); }
};

/// The latest outlines of level 0, for HeldGround::holds. Its products of two coordinate differences
/// are exact in 64 bits where |X|, |Y| ≤ 2²⁹ + 1 (the default grid, kSweptUnionBits: each product
/// ≤ 2⁶⁰, a difference of two ≤ 2⁶¹).
class HeldGround {
 public:
  /// The most outlines kept (the oldest is dropped for a new one).
  static constexpr std::size_t kLatest = 16;
  /// Keeps an outline (Clipper's union: outer rings and holes, none crossing another): its edges
  /// and per path its box and first vertex.
  void keep(const ClipperLib::Paths& outline);
  /// Whether a kept outline holds `ring` (of box `box`) strictly inside: its box inside the
  /// outline's, each of its vertices inside the outline by the even-odd rule, no path of the
  /// outline inside the ring, and no edge of the outline near the ring meeting one of the ring's
  /// (crossing or touching). The latest outline first.
  bool holds(const ClipperLib::Path& ring, const GridBox& box) const;

 private:
  static constexpr std::size_t kBands = 32;
  /// A kept outline: its box, per path its box and first vertex (whether the path lies inside a
  /// ring that crosses none of its edges), and its edges by horizontal band (each edge in every
  /// band its y-range meets: start[k] … start[k + 1] − 1 are band k's).
  struct Kept {
    explicit Kept(const ClipperLib::Paths& o);
    std::size_t band(ClipperLib::cInt y) const {
      return static_cast<std::size_t>(std::clamp<ClipperLib::cInt>((y - box.y0) / height, 0, kBands - 1));
    }
    GridBox box;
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
