#include "ntrailer/swept_union.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <polyclipping/clipper.hpp>
#include <stdexcept>

namespace ntrailer {
namespace {

/// Rings per Clipper call, level by level (neighbours in time together): one call over all of Sim1's
/// 245 rings costs 76·10⁶ instructions (its active edge list is long: every scan line crosses many
/// overlapping rings), groups of 2, 8, 32 cost 94, 46, 43·10⁶ (docs/performance.md).
constexpr std::size_t kGroup = 32;

// the default grid keeps Clipper in its 64-bit range (swept_union.hpp): |X| ≤ 2^bits < loRange
static_assert((ClipperLib::cInt{1} << kSweptUnionBits) <= ClipperLib::loRange);

/// The integer grid of one union: X = round((x − ox)·scale), scale = 2^k.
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
  swept::Point from(const ClipperLib::IntPoint& p) const {
    return {static_cast<double>(p.X) / scale + ox, static_cast<double>(p.Y) / scale + oy};
  }
};

bool finite(const Ring& r) {
  return std::all_of(r.begin(), r.end(), [](const auto& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); });
}

/// The grid of the rings' bounding box (swept_union.hpp): centred on it, |X|, |Y| < 2^bits.
UnionGrid grid_of(std::span<const Ring> rings, int bits) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
  for (const Ring& r : rings)
    if (finite(r))
      for (const auto& p : r) x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
  UnionGrid g;
  if (!(x0 <= x1)) return g;  // no finite vertex
  g.ox = 0.5 * (x0 + x1), g.oy = 0.5 * (y0 + y1);
  const double half = 0.5 * std::max(x1 - x0, y1 - y0);  // every |x − ox|, |y − oy| ≤ half (up to rounding)
  int e = 0;
  std::frexp(half, &e);  // half < 2^e
  g.scale = half > 0 ? std::ldexp(1.0, bits - e) : 1.0;  // q = 2^(e − bits)
  return g;
}

/// The contour as a closed ring of the geometry model.
void ring_from(const ClipperLib::Path& path, const UnionGrid& g, swept::Polygon::ring_type& out) {
  out.reserve(path.size() + 1);
  for (const ClipperLib::IntPoint& p : path) out.push_back(g.from(p));
  out.push_back(out.front());
}

/// An outer contour of Clipper's tree with its holes; the islands inside the holes after it.
void add_outer(const ClipperLib::PolyNode& outer, const UnionGrid& g, swept::Area& out) {
  swept::Polygon p;
  ring_from(outer.Contour, g, p.outer());
  for (const ClipperLib::PolyNode* hole : outer.Childs) {
    p.inners().emplace_back();
    ring_from(hole->Contour, g, p.inners().back());
  }
  out.push_back(std::move(p));
  for (const ClipperLib::PolyNode* hole : outer.Childs)
    for (const ClipperLib::PolyNode* island : hole->Childs) add_outer(*island, g, out);
}

}  // namespace

swept::Area swept_union(std::span<const Ring> rings, int bits) {
  if (bits < 1 || bits > 60) throw std::invalid_argument("swept_union: bits must be in [1, 60]");
  const UnionGrid g = grid_of(rings, bits);
  std::vector<ClipperLib::Paths> level;
  for (const Ring& r : rings) {
    if (r.size() < 3 || !finite(r)) continue;
    ClipperLib::Path path;
    path.reserve(r.size());
    for (const auto& p : r) path.push_back(g.to(p));
    // every ring counter-clockwise, so the winding number is > 0 exactly inside one of them
    if (!ClipperLib::Orientation(path)) std::reverse(path.begin(), path.end());
    level.push_back({std::move(path)});
  }
  while (level.size() > kGroup) {
    std::vector<ClipperLib::Paths> next;
    for (std::size_t i = 0; i < level.size(); i += kGroup) {
      ClipperLib::Clipper clipper;
      for (std::size_t k = i; k < std::min(level.size(), i + kGroup); ++k) clipper.AddPaths(level[k], ClipperLib::ptSubject, true);
      next.emplace_back();
      clipper.Execute(ClipperLib::ctUnion, next.back(), ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    }
    level = std::move(next);
  }
  ClipperLib::Clipper clipper;
  for (const ClipperLib::Paths& p : level) clipper.AddPaths(p, ClipperLib::ptSubject, true);
  ClipperLib::PolyTree tree;
  clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  swept::Area out;
  for (const ClipperLib::PolyNode* outer : tree.Childs) add_outer(*outer, g, out);
  return out;
}

}  // namespace ntrailer
