#include "ntrailer/traced_path.hpp"

#include <algorithm>
#include <array>
#include <boost/geometry.hpp>
#include <cmath>
#include <utility>
#include <vector>

#include "ntrailer/chord.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Segment = bg::model::segment<Point>;
constexpr std::size_t kMaxSkipped = 64;  // a chord skips at most this many samples
constexpr std::size_t kBlock = 16;       // chords per bounding box
constexpr std::size_t kGroup = 8;        // boxes per group
constexpr std::size_t kQuarter = 4;      // chords per quarter box

struct Box {
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
  void add(const Segment& s) {
    for (const Point& q : {s.first, s.second}) {
      x0 = std::min(x0, q.x()), y0 = std::min(y0, q.y()), x1 = std::max(x1, q.x()), y1 = std::max(y1, q.y());
    }
  }
  /// The squared distance from (x, y) to the box.
  double distance2(double x, double y) const {
    const double dx = std::max(x - x1, std::max(0.0, x0 - x)), dy = std::max(y - y1, std::max(0.0, y0 - y));
    return dx * dx + dy * dy;
  }
};

/// bg::comparable_distance(p, s) of a point and a segment, its bits: Boost's projected-point strategy
/// (strategies/cartesian/distance_projected_point.hpp) with the squared Pythagoras of its points,
/// written out so that the search's inner loop is a few multiplications (the unit test compares the
/// search with Boost's on every query); `near` is set to the segment's point it measured to.
[[gnu::always_inline]] inline double chord_distance2(const Point& p, const Segment& s, std::array<double, 2>& near) {
  const double x1 = s.first.x(), y1 = s.first.y(), x2 = s.second.x(), y2 = s.second.y();
  const double vx = x2 - x1, vy = y2 - y1, wx = p.x() - x1, wy = p.y() - y1;
  const auto squared = [&](double x, double y) {
    near = {x, y};
    const double dy = p.y() - y, dx = p.x() - x;
    return dy * dy + dx * dx;  // compute_pythagoras<2>: the last coordinate first (+ 0 changes no bit)
  };
  const double c1 = wx * vx + wy * vy;
  if (c1 <= 0.0) return squared(x1, y1);
  const double c2 = vx * vx + vy * vy;
  if (c2 <= c1) return squared(x2, y2);
  const double b = c1 / c2;
  return squared(x1 + vx * b, y1 + vy * b);
}

[[gnu::always_inline]] inline double chord_distance2(const Point& p, const Segment& s) {
  std::array<double, 2> near;
  return chord_distance2(p, s, near);
}

/// A lower bound on a chord's distance from any point p, g·p − h: the chord lies in the half-plane
/// g·x ≤ h behind its point n nearest to an earlier query point q (g the unit vector from n to q,
/// h = g·n; a distance to a convex set is convex in the point, and this is its tangent at q). Its
/// rounding: n is within ~10⁻¹⁵ S of the exact nearest point (S: 1 + every chord's and query's
/// largest |coordinate|, `margin` ≥ 10⁻⁹ S), which tilts g by that over d, and the chord and a later
/// query lie within 4S of n, so the bound is within ~4·10⁻¹⁵ S²/d of a true one: kept only where
/// d ≥ 10⁵ margin (within 4·10⁻¹¹ S, 4 % of the margin); nearer, the bound is 0.
struct ChordBound {
  double gx = 0.0, gy = 0.0, h = HUGE_VAL;  // never measured: −∞
  double at(double px, double py) const { return gx * px + gy * py - h; }
  void set(const Point& q, const std::array<double, 2>& n, double d2, double margin) {
    const double d = std::sqrt(d2);
    if (!(d >= 1e5 * margin)) return void(*this = {0.0, 0.0, 0.0});
    gx = (q.x() - n[0]) / d, gy = (q.y() - n[1]) / d, h = gx * n[0] + gy * n[1];
  }
};

/// A box with a lower bound on its distance from later query points: its distance when last
/// measured plus the length the query point had travelled then (a distance is 1-Lipschitz in the
/// point, so the box is at least `lb` − travel from a later one); −∞ when never measured or grown.
struct TraceNode : Box {
  double lb = -HUGE_VAL;
};
}  // namespace

struct TracedPath::Index {
  double tolerance;
  std::vector<Segment> chords;              // finished chords, in order along the polyline
  std::vector<ChordBound> bounds;           // per chord: its lower bound from its last measurement
  std::vector<TraceNode> boxes;                  // box b bounds chords [b·kBlock, (b + 1)·kBlock)
  std::vector<TraceNode> groups;                 // group g bounds boxes [g·kGroup, (g + 1)·kGroup)
  std::vector<TraceNode> quarters;               // quarter q bounds chords [q·kQuarter, (q + 1)·kQuarter)
  std::vector<std::array<double, 2>> open;  // the samples since the last vertex: the growing last chord
  std::size_t hint = 0;                     // where the path was: a recent query's nearest chord
  double scale = 0.0;  // the largest |coordinate| of a chord or a query: the bounds' rounding
  double travel = 0.0;                      // the searched query points' path length so far, rounded up
  std::size_t queries = 0;                  // the sums in travel (its rounding grows with them)
  std::optional<Point> last_query;

  std::pair<std::size_t, double> nearest(const Point& p);
  bool within(const Point& p, double last_d2, double floor);
  std::optional<double> abreast(const Point& p, const Segment& last, double last_d2);
};

/// Whether p is certainly within `floor` of the polyline: some chord's comparable distance (or the
/// last chord's, `last_d2`) has a √ ≤ floor. nearest() returns the least of the same values and
/// abreast_distance the √ of it or of last_d2 (a correctly rounded √ is monotone), so its distance
/// is ≤ floor then. Measures the hint and up to kWalk chords after it, as long as each is no farther
/// than the one before (the follower moves on along the path), and leaves the hint at the last.
bool TracedPath::Index::within(const Point& p, double last_d2, double floor) {
  constexpr std::size_t kWalk = 4;
  double best = last_d2;
  if (!chords.empty()) {
    std::size_t h = std::min(hint, chords.size() - 1);
    double d = chord_distance2(p, chords[h]);
    for (std::size_t end = std::min(chords.size(), h + 1 + kWalk); h + 1 < end;) {
      const double next = chord_distance2(p, chords[h + 1]);
      if (!(next <= d)) break;
      d = next, ++h;
    }
    hint = h;
    best = std::min(best, d);  // a NaN d: best stays last_d2
  }
  return std::sqrt(best) <= floor;  // NaN: false
}

/// The finished chord nearest to p by Boost.Geometry's comparable distance (what an R-tree's
/// nearest query compares), the lowest index among equals, and that distance; chords.size() when
/// there is none. Exact: the last query's nearest chord and the next are measured first (the
/// follower moved on by a sample, so the best is there or close), then a group of boxes, a box, a
/// quarter of a box or a chord is skipped when its lower bound is beyond the best chord so far (with
/// a margin for rounding): a node's (TraceNode) or a chord's (ChordBound) carried from the query that
/// last measured it, else a node's distance measured now (a box's distance is never above its
/// chords' but for rounding).
std::pair<std::size_t, double> TracedPath::Index::nearest(const Point& p) {
  if (chords.empty()) return {chords.size(), HUGE_VAL};
  const double px = p.x(), py = p.y();
  // a query that is not finite is NaN from every chord (the search below would find the same); it
  // leaves the state alone, so the travel, the nodes' and the chords' bounds keep pruning after it
  if (!(std::isfinite(px) && std::isfinite(py))) return {hint = std::min(hint, chords.size() - 1), std::nan("")};
  if (last_query) {
    const double dx = px - last_query->x(), dy = py - last_query->y();
    travel += std::sqrt(dx * dx + dy * dy) * (1.0 + 1e-12);
    ++queries;
  }
  last_query = p;
  const double t = travel;
  scale = std::max({scale, std::abs(px), std::abs(py)});
  // The bounds' rounding: a chord's ~10⁻¹⁵ of the coordinates' scale, a node's also of the travel
  // (its sum rounded at each query, by ≤ 1.1·10⁻¹⁶ of it, so by ≤ 1.1·10⁻¹⁶ · queries · t in all);
  // the margins are 10⁻⁹ of them, the travel's grown with the number of queries.
  const double margin = 1e-9 * (1.0 + scale), node_margin = margin + (1e-9 + 1.2e-16 * static_cast<double>(queries)) * t;
  const std::size_t nc = chords.size(), nq = quarters.size(), nb = boxes.size(), ng = groups.size();
  const std::size_t first = std::min(hint, nc - 1);
  std::size_t best = first;
  // reach: of a chord's bound; node_reach: of a node's (its travel added)
  double best_d, bound, reach, node_reach;
  const auto take = [&](std::size_t i, double d) {
    best = i, best_d = d, bound = best_d * (1.0 + 1e-9), reach = std::sqrt(bound) + margin;
    node_reach = std::sqrt(bound) + node_margin + t;
  };
  const auto distance = [&](std::size_t i) {  // measured now, its bound renewed
    std::array<double, 2> n;
    const double d = chord_distance2(p, chords[i], n);
    bounds[i].set(p, n, d, margin);
    return d;
  };
  const auto measure = [&](std::size_t i) {
    if (const double d = distance(i); d < best_d || (d == best_d && i < best)) take(i, d);
  };
  take(first, distance(first));  // whatever it is
  const auto near = [&](TraceNode& node) {  // whether the node may hold a chord as near as the best
    if (node.lb > node_reach) return false;
    const double d = node.distance2(px, py);
    node.lb = std::sqrt(d) + t;
    return d <= bound;
  };
  if (first + 1 < nc) measure(first + 1);  // where the follower moves on to
  for (std::size_t g = 0; g < ng; ++g) {
    if (!near(groups[g])) continue;
    for (std::size_t b = g * kGroup, b_end = std::min(nb, b + kGroup); b < b_end; ++b) {
      if (!near(boxes[b])) continue;
      for (std::size_t q = b * (kBlock / kQuarter), q_end = std::min(nq, q + kBlock / kQuarter); q < q_end; ++q) {
        if (!near(quarters[q])) continue;
        for (std::size_t i = q * kQuarter, i_end = std::min(nc, i + kQuarter); i < i_end; ++i)
          if (!(bounds[i].at(px, py) > reach) && i != first && i != first + 1) measure(i);  // NaN: measured
      }
    }
  }
  return {hint = best, best_d};
}

TracedPath::TracedPath(double tolerance) : index_(std::make_unique<Index>()) { index_->tolerance = tolerance; }
TracedPath::~TracedPath() = default;
TracedPath::TracedPath(TracedPath&&) noexcept = default;
TracedPath& TracedPath::operator=(TracedPath&&) noexcept = default;

void TracedPath::append(double x, double y) {
  Index& d = *index_;
  d.open.push_back({x, y});
  if (d.open.size() <= 2 || (d.open.size() <= kMaxSkipped + 2 && chord_holds(d.open, d.tolerance))) return;
  // The chord to (x, y) would leave a sample too far: the chord to the previous sample is finished.
  const auto& a = d.open.front();
  const auto& b = d.open[d.open.size() - 2];
  if (d.chords.size() % kBlock == 0 && d.boxes.size() % kGroup == 0) d.groups.emplace_back();
  if (d.chords.size() % kBlock == 0) d.boxes.emplace_back();
  if (d.chords.size() % kQuarter == 0) d.quarters.emplace_back();
  d.chords.emplace_back(Point(a[0], a[1]), Point(b[0], b[1]));
  d.bounds.emplace_back();
  d.scale = std::max({d.scale, std::abs(a[0]), std::abs(a[1]), std::abs(b[0]), std::abs(b[1])});
  for (TraceNode* node : {&d.groups.back(), &d.boxes.back(), &d.quarters.back()}) node->add(d.chords.back()), node->lb = -HUGE_VAL;
  d.open.erase(d.open.begin(), d.open.end() - 2);
}

namespace {
Segment last_chord(const std::vector<std::array<double, 2>>& open) {
  return Segment(Point(open.front()[0], open.front()[1]), Point(open.back()[0], open.back()[1]));
}
}  // namespace

std::optional<double> TracedPath::abreast_distance_beyond(double x, double y, double floor) {
  Index& d = *index_;
  if (d.open.size() < 2) return std::nullopt;
  const Point p(x, y);
  const Segment last = last_chord(d.open);
  const double dl = chord_distance2(p, last);  // measured once, for the test and the search
  if (d.within(p, dl, floor)) return std::nullopt;
  const std::optional<double> r = d.abreast(p, last, dl);
  return r && *r > floor ? r : std::nullopt;
}

std::optional<double> TracedPath::abreast_distance(double x, double y) {
  Index& d = *index_;
  if (d.open.size() < 2) return std::nullopt;
  const Point p(x, y);
  const Segment last = last_chord(d.open);
  return d.abreast(p, last, chord_distance2(p, last));
}

/// abreast_distance of p, given the growing last chord `last` and p's comparable distance to it.
std::optional<double> TracedPath::Index::abreast(const Point& p, const Segment& last, double dl) {
  const double x = p.x(), y = p.y();
  const auto [i, di] = nearest(p);
  const bool is_last = i == chords.size() || dl < di;
  const std::size_t index = is_last ? chords.size() : i;
  if (index == 0 || is_last) {  // the first or the last chord: abreast only inside it
    const Segment& s = is_last ? last : chords[i];
    const double ax = bg::get<0, 0>(s), ay = bg::get<0, 1>(s);
    const double dx = bg::get<1, 0>(s) - ax, dy = bg::get<1, 1>(s) - ay;
    const double len2 = dx * dx + dy * dy;
    const double u = len2 > 0.0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0.0;  // foot of the perpendicular
    if ((index == 0 && u <= 0.0) || (is_last && u >= 1.0)) return std::nullopt;
  }
  return std::sqrt(is_last ? dl : di);  // bg::distance(p, s): the same projected point's √ (Boost's pythagoras)
}

}  // namespace ntrailer
