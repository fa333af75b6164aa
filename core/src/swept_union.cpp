#include "ntrailer/swept_union.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <polyclipping/clipper.hpp>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "swept_held.hpp"

namespace ntrailer {
namespace {

/// Rings per Clipper call at most, in a tree of calls (neighbours in time together): one call over all of Sim1's
/// 245 rings costs 76·10⁶ instructions (its active edge list is long: every scan line crosses many
/// overlapping rings), groups of 2, 8, 32 cost 94, 46, 43·10⁶ (docs/performance.md).
constexpr std::size_t kGroup = 32;

/// A group of level 0 also ends at the ring that makes it this overlapped: the sum of its rings'
/// bounding-box areas over the area of the group's bounding box. Where the vehicle wobbles on the
/// spot, 32 small rings pile up on the same ground and every scan line crosses most of them. Cut at
/// an overlap of 3, the runs cost (instructions, sixteenth session) headland-turn 11.8·10⁶ less (of
/// its metrics' 154·10⁶), figure-eight 4.9 less (of 99), reverse-docking-csv 1.2 less, and Sim1 with
/// the robot's footprint, whose long ribbons are cut only where the vehicle sets off, 0.5 more (of
/// 45); 1.5, 2 and 4 saved 6.2, 16.0 and 12.6 over the four, 3 17.4 (docs/performance.md).
constexpr double kOverlap = 3.0;

/// Results per call above level 0: four, so that no call holds more than four results' outlines, not
/// all the groups' (Clipper's edges, 136 B per vertex, are the union's peak memory). On Sim1 with the
/// robot's footprint (8 groups: two calls of four, then the final call of two) 617 → 563 minor faults
/// and 744.3 → 743.2·10⁶ instructions; pairs give 549 faults but 747.2·10⁶ (docs/performance.md,
/// "Scenario metrics", thirteenth session).
constexpr std::size_t kAbove = 4;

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

using swept_detail::GridBox;

/// The bounding box of a group of rings on the grid, and the sum of its rings' boxes' areas.
struct GroupBox {
  GridBox box;
  double boxes = 0.0;
  std::size_t rings = 0;

  /// Adds a ring's box; whether the group is now overlapped past kOverlap (two rings at least).
  bool add(const GridBox& r) {
    if (rings++ == 0) box = r;
    box.cover(r);
    boxes += static_cast<double>(r.x1 - r.x0) * static_cast<double>(r.y1 - r.y0);
    return rings > 1 && boxes > kOverlap * static_cast<double>(box.x1 - box.x0) * static_cast<double>(box.y1 - box.y0);
  }
};

/// Swept_union's tree of Clipper calls (swept_union.hpp), evaluated depth first: level 0's items are
/// the rings, in groups of consecutive rings (kGroup at most, fewer where they overlap: kOverlap);
/// each higher level's items are the results of the level below, in groups of kAbove consecutive
/// ones; each group is united by one call, and the top level (≤ kAbove items) by the final call. A
/// level's group is united once a further item shows it is not the top; its union waits, as
/// Clipper's Paths, among the next level's items; each item is freed once Clipper has it (its
/// edges), and the edges once the call is done (Clear(): the next call's edges take the same
/// memory). The calls are those of a level-by-level evaluation, with the same paths in the same
/// order, and Clipper's result depends on nothing else. But at most one call's edges and kAbove + 1
/// items per level live at a time, not a whole level of results.
class UnionTree {
 public:
  /// `held`: whether a ring that an earlier group's union holds is left out (HeldGround; its
  /// arithmetic needs the default grid, kSweptUnionBits).
  explicit UnionTree(bool held) : held_(held) {}

  /// The next ring (counter-clockwise), of the open group of level 0, unless the union of an
  /// earlier group holds it.
  void add(const ClipperLib::Path& ring) {
    const GridBox box = GridBox::of(ring);
    if (held_ && ground_.holds(ring, box)) return;
    clipper_.AddPath(ring, ClipperLib::ptSubject, true);
    if (box_.add(box) || box_.rings == kGroup) execute(0);
  }

  /// The final call's outline into `tree`, once every ring is added.
  void finish(ClipperLib::PolyTree& tree) {
    if (!above_.empty() && box_.rings > 0) execute(0);  // the open group (else the rings are all: one call)
    for (std::size_t l = 0; l + 1 < above_.size(); ++l)
      if (!above_[l].empty()) unite(l, above_[l].size());
    if (!above_.empty()) add_all(above_.back(), above_.back().size());
    clipper_.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    clipper_.Clear();
  }

 private:
  /// The open group of level l united: the next item of level l + 1 (a group of kAbove there waits
  /// for one more item, which shows that level is not the top).
  void execute(std::size_t l) {
    ClipperLib::Paths u;
    clipper_.Execute(ClipperLib::ctUnion, u, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    clipper_.Clear();
    if (l == 0) {
      box_ = {};
      if (held_) ground_.keep(u);
    }
    if (above_.size() == l) above_.emplace_back();
    above_[l].push_back(std::move(u));
    if (above_[l].size() == kAbove + 1) unite(l, kAbove);
  }

  /// The first n waiting items of level l + 1 united.
  void unite(std::size_t l, std::size_t n) {
    add_all(above_[l], n);
    execute(l + 1);
  }

  /// The first n of `items` added to the open call and freed.
  void add_all(std::vector<ClipperLib::Paths>& items, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {
      clipper_.AddPaths(items[k], ClipperLib::ptSubject, true);
      ClipperLib::Paths().swap(items[k]);
    }
    items.erase(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(n));
  }

  ClipperLib::Clipper clipper_;  // the open call
  GroupBox box_;                 // the open group of level 0
  bool held_;
  swept_detail::HeldGround ground_;  // the latest groups' unions
  std::vector<std::vector<ClipperLib::Paths>> above_;  // above_[l]: level l + 1's items waiting for their group
};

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

bool usable(const Ring& r) { return r.size() >= 3 && finite(r); }

/// Swept_union of `rings`; a non-const Ring is freed once it is on the grid (the rvalue overload).
template <class R>
swept::Area unite(std::span<R> rings, int bits) {
  if (bits < 1 || bits > 60) throw std::invalid_argument("swept_union: bits must be in [1, 60]");
  const UnionGrid g = grid_of(rings, bits);
  ClipperLib::PolyTree tree;
  {
    UnionTree u(bits <= kSweptUnionBits);  // |X|, |Y| ≤ 2²⁹: HeldGround's products exact in 64 bits
    ClipperLib::Path path;
    for (R& r : rings) {
      if (!usable(r)) continue;
      path.clear();
      for (const auto& p : r) path.push_back(g.to(p));
      if constexpr (!std::is_const_v<R>) Ring().swap(r);
      // every ring counter-clockwise, so the winding number is > 0 exactly inside one of them
      if (!ClipperLib::Orientation(path)) std::reverse(path.begin(), path.end());
      u.add(path);
    }
    u.finish(tree);
  }
  swept::Area out;
  for (const ClipperLib::PolyNode* outer : tree.Childs) add_outer(*outer, g, out);
  return out;
}

}  // namespace

swept::Area swept_union(std::span<const Ring> rings, int bits) { return unite(rings, bits); }

swept::Area swept_union(std::vector<Ring>&& rings, int bits) {
  swept::Area out = unite(std::span<Ring>(rings), bits);
  rings.clear();
  return out;
}

}  // namespace ntrailer
