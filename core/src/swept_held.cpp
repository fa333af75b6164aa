#include "swept_held.hpp"

#include <algorithm>

namespace ntrailer::swept_detail {
namespace {
using ClipperLib::cInt;
using ClipperLib::IntPoint;
using ClipperLib::Path;

/// The sign of (b − a) × (c − a): exact for coordinates within ±(2²⁹ + 1) (swept_held.hpp).
int orientation(const IntPoint& a, const IntPoint& b, const IntPoint& c) {
  const cInt v = (b.X - a.X) * (c.Y - a.Y) - (b.Y - a.Y) * (c.X - a.X);
  return (v > 0) - (v < 0);
}

/// Whether c, collinear with segment ab, lies on it.
bool on_segment(const IntPoint& a, const IntPoint& b, const IntPoint& c) {
  return std::min(a.X, b.X) <= c.X && c.X <= std::max(a.X, b.X) && std::min(a.Y, b.Y) <= c.Y && c.Y <= std::max(a.Y, b.Y);
}

/// Whether the closed segments ab and cd have a point in common.
bool meet(const IntPoint& a, const IntPoint& b, const IntPoint& c, const IntPoint& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) || (o3 == 0 && on_segment(c, d, a)) ||
         (o4 == 0 && on_segment(c, d, b));
}

GridBox edge_box(const IntPoint& a, const IntPoint& b) { return {std::min(a.X, b.X), std::max(a.X, b.X), std::min(a.Y, b.Y), std::max(a.Y, b.Y)}; }

/// A buffer for the ring's edges' boxes, reused from test to test (the union runs on one thread).
std::vector<GridBox>& scratch_boxes() {
  thread_local std::vector<GridBox> boxes;
  return boxes;
}

/// The ring on a kept outline's grid (a buffer reused from test to test, as scratch_boxes).
Path& scratch_path() {
  thread_local Path path;
  return path;
}

/// Whether edge ab crosses p's line to the right of p (p on no edge): a ray to +x, even-odd.
bool crosses_right(const IntPoint& a, const IntPoint& b, const IntPoint& p) {
  if ((a.Y > p.Y) == (b.Y > p.Y)) return false;
  const cInt side = (p.Y - a.Y) * (b.X - a.X) - (p.X - a.X) * (b.Y - a.Y);
  return (side > 0) == (b.Y > a.Y);
}

/// Whether p, on no edge of `path`, lies inside it by the even-odd rule.
bool inside_path(const IntPoint& p, const Path& path) {
  bool in = false;
  for (std::size_t i = 0, j = path.size() - 1; i < path.size(); j = i++) in ^= crosses_right(path[j], path[i], p);
  return in;
}
}  // namespace

/// The outline's edges by band: band k of kBands holds every edge whose y-range meets
/// [y0 + k·h, y0 + (k + 1)·h) (h: the outline's height over kBands, rounded up).
HeldGround::Kept::Kept(const ClipperLib::Paths& o, const UnionGrid& g) : grid(g) {
  box = GridBox::of(o.front());
  for (const Path& p : o) {
    box.cover(boxes.emplace_back(GridBox::of(p)));
    firsts.push_back(p.front());
  }
  const auto lo = g.from({box.x0, box.y0}), hi = g.from({box.x1, box.y1});
  extent = {lo[0], hi[0], lo[1], hi[1]};
  height = (box.y1 - box.y0) / static_cast<cInt>(kBands) + 1;
  start.assign(kBands + 1, 0);
  const auto each_edge = [&](auto&& f) {
    for (const Path& p : o)
      for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) f(p[j], p[i]);
  };
  each_edge([&](const IntPoint& a, const IntPoint& b) {
    for (std::size_t k = band(std::min(a.Y, b.Y)); k <= band(std::max(a.Y, b.Y)); ++k) ++start[k + 1];
  });
  for (std::size_t k = 0; k < kBands; ++k) start[k + 1] += start[k];
  edges.resize(start.back());
  std::vector<std::size_t> at(start.begin(), start.end() - 1);
  each_edge([&](const IntPoint& a, const IntPoint& b) {
    for (std::size_t k = band(std::min(a.Y, b.Y)); k <= band(std::max(a.Y, b.Y)); ++k) edges[at[k]++] = {a, b};
  });
}

void HeldGround::keep(const ClipperLib::Paths& outline, const UnionGrid& g) {
  if (outline.empty()) return;
  if (kept_.size() == kLatest) kept_.erase(kept_.begin());
  kept_.emplace_back(outline, g);
}

/// Whether `k` holds `ring` (of box `box`, inside k's) strictly inside: every vertex of the ring
/// inside the outline by the even-odd rule over its band's edges (most rings that are not held
/// have one outside: the cheap test first); no path of the outline near the ring inside it (a hole
/// there would be ground the ring adds); and no edge in the bands of the ring's y-range meeting one
/// of the ring's (which also rules out a vertex on the outline, where the first test may err).
bool HeldGround::inside(const Kept& k, const Path& ring, const GridBox& box) {
  for (const IntPoint& p : ring) {
    const std::size_t bp = k.band(p.Y);
    bool in = false;
    for (std::size_t e = k.start[bp]; e < k.start[bp + 1]; ++e) in ^= crosses_right(k.edges[e][0], k.edges[e][1], p);
    if (!in) return false;
  }
  for (std::size_t q = 0; q < k.firsts.size(); ++q)
    if (k.boxes[q].meets(box) && inside_path(k.firsts[q], ring)) return false;
  std::vector<GridBox>& sides = scratch_boxes();  // the ring's edges' boxes
  sides.clear();
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) sides.push_back(edge_box(ring[j], ring[i]));
  for (std::size_t e = k.start[k.band(box.y0)]; e < k.start[k.band(box.y1) + 1]; ++e) {
    const auto& [a, b] = k.edges[e];
    const GridBox eb = edge_box(a, b);
    if (!eb.meets(box)) continue;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
      if (sides[i].meets(eb) && meet(a, b, ring[j], ring[i])) return false;
  }
  return true;
}

bool HeldGround::holds(const Ring& ring, const RingBox& box) const {
  for (auto k = kept_.rbegin(); k != kept_.rend(); ++k) {
    if (!box.inside(k->extent)) continue;  // then every vertex is in the grid's range
    Path& path = scratch_path();
    k->grid.to(ring, path);
    const GridBox b = GridBox::of(path);
    if (b.inside(k->box) && inside(*k, path, b)) return true;
  }
  return false;
}

}  // namespace ntrailer::swept_detail
