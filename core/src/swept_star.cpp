#include "ntrailer/swept_star.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace ntrailer {
namespace {

using Pt = std::array<double, 2>;  // relative to the centre

struct Vertex {
  double angle;  // pseudo_angle, in (−2, 2]
  Pt p;
  double raw;  // pseudo_angle(p) as computed: angle before the unwrapping (append) and wrapping back (merge)
  double norm;  // |p|: computed once, when the vertex is made, for every merge it takes part in
  Pt u;         // p / |p|
};

/// The angle of p ≠ 0 measured along the unit diamond |x| + |y| = 1, from −2 to 2: a strictly
/// increasing function of atan2(p[1], p[0]) on (−π, π] (the signs of zero as atan2's: (−1, −0) is
/// at −2, (−1, +0) at 2), so it orders the vertices as their polar angles do. It needs one division,
/// atan2 a series (the stars' merges on headland-turn made 35 000 calls, 5·10⁶ instructions).
double pseudo_angle(const Pt& p) {
  const double t = p[1] / (std::abs(p[0]) + std::abs(p[1]));  // in [−1, 1]: the quadrants right of the y axis
  return p[0] >= 0 ? t : std::signbit(p[1]) ? -2 - t : 2 - t;
}

/// The pseudo-angle's half turn and whole turn (π and 2π of the polar angle).
constexpr double kHalfTurn = 2.0, kTurn = 4.0;

/// A vertex of p at angle `raw` (pseudo_angle(p)), with its norm and direction.
Vertex star_vertex(const Pt& p, double raw) {
  const double norm = std::sqrt(p[0] * p[0] + p[1] * p[1]);  // |p| ≪ 10^±150: no overflow or underflow
  return {raw, p, raw, norm, {p[0] / norm, p[1] / norm}};
}
using Outline = std::vector<Vertex>;  // by increasing angle: a polygon star-shaped about the centre

double cross(const Pt& a, const Pt& b) { return a[0] * b[1] - a[1] * b[0]; }
Pt minus(const Pt& a, const Pt& b) { return {a[0] - b[0], a[1] - b[1]}; }


/// Appends v (of angle v.raw), unless it does not advance the angle (a crossing rounded onto or past
/// a neighbour, or back to the first vertex). The angles are unwrapped: past a half turn after the last vertex
/// of a turn.
void append(Outline& o, Vertex v) {
  double a = v.raw;
  if (!o.empty() && a < o.back().angle - kHalfTurn) a += kTurn;
  if (!o.empty() && (a <= o.back().angle || a >= o.front().angle + kTurn)) return;
  v.angle = a;
  o.push_back(v);
}

/// The outline of convex ring r about the centre, into o (cleared first).
void outline_of(const Ring& r, const Pt& centre, Outline& o) {
  o.clear();
  for (const auto& q : r) {
    const Pt p = minus(q, centre);
    const double a = pseudo_angle(p);
    o.push_back(star_vertex(p, a));
  }
  // counter-clockwise about an interior point: the angles increase cyclically from the smallest
  std::rotate(o.begin(), std::min_element(o.begin(), o.end(), [](const Vertex& a, const Vertex& b) { return a.angle < b.angle; }), o.end());
}

/// One vertex of either outline, in the merged angle order.
struct Event {
  double angle;
  int owner;  // 0: a, 1: b
  std::size_t i;
};

bool in_angle_order(const Event& x, const Event& y) { return x.angle < y.angle || (x.angle == y.angle && x.owner < y.owner); }

/// The vertices of both outlines sorted by `in_angle_order`. Each outline's angles rise strictly (outline_of
/// rotates a convex ring to its smallest angle, merge appends only rising ones), so one merge pass
/// gives the sorted order, and as no two events are then equivalent it is std::sort's order; where the
/// pass does not rise strictly (a tie within one outline), std::sort of the events decides, as before.
void star_events(const Outline* const (&o)[2], std::vector<Event>& ev) {
  ev.clear();
  for (std::size_t i = 0, j = 0; i < o[0]->size() || j < o[1]->size();) {
    if (j == o[1]->size() || (i < o[0]->size() && !((*o[1])[j].angle < (*o[0])[i].angle))) ev.push_back({(*o[0])[i].angle, 0, i}), ++i;
    else ev.push_back({(*o[1])[j].angle, 1, j}), ++j;
  }
  if (std::adjacent_find(ev.begin(), ev.end(), [](const Event& x, const Event& y) { return !in_angle_order(x, y); }) == ev.end()) return;
  ev.clear();
  for (int k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < o[k]->size(); ++i) ev.push_back({(*o[k])[i].angle, k, i});
  std::sort(ev.begin(), ev.end(), in_angle_order);
}

/// The line of an outline's edge, from vertex a to the next, b: its direction d = b − a and
/// cross(a, d), computed once per edge for every direction it is measured along.
struct EdgeLine {
  Pt a, d;
  double c;
  /// The distance from the centre along the unit direction u to the line.
  double along(const Pt& u) const { return c / cross(u, d); }
};

EdgeLine edge_line(const Outline& o, std::size_t i) {
  const Pt& a = o[i].p;
  const Pt d = minus(o[i + 1 == o.size() ? 0 : i + 1].p, a);
  return {a, d, cross(a, d)};
}

/// The upper envelope of a and b in polar angle (the outline of their union), into `out` (cleared
/// first); `ev`: a buffer for the events.
void merge(const Outline& a, const Outline& b, Outline& out, std::vector<Event>& ev) {
  const Outline* const o[2] = {&a, &b};
  star_events(o, ev);
  const auto at = [&](const Event& e) -> const Vertex& { return (*o[e.owner])[e.i]; };
  EdgeLine line[2] = {edge_line(a, a.size() - 1), edge_line(b, b.size() - 1)};  // each outline's edge at the current angle
  out.clear();
  double r1[2] = {0.0, 0.0};  // each outline's edge along the last event's u1: this event's u0
  for (std::size_t n = 0; n < ev.size(); ++n) {
    const Event& e = ev[n];
    line[e.owner] = edge_line(*o[e.owner], e.i);
    const Vertex& v = at(e);
    const Pt& u0 = v.u;
    const int other = 1 - e.owner;
    // the other's edge is the one r1 was measured on (only e.owner's moved): the same value
    double r0[2];
    r0[other] = n > 0 ? r1[other] : line[other].along(u0);
    r0[e.owner] = line[e.owner].along(u0);
    // kept unless inside the other's edge; a vertex on it (a shared corner) is kept despite rounding
    if (v.norm >= (1 - 1e-12) * r0[other]) append(out, v);
    // up to the next vertex both outlines are single edges: lines, crossing at most once
    const Pt& u1 = at(ev[n + 1 == ev.size() ? 0 : n + 1]).u;
    r1[0] = line[0].along(u1), r1[1] = line[1].along(u1);
    const double d0 = r0[0] - r0[1];
    const double d1 = r1[0] - r1[1];
    if (!((d0 < 0 && d1 > 0) || (d0 > 0 && d1 < 0))) continue;
    const Pt &da = line[0].d, &db = line[1].d;
    const double t = cross(minus(line[1].a, line[0].a), db) / cross(da, db);
    const Pt x{line[0].a[0] + t * da[0], line[0].a[1] + t * da[1]};
    append(out, star_vertex(x, pseudo_angle(x)));
  }
  // the crossings between the last vertex and the first (unwrapped past a half turn) lead the outline
  const auto wrapped = std::find_if(out.begin(), out.end(), [](const Vertex& v) { return v.angle > kHalfTurn; });
  for (auto v = wrapped; v != out.end(); ++v) v->angle -= kTurn;
  std::rotate(out.begin(), wrapped, out.end());
}

}  // namespace

Ring star_union(std::span<const Ring> convex, std::array<double, 2> centre) {
  Outline env, next, hull;  // buffers for the whole run of merges
  std::vector<Event> ev;
  outline_of(convex.front(), centre, env);
  for (const Ring& r : convex.subspan(1)) {
    outline_of(r, centre, hull);
    merge(env, hull, next, ev);
    std::swap(env, next);
  }
  Ring out;
  for (const Vertex& v : env) out.push_back({v.p[0] + centre[0], v.p[1] + centre[1]});
  return out;
}

}  // namespace ntrailer
