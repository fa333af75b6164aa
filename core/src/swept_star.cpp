#include "ntrailer/swept_star.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace ntrailer {
namespace {

using Pt = std::array<double, 2>;  // relative to the centre

struct Vertex {
  double angle;  // atan2, in (−π, π]
  Pt p;
  double raw;  // atan2(p) as computed: angle before the unwrapping (append) and wrapping back (merge)
};
using Outline = std::vector<Vertex>;  // by increasing angle: a polygon star-shaped about the centre

double cross(const Pt& a, const Pt& b) { return a[0] * b[1] - a[1] * b[0]; }
Pt minus(const Pt& a, const Pt& b) { return {a[0] - b[0], a[1] - b[1]}; }

/// The distance from the centre along the unit direction u to the line through a and b.
double radius(const Pt& a, const Pt& b, const Pt& u) {
  const Pt d = minus(b, a);
  return cross(a, d) / cross(u, d);
}

/// Appends p, of atan2(p) = raw, unless it does not advance the angle (a crossing rounded onto or past
/// a neighbour, or back to the first vertex). The angles are unwrapped: past π after the last vertex
/// of a turn.
void append(Outline& o, const Pt& p, double raw) {
  double a = raw;
  if (!o.empty() && a < o.back().angle - std::numbers::pi) a += 2 * std::numbers::pi;
  if (!o.empty() && (a <= o.back().angle || a >= o.front().angle + 2 * std::numbers::pi)) return;
  o.push_back({a, p, raw});
}

Outline outline_of(const Ring& r, const Pt& centre) {
  Outline o;
  for (const auto& q : r) {
    const Pt p = minus(q, centre);
    const double a = std::atan2(p[1], p[0]);
    o.push_back({a, p, a});
  }
  // counter-clockwise about an interior point: the angles increase cyclically from the smallest
  std::rotate(o.begin(), std::min_element(o.begin(), o.end(), [](const Vertex& a, const Vertex& b) { return a.angle < b.angle; }), o.end());
  return o;
}

/// One vertex of either outline, in the merged angle order.
struct Event {
  double angle;
  int owner;  // 0: a, 1: b
  std::size_t i;
  double norm = 0.0;  // |p| of the vertex
  Pt u{};             // p / |p|
};

/// The upper envelope of a and b in polar angle (the outline of their union).
Outline merge(const Outline& a, const Outline& b) {
  const Outline* o[2] = {&a, &b};
  std::vector<Event> ev;
  ev.reserve(a.size() + b.size());
  for (int k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < o[k]->size(); ++i) ev.push_back({(*o[k])[i].angle, k, i});
  std::sort(ev.begin(), ev.end(), [](const Event& x, const Event& y) { return x.angle < y.angle || (x.angle == y.angle && x.owner < y.owner); });
  for (Event& e : ev) {  // each vertex's norm and direction once (they were computed twice and thrice)
    const Pt& p = (*o[e.owner])[e.i].p;
    e.norm = std::hypot(p[0], p[1]);
    e.u = {p[0] / e.norm, p[1] / e.norm};
  }
  std::size_t edge[2] = {a.size() - 1, b.size() - 1};  // each outline's edge at the current angle: from vertex edge[k]
  const auto from = [&](int k) { return (*o[k])[edge[k]].p; };
  const auto to = [&](int k) { return (*o[k])[(edge[k] + 1) % o[k]->size()].p; };
  Outline out;
  for (std::size_t n = 0; n < ev.size(); ++n) {
    const Event& e = ev[n];
    edge[e.owner] = e.i;
    const Vertex& v = (*o[e.owner])[e.i];
    const Pt& u0 = e.u;
    const int other = 1 - e.owner;
    // kept unless inside the other's edge; a vertex on it (a shared corner) is kept despite rounding
    if (e.norm >= (1 - 1e-12) * radius(from(other), to(other), u0)) append(out, v.p, v.raw);
    // up to the next vertex both outlines are single edges: lines, crossing at most once
    const Pt& u1 = ev[(n + 1) % ev.size()].u;
    const double d0 = radius(from(0), to(0), u0) - radius(from(1), to(1), u0);
    const double d1 = radius(from(0), to(0), u1) - radius(from(1), to(1), u1);
    if (!((d0 < 0 && d1 > 0) || (d0 > 0 && d1 < 0))) continue;
    const Pt da = minus(to(0), from(0)), db = minus(to(1), from(1));
    const double t = cross(minus(from(1), from(0)), db) / cross(da, db);
    const Pt x{from(0)[0] + t * da[0], from(0)[1] + t * da[1]};
    append(out, x, std::atan2(x[1], x[0]));
  }
  // the crossings between the last vertex and the first (unwrapped past π) lead the outline
  const auto wrapped = std::find_if(out.begin(), out.end(), [](const Vertex& v) { return v.angle > std::numbers::pi; });
  for (auto v = wrapped; v != out.end(); ++v) v->angle -= 2 * std::numbers::pi;
  std::rotate(out.begin(), wrapped, out.end());
  return out;
}

}  // namespace

Ring star_union(std::span<const Ring> convex, std::array<double, 2> centre) {
  Outline env = outline_of(convex.front(), centre);
  for (const Ring& r : convex.subspan(1)) env = merge(env, outline_of(r, centre));
  Ring out;
  for (const Vertex& v : env) out.push_back({v.p[0] + centre[0], v.p[1] + centre[1]});
  return out;
}

}  // namespace ntrailer
