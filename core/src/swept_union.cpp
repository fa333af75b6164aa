#include "ntrailer/swept_union.hpp"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include "swept_grid.hpp"
#include "swept_held.hpp"

namespace ntrailer {
namespace {

using swept_detail::RingBox;
using swept_detail::UnionGrid;

/// Rings per Clipper call of the first level at most, in a tree of calls (neighbours in time together): one call over all of Sim1's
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

}  // namespace

namespace swept_detail {  // a member of SweptUnion::Impl: not in the anonymous namespace
/// The bounding box of the open group of the first level, and the sum of its rings' boxes' areas.
struct GroupBox {
  RingBox box;
  double boxes = 0.0;
  std::size_t rings = 0;

  /// Adds a ring's box; whether the group is now overlapped past kOverlap (two rings at least).
  bool add(const RingBox& r) {
    if (rings++ == 0) box = r;
    box.cover(r);
    boxes += r.area();
    return rings > 1 && boxes > kOverlap * box.area();
  }
};
}  // namespace swept_detail

namespace {

/// The calls above the first level (swept_union.hpp): level 1's items are the first level's results
/// on one grid, each higher level's items the results of the level below, in groups of kAbove
/// consecutive ones; each group is united by one call, and the top level (≤ kAbove items) by the
/// final call. A level's group is united once a further item shows it is not the top; its union
/// waits, as Clipper's Paths, among the next level's items; each item is freed once Clipper has it
/// (its edges), and the edges once the call is done. The calls are those of a level-by-level
/// evaluation, with the same paths in the same order, and Clipper's result depends on nothing else;
/// but at most one call's edges and kAbove + 1 items per level live at a time.
class UpperTree {
 public:
  /// The next item of level 1.
  void add(ClipperLib::Paths&& item) { push(0, std::move(item)); }

  /// The final call's outline into `tree`, once every item is added.
  void finish(ClipperLib::PolyTree& tree) {
    for (std::size_t l = 0; l + 1 < above_.size(); ++l)
      if (!above_[l].empty()) unite(l, above_[l].size());
    if (!above_.empty()) add_all(above_.back(), above_.back().size());
    clipper_.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    clipper_.Clear();
  }

 private:
  /// An item of level l + 1 (above_[l]); a group of kAbove there waits for one more item.
  void push(std::size_t l, ClipperLib::Paths&& u) {
    if (above_.size() == l) above_.emplace_back();
    above_[l].push_back(std::move(u));
    if (above_[l].size() == kAbove + 1) unite(l, kAbove);
  }

  /// The first n waiting items of level l + 1 united: an item of level l + 2.
  void unite(std::size_t l, std::size_t n) {
    add_all(above_[l], n);
    ClipperLib::Paths u;
    clipper_.Execute(ClipperLib::ctUnion, u, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    clipper_.Clear();
    push(l + 1, std::move(u));
  }

  /// The first n of `items` added to the open call and freed.
  void add_all(std::vector<ClipperLib::Paths>& items, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {
      clipper_.AddPaths(items[k], ClipperLib::ptSubject, true);
      ClipperLib::Paths().swap(items[k]);
    }
    items.erase(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(n));
  }

  ClipperLib::Clipper clipper_;                         // the open call
  std::vector<std::vector<ClipperLib::Paths>> above_;  // above_[l]: level l + 1's items waiting for their group
};

/// The contour as a closed ring of the geometry model.
void ring_from(const ClipperLib::Path& path, const UnionGrid& g, swept::Polygon::ring_type& out) {
  out.reserve(path.size() + 1);
  for (const ClipperLib::IntPoint& p : path) {
    const auto q = g.from(p);
    out.emplace_back(q[0], q[1]);
  }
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


bool usable(const Ring& r) { return r.size() >= 3 && swept_detail::finite(r); }

}  // namespace

/// The open group of the first level (its rings in doubles, held until its call), the ground the
/// latest calls hold, and the first level's results in doubles (each a union's outer rings and
/// holes, their orientations kept), with their bounding box.
struct SweptUnion::Impl {
  explicit Impl(int b) : bits(b), held(b <= kSweptUnionBits) {}  // |X|, |Y| ≤ 2²⁹: HeldGround's products exact in 64 bits

  /// The open group united on the grid of its rings: a result of the first level.
  void close_group() {
    const UnionGrid g = swept_detail::grid_of(box.box, bits);
    for (std::size_t k = 0; k < group.size(); ++k) {
      g.to(group[k], path);
      // every ring counter-clockwise, so the winding number is > 0 exactly inside one of them; a
      // trimmed ring as the ring was before (swept_held.hpp, HeldGround::trim)
      if (turns[k] == 0 ? !ClipperLib::Orientation(path) : turns[k] < 0) std::reverse(path.begin(), path.end());
      clipper.AddPath(path, ClipperLib::ptSubject, true);
    }
    group.clear(), turns.clear(), box = {};
    ClipperLib::Paths u;
    clipper.Execute(ClipperLib::ctUnion, u, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    clipper.Clear();
    if (u.empty()) return;
    if (held) ground.keep(u, g);
    std::vector<Ring>& out = results.emplace_back();
    for (const ClipperLib::Path& p : u) {
      Ring& r = out.emplace_back();
      r.reserve(p.size());
      for (const ClipperLib::IntPoint& q : p) r.push_back(g.from(q));
      const RingBox b = RingBox::of(r);
      if (results.size() == 1 && out.size() == 1) extent = b;  // the first
      else extent.cover(b);
    }
  }

  int bits;
  bool held;
  std::vector<Ring> group;  // the open group's rings…
  std::vector<signed char> turns;  // …and per ring HeldGround::trim's result (0: not trimmed)
  swept_detail::GroupBox box;
  ClipperLib::Path path;  // a ring on its group's grid (reused)
  ClipperLib::Clipper clipper;
  swept_detail::HeldGround ground;  // the latest groups' unions
  std::vector<std::vector<Ring>> results;
  RingBox extent;  // the results' bounding box
  Counts counts;
};

SweptUnion::SweptUnion(int bits) {
  if (bits < 1 || bits > 60) throw std::invalid_argument("swept_union: bits must be in [1, 60]");
  impl_ = std::make_unique<Impl>(bits);
}
SweptUnion::~SweptUnion() = default;
SweptUnion::SweptUnion(SweptUnion&&) noexcept = default;
SweptUnion& SweptUnion::operator=(SweptUnion&&) noexcept = default;

void SweptUnion::add(Ring&& ring) {
  Impl& d = *impl_;
  if (!usable(ring)) return;
  ++d.counts.rings;
  RingBox b = RingBox::of(ring);
  if (d.held && d.ground.holds(ring, b)) return void(++d.counts.held);
  const std::size_t n = ring.size();
  const int turn = d.held ? d.ground.trim(ring, b) : 0;  // the vertices on held ground dropped
  if (turn != 0) b = RingBox::of(ring);
  d.counts.trimmed += n - ring.size(), d.counts.vertices += ring.size();
  d.group.push_back(std::move(ring));
  d.turns.push_back(static_cast<signed char>(turn));
  if (d.box.add(b) || d.group.size() == kGroup) d.close_group();
}

swept::Area SweptUnion::finish() {
  Impl& d = *impl_;
  if (!d.group.empty()) d.close_group();
  swept::Area out;
  if (!d.results.empty()) {
    const UnionGrid g = swept_detail::grid_of(d.extent, d.bits);
    ClipperLib::PolyTree tree;
    {
      UpperTree upper;
      for (std::vector<Ring>& result : d.results) {
        ClipperLib::Paths item(result.size());
        for (std::size_t k = 0; k < result.size(); ++k) g.to(result[k], item[k]);
        std::vector<Ring>().swap(result);
        upper.add(std::move(item));
      }
      upper.finish(tree);
    }
    for (const ClipperLib::PolyNode* outer : tree.Childs) add_outer(*outer, g, out);
  }
  impl_ = std::make_unique<Impl>(d.bits);  // d is gone
  return out;
}

const SweptUnion::Counts& SweptUnion::counts() const { return impl_->counts; }

swept::Area swept_union(std::span<const Ring> rings, int bits) {
  SweptUnion u(bits);
  for (const Ring& r : rings) u.add(Ring(r));
  return u.finish();
}

swept::Area swept_union(std::vector<Ring>&& rings, int bits) {
  SweptUnion u(bits);
  for (Ring& r : rings) u.add(std::move(r));
  rings.clear();
  return u.finish();
}

}  // namespace ntrailer
