// The integer grids of the swept path's union (swept_union.hpp): a grid of spacing q = 2^(e − bits)
// centred on a set of rings' bounding box (2^e > half its larger side, so |X|, |Y| < 2^bits), the
// rings' boxes in doubles and on a grid. Each call of the union's first level has the grid of its own
// rings; the calls above it share the grid of all the first level's results (swept_union.cpp).
#pragma once

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <array>
#include <span>

#include "ntrailer/swept_region.hpp"

namespace ntrailer::swept_detail {

/// A bounding box on a grid.
struct GridBox {
  ClipperLib::cInt x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  /// The box of a path with a point at least.
  static GridBox of(const ClipperLib::Path& p);
  bool inside(const GridBox& o) const { return x0 > o.x0 && x1 < o.x1 && y0 > o.y0 && y1 < o.y1; }
  bool meets(const GridBox& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  /// This box grown to cover `o` too.
  void cover(const GridBox& o) { x0 = std::min(x0, o.x0), x1 = std::max(x1, o.x1), y0 = std::min(y0, o.y0), y1 = std::max(y1, o.y1); }
};

/// A ring's bounding box in doubles.
struct RingBox {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  /// The box of a ring with a point at least.
  static RingBox of(const Ring& r);
  bool inside(const RingBox& o) const { return x0 > o.x0 && x1 < o.x1 && y0 > o.y0 && y1 < o.y1; }
  bool meets(const RingBox& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  void cover(const RingBox& o) { x0 = std::min(x0, o.x0), x1 = std::max(x1, o.x1), y0 = std::min(y0, o.y0), y1 = std::max(y1, o.y1); }
  double area() const { return (x1 - x0) * (y1 - y0); }
};

/// The integer grid of one call: X = round((x − ox)·scale), scale = 2^k.
struct UnionGrid {
  double ox = 0.0, oy = 0.0, scale = 1.0;

  ClipperLib::IntPoint to(const std::array<double, 2>& p) const { return {nearest((p[0] - ox) * scale), nearest((p[1] - oy) * scale)}; }
  /// std::llround(x) for |x| < 2⁶³ without the library call: truncated, then the fraction x − i (exact:
  /// a multiple of x's ulp below 1) rounds half away from zero.
  static ClipperLib::cInt nearest(double x) {
    const auto i = static_cast<ClipperLib::cInt>(x);
    const double f = x - static_cast<double>(i);
    return i + (f >= 0.5) - (f <= -0.5);
  }
  std::array<double, 2> from(const ClipperLib::IntPoint& p) const {
    return {static_cast<double>(p.X) / scale + ox, static_cast<double>(p.Y) / scale + oy};
  }
  /// `ring` on the grid, into `out`.
  void to(const Ring& ring, ClipperLib::Path& out) const;
};

/// The grid of `box` (the header comment); a box of no finite point gives the unit grid at 0.
UnionGrid grid_of(const RingBox& box, int bits);

/// Whether every vertex of `r` is finite.
bool finite(const Ring& r);

}  // namespace ntrailer::swept_detail
