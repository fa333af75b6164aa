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

/// Whether edge ab crosses p's line to the right of p (p on no edge): a ray to +x, even-odd.
bool crosses_right(const IntPoint& a, const IntPoint& b, const IntPoint& p) {
  if ((a.Y > p.Y) == (b.Y > p.Y)) return false;
  const cInt side = (p.Y - a.Y) * (b.X - a.X) - (p.X - a.X) * (b.Y - a.Y);
  return (side > 0) == (b.Y > a.Y);
}

/// The number of times closed path `path` winds about p, on none of its edges (a simple path: ±1
/// inside, 0 outside).
int winding(const IntPoint& p, const Path& path) {
  int w = 0;
  for (std::size_t i = 0, j = path.size() - 1; i < path.size(); j = i++) {
    const IntPoint &a = path[j], &b = path[i];
    if (a.Y <= p.Y) w += b.Y > p.Y && orientation(a, b, p) > 0;
    else w -= b.Y <= p.Y && orientation(a, b, p) < 0;
  }
  return w;
}

/// Twice the signed area of ring r (> 0: counter-clockwise).
double twice_area(const Ring& r) {
  double a = 0.0;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) a += r[j][0] * r[i][1] - r[i][0] * r[j][1];
  return a;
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

bool HeldGround::point_inside(const Kept& k, const IntPoint& p) {
  const std::size_t bp = k.band(p.Y);
  bool in = false;
  for (std::size_t e = k.start[bp]; e < k.start[bp + 1]; ++e) in ^= crosses_right(k.edges[e][0], k.edges[e][1], p);
  return in;
}

bool HeldGround::holds_a_path(const Kept& k, const Path& ring, const GridBox& box) {
  for (std::size_t q = 0; q < k.firsts.size(); ++q)
    if (k.boxes[q].meets(box) && winding(k.firsts[q], ring) != 0) return true;
  return false;
}

bool HeldGround::meets_outline(const Kept& k, const Path& ring, const GridBox& box) const {
  std::vector<GridBox>& sides = scratch_.sides;
  sides.clear();
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) sides.push_back(edge_box(ring[j], ring[i]));
  for (std::size_t e = k.start[k.band(box.y0)]; e < k.start[k.band(box.y1) + 1]; ++e) {
    const auto& [a, b] = k.edges[e];
    const GridBox eb = edge_box(a, b);
    if (!eb.meets(box)) continue;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
      if (sides[i].meets(eb) && meet(a, b, ring[j], ring[i])) return true;
  }
  return false;
}

/// Whether `k` holds `ring` (of box `box`, inside k's) strictly inside: every vertex of the ring
/// inside the outline by the even-odd rule over its band's edges (most rings that are not held
/// have one outside: the cheap test first); no path of the outline near the ring inside it (a hole
/// there would be ground the ring adds); and no edge in the bands of the ring's y-range meeting one
/// of the ring's (which also rules out a vertex on the outline, where the first test may err).
bool HeldGround::inside(const Kept& k, const Path& ring, const GridBox& box) const {
  for (const IntPoint& p : ring)
    if (!point_inside(k, p)) return false;
  return !holds_a_path(k, ring, box) && !meets_outline(k, ring, box);
}

bool HeldGround::holds(const Ring& ring, const RingBox& box) const {
  for (auto k = kept_.rbegin(); k != kept_.rend(); ++k) {
    if (!box.inside(k->extent)) continue;  // then every vertex is in the grid's range
    Path& path = scratch_.path;
    k->grid.to(ring, path);
    const GridBox b = GridBox::of(path);
    if (b.inside(k->box) && inside(*k, path, b)) return true;
  }
  return false;
}

// Trimming. A ring R that no kept outline holds may still have runs of consecutive vertices inside
// one, O. Such a run v_a … v_b, closed by the chord v_b v_a, is a polygon C. Where C lies strictly
// inside O (its vertices inside, none of its edges meeting O's, no path of O starting where C
// winds), the ring R′ that goes along the chord instead of the run differs from R only where C
// winds, inside O: R′ ∪ O = R ∪ O, and the swept path's union, which holds O, is the same set. The
// vertices are dropped, not moved. R′ may cross itself and wind about ground inside O any number
// of times; under the nonzero rule the union's call then counts that ground or not, and O holds it
// either way. So the union orients R′ as R was, not by R′'s own area (HeldGround::trim's result).

bool HeldGround::drop_run(const Kept& k, std::size_t a, std::size_t len) const {
  if (len < 3) return false;
  const Path& path = scratch_.path;
  const std::size_t n = path.size();
  Path& run = scratch_.run;
  run.clear();
  for (std::size_t j = 0; j < len; ++j) run.push_back(path[(a + j) % n]);
  const GridBox b = GridBox::of(run);
  if (!holds_a_path(k, run, b) && !meets_outline(k, run, b)) {
    for (std::size_t j = 1; j + 1 < len; ++j) scratch_.drop[(a + j) % n] = 1;
    return true;
  }
  if (len == 3) return false;
  const std::size_t m = len / 2;  // the halves share the vertex a + m
  const bool first = drop_run(k, a, m + 1);
  return drop_run(k, (a + m) % n, len - m) || first;
}

bool HeldGround::trim_in(const Kept& k, Ring& ring) const {
  const std::size_t n = ring.size();
  Path& path = scratch_.path;
  std::vector<char>& in = scratch_.in;
  path.assign(n, IntPoint{});
  in.assign(n, 0);
  std::size_t inside_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& q = ring[i];
    const RingBox& e = k.extent;  // a vertex inside it is within the grid's range
    if (!(q[0] > e.x0 && q[0] < e.x1 && q[1] > e.y0 && q[1] < e.y1)) continue;
    path[i] = k.grid.to(q);
    inside_count += in[i] = point_inside(k, path[i]);
  }
  if (inside_count < 3 || inside_count == n) return false;  // every vertex inside: for holds() to decide
  std::size_t s = 0;
  while (in[s]) ++s;  // a vertex outside: no run goes past it
  scratch_.drop.assign(n, 0);
  bool any = false;
  for (std::size_t i = 1; i < n;) {
    std::size_t len = 0;
    while (i + len < n && in[(s + i + len) % n]) ++len;
    if (len > 0) any = drop_run(k, (s + i) % n, len) || any;
    i += len + 1;
  }
  if (!any) return false;
  std::size_t w = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!scratch_.drop[i]) ring[w++] = ring[i];
  ring.resize(w);
  return true;
}

int HeldGround::trim(Ring& ring, const RingBox& box) const {
  const int turn = twice_area(ring) >= 0 ? 1 : -1;
  bool any = false;
  for (auto k = kept_.rbegin(); k != kept_.rend(); ++k)
    if (box.meets(k->extent)) any = trim_in(*k, ring) || any;
  return any ? turn : 0;
}

}  // namespace ntrailer::swept_detail
