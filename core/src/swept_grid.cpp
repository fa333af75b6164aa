#include "swept_grid.hpp"

#include <cmath>

namespace ntrailer::swept_detail {

GridBox GridBox::of(const ClipperLib::Path& p) {
  GridBox g{p.front().X, p.front().X, p.front().Y, p.front().Y};
  for (const ClipperLib::IntPoint& q : p) g.x0 = std::min(g.x0, q.X), g.x1 = std::max(g.x1, q.X), g.y0 = std::min(g.y0, q.Y), g.y1 = std::max(g.y1, q.Y);
  return g;
}

RingBox RingBox::of(const Ring& r) {
  RingBox b{r.front()[0], r.front()[0], r.front()[1], r.front()[1]};
  for (const auto& p : r) b.x0 = std::min(b.x0, p[0]), b.x1 = std::max(b.x1, p[0]), b.y0 = std::min(b.y0, p[1]), b.y1 = std::max(b.y1, p[1]);
  return b;
}

void UnionGrid::to(const Ring& ring, ClipperLib::Path& out) const {
  out.clear();
  for (const auto& p : ring) out.push_back(to(p));
}

UnionGrid grid_of(const RingBox& box, int bits) {
  UnionGrid g;
  if (!(box.x0 <= box.x1)) return g;  // no finite vertex
  g.ox = 0.5 * (box.x0 + box.x1), g.oy = 0.5 * (box.y0 + box.y1);
  const double half = 0.5 * std::max(box.x1 - box.x0, box.y1 - box.y0);  // every |x − ox|, |y − oy| ≤ half (up to rounding)
  int e = 0;
  std::frexp(half, &e);  // half < 2^e
  g.scale = half > 0 ? std::ldexp(1.0, bits - e) : 1.0;  // q = 2^(e − bits)
  return g;
}

bool finite(const Ring& r) {
  return std::all_of(r.begin(), r.end(), [](const auto& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); });
}

}  // namespace ntrailer::swept_detail
