#include "ntrailer/swept_width.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>

#include "ntrailer/edge_grid.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
using Point = swept::Point;
using Polygon = swept::Polygon;  // counter-clockwise, closed
using Area = swept::Area;

/// f(ring) for every ring of the area: each polygon's outer ring, then its holes.
template <class F>
void each_ring(const Area& area, F&& f) {
  for (const Polygon& p : area) {
    f(p.outer());
    for (const auto& hole : p.inners()) f(hole);
  }
}

/// Every edge of the area's rings (outer and holes), filed in a grid; the list reserved at its
/// size (a ring of n points, closed, has n − 1 edges), so it grows without copies.
EdgeGrid edges_of(const Area& area) {
  std::size_t n = 0;
  each_ring(area, [&](const auto& ring) { n += ring.empty() ? 0 : ring.size() - 1; });
  std::vector<EdgeGrid::Edge> edges;
  edges.reserve(n);
  each_ring(area, [&](const auto& ring) {
    for (std::size_t k = 0; k + 1 < ring.size(); ++k) edges.push_back({ring[k].x(), ring[k].y(), ring[k + 1].x(), ring[k + 1].y()});
  });
  return EdgeGrid(std::move(edges));
}

/// The boundary's edges and the caller's buffers for the queries of one run's width.
struct Probe {
  const EdgeGrid& grid;
  EdgeGrid::Scratch scratch;
  std::vector<const EdgeGrid::Edge*> hits;  // the grid's candidates, tested exactly here
  std::vector<double> s;                    // crossings along a normal line
};

/// The number of times the segment (p, q) crosses the boundary (half-open at the vertices): over
/// the grid's candidates, or the edges of the one cell they are when the step lies in one (p's and
/// q's EdgeGrid::solid_cell, cp and cq, the same: EdgeGrid::in_one_cell, the same edges, so the
/// same count).
std::size_t crossings_between(Probe& probe, const Point& p, const Point& q, std::ptrdiff_t cp, std::ptrdiff_t cq) {
  const bool one = cp >= 0 && cp == cq;
  if (!one) probe.grid.candidates(p.x(), p.y(), q.x(), q.y(), probe.scratch, probe.hits);
  const double nx = q.x() - p.x(), ny = q.y() - p.y();
  std::size_t n = 0;
  const auto count = [&](const EdgeGrid::Edge& e) {
    const double sa = nx * (e[1] - p.y()) - ny * (e[0] - p.x());
    const double sb = nx * (e[3] - p.y()) - ny * (e[2] - p.x());
    if ((sa >= 0) == (sb >= 0)) return;  // e's ends on one side of the line of (p, q)
    const double t = sa / (sa - sb);     // where e meets that line, along e
    const double x = e[0] + t * (e[2] - e[0]) - p.x();
    const double y = e[1] + t * (e[3] - e[1]) - p.y();
    const double u = (x * nx + y * ny) / (nx * nx + ny * ny);  // and along (p, q)
    if (u >= 0 && u < 1) ++n;
  };
  if (one)
    for (const std::uint32_t k : probe.grid.cell(cp)) count(probe.grid.edges()[k]);
  else
    for (const EdgeGrid::Edge* e : probe.hits) count(*e);
  return n;
}

/// Where edge e crosses the normal line p + s n, if it does: s = c (half-open: a vertex on the line
/// counts once).
bool crossing(const EdgeGrid::Edge& e, const Point& p, double nx, double ny, double& c) {
  const double ax = e[0] - p.x(), ay = e[1] - p.y();
  const double bx = e[2] - p.x(), by = e[3] - p.y();
  const double sa = nx * ay - ny * ax, sb = nx * by - ny * bx;  // sides of the line
  if ((sa >= 0) == (sb >= 0)) return false;
  const double t = sa / (sa - sb);
  c = (ax + t * (bx - ax)) * nx + (ay + t * (by - ay)) * ny;
  return true;
}

/// The edges (indices into the grid's) whose crossings bounded the last measured normal line on
/// each side of its reference point: l's below (s ≤ 0) and h's above (s > 0), −1 for none.
struct Track {
  std::ptrdiff_t low = -1, high = -1;
};

/// The normal line p + s n of one reference sample inside the swept area against it: the length of
/// the piece of the line inside the area that holds p, [l, h], l the last crossing of the boundary at
/// s ≤ 0 and h the first at s > 0 (±reach when there is none within reach): the two that
/// width_outside's doubling windows would close on for this p (the same bits). The crossings are
/// looked up cell by cell outward from p on each side (EdgeGrid::walk) until one lies within the
/// cells walked: every edge that crosses the walked part is among them, so none nearer is missed.
/// `track` gets the edges of l and h.
double width_inside(Probe& probe, const Point& p, double nx, double ny, double reach, Track& track) {
  double l = -HUGE_VAL, h = HUGE_VAL;
  const EdgeGrid::Edge* first = probe.grid.edges().data();
  track = {};
  const auto visit = [&](const EdgeGrid::Edge& e) {
    if (double c; crossing(e, p, nx, ny, c)) {
      if (c > 0) {
        if (c < h) h = c, track.high = &e - first;
      } else if (c > l) {
        l = c, track.low = &e - first;
      }
    }
  };
  probe.grid.begin(probe.scratch);
  probe.grid.walk(p.x(), p.y(), nx, ny, reach, probe.scratch, visit, [&](double t) { return h <= t; });
  probe.grid.walk(p.x(), p.y(), -nx, -ny, reach, probe.scratch, visit, [&](double t) { return l >= -t; });
  return std::min(h, reach) - std::max(l, -reach);
}

/// The normal line p + s n of one reference sample outside the swept area against it: the length of
/// the piece of the line inside the area nearest to p, within |s| ≤ reach (0 when the first window
/// holds no crossing). The boundary crossings are looked up in a window |s| ≤ a that doubles until
/// the piece closes inside it (or a = reach).
double width_outside(Probe& probe, const Point& p, double nx, double ny, double a, double reach) {
  std::vector<double>& s = probe.s;
  for (;; a = std::min(2 * a, reach)) {
    probe.grid.candidates(p.x() - a * nx, p.y() - a * ny, p.x() + a * nx, p.y() + a * ny, probe.scratch, probe.hits);
    s.clear();
    for (const EdgeGrid::Edge* e : probe.hits)
      if (double c; crossing(*e, p, nx, ny, c) && std::abs(c) <= a) s.push_back(c);
    std::sort(s.begin(), s.end());
    const auto up = std::upper_bound(s.begin(), s.end(), 0.0);  // the first crossing above p
    const std::size_t above = static_cast<std::size_t>(s.end() - up), below = s.size() - above;
    // the nearer of [first above, second above] and [second below, first below]
    const double gap_up = above ? *up : a, gap_down = below ? -*(up - 1) : a;
    double lo, hi;
    if (gap_up <= gap_down) lo = gap_up, hi = above >= 2 ? *(up + 1) : a;
    else hi = -gap_down, lo = below >= 2 ? *(up - 2) : -a;
    if (lo >= a || hi <= -a) lo = hi = 0.0;  // nothing inside the window
    const bool open = (lo <= -a || hi >= a) && a < reach;
    if (!open) return hi - lo;
  }
}

/// Whether edge k or its neighbour in the edge list (k ± 1: mostly the ring's next edge, the line
/// having moved past a shared vertex; any crossing on the asked side is a valid bound) crosses
/// the normal line p + s n above p (s > 0) or, with `above` false, at or below it: its crossing
/// into c and k becomes that edge; k = −1 when none does (or k was −1).
bool crossed(const EdgeGrid& grid, std::ptrdiff_t& k, const Point& p, double nx, double ny, bool above, double& c) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(grid.edges().size());
  for (const std::ptrdiff_t i : {k, k + 1, k - 1})
    if (k >= 0 && i >= 0 && i < n && crossing(grid.edges()[i], p, nx, ny, c) && (c > 0) == above) return k = i, true;
  k = -1;
  return false;
}

/// An upper bound of width_inside(p, n), exact in floating point: every crossing above p is at
/// least width_inside's h (the first one, computed by the same expression), every one at or below
/// at most its l, and min(·, reach), max(·, −reach) and the difference are monotone; a side
/// without such a crossing among the tracked edges is bounded by ±reach.
double bound(const EdgeGrid& grid, Track& track, const Point& p, double nx, double ny, double reach) {
  double c = 0.0;
  const double hi = crossed(grid, track.high, p, nx, ny, true, c) ? std::min(c, reach) : reach;
  const double lo = crossed(grid, track.low, p, nx, ny, false, c) ? std::max(c, -reach) : -reach;
  return hi - lo;
}

/// A reference sample as a width station: its point, the reference's left normal there, and
/// whether it lies inside the area.
struct Station {
  Point p;
  double nx, ny;
  bool inside;
};

Station station(const Posture<double>& r, bool inside) { return {Point(r.x, r.y), -std::sin(r.theta), std::cos(r.theta), inside}; }

/// The reference samples in time order: sample j is blocks[j / kBlock][j % kBlock] (swept_width.hpp).
struct Samples {
  std::span<const std::unique_ptr<SweptWidth::Block>> blocks;
  std::size_t size;

  /// f(j, sample j) for j = 0 … size − 1.
  template <class F>
  void each(F&& f) const {
    for (std::size_t b = 0, j = 0; j < size; ++b)
      for (std::size_t i = 0; i < SweptWidth::kBlock && j < size; ++i, ++j) f(j, (*blocks[b])[i]);
  }
};

/// The first pass's stride (seeds the max for the bound of the second, which skips a station whose
/// bound is at most the max so far: those cannot raise it, so the max is the same value).
constexpr std::size_t kSeedStride = 64;

/// The max over the stations of their width (width_inside or width_outside). Exact: a station is
/// skipped only where bound() shows it cannot exceed the max of stations measured before it. Two
/// passes over the samples, no station kept: the first follows whether each lies inside the area
/// (q̄_t(t_0) by bg::within, the later ones from sample to sample by the parity of the crossings
/// between them: one bit a sample) and measures every kSeedStride-th; the second measures the rest
/// where their bound does not rule them out (each station at most once).
double width_max(const Area& area, const Samples& reference, double window, double reach) {
  const EdgeGrid edges = edges_of(area);
  Probe probe{edges, {}, {}, {}};
  const auto measure = [&](const Station& s, Track& track) {
    if (s.inside) return width_inside(probe, s.p, s.nx, s.ny, reach, track);
    track = {};
    return width_outside(probe, s.p, s.nx, s.ny, std::min(window, reach), reach);
  };
  std::vector<std::uint64_t> inside((reference.size + 63) / 64);  // sample j's bit: j % 64 of word j / 64
  double width = 0.0;
  Track track;
  Point last(0.0, 0.0);
  std::ptrdiff_t last_cell = -1;
  bool in = false;
  reference.each([&](std::size_t j, const Posture<double>& r) {
    const Point p(r.x, r.y);
    const std::ptrdiff_t cell = edges.solid_cell(r.x, r.y);
    in = j == 0 ? bg::within(p, area) : in != (crossings_between(probe, last, p, last_cell, cell) % 2 == 1);
    last = p, last_cell = cell;
    inside[j / 64] |= std::uint64_t{in} << (j % 64);
    if (j % kSeedStride == 0) width = std::max(width, measure(station(r, in), track));
  });
  track = {};
  reference.each([&](std::size_t j, const Posture<double>& r) {
    if (j % kSeedStride == 0) return;  // a seed: measured in the first pass
    const Station s = station(r, (inside[j / 64] >> (j % 64)) & 1);
    if (!s.inside || bound(edges, track, s.p, s.nx, s.ny, reach) > width) width = std::max(width, measure(s, track));
  });
  return width;
}

}  // namespace

void SweptWidth::add(const Posture<double>& reference) {
  if (next_ == end_) {
    blocks_.push_back(std::make_unique<Block>());
    next_ = blocks_.back()->data(), end_ = next_ + kBlock;
  }
  *next_++ = reference;
}

double SweptWidth::max(const swept::Area& area, double window, double reach) const {
  const std::size_t size = blocks_.empty() ? 0 : (blocks_.size() - 1) * kBlock + static_cast<std::size_t>(next_ - blocks_.back()->data());
  return width_max(area, Samples{blocks_, size}, window, reach);
}

}  // namespace ntrailer
