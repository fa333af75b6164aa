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
    const double dx = std::max(std::max(x0 - x, 0.0), x - x1), dy = std::max(std::max(y0 - y, 0.0), y - y1);
    return dx * dx + dy * dy;
  }
};

/// bg::comparable_distance(p, s) of a point and a segment, its bits: Boost's projected-point strategy
/// (strategies/cartesian/distance_projected_point.hpp) with the squared Pythagoras of its points,
/// written out so that the search's inner loop is a few multiplications (the unit test compares the
/// search with Boost's on every query).
[[gnu::always_inline]] inline double chord_distance2(const Point& p, const Segment& s) {
  const double x1 = s.first.x(), y1 = s.first.y(), x2 = s.second.x(), y2 = s.second.y();
  const double vx = x2 - x1, vy = y2 - y1, wx = p.x() - x1, wy = p.y() - y1;
  const auto squared = [&](double x, double y) {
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
}  // namespace

struct TracedPath::Index {
  double tolerance;
  std::vector<Segment> chords;              // finished chords, in order along the polyline
  std::vector<Box> boxes;                   // box b bounds chords [b·kBlock, (b + 1)·kBlock)
  std::vector<Box> groups;                  // group g bounds boxes [g·kGroup, (g + 1)·kGroup)
  std::vector<Box> quarters;                // quarter q bounds chords [q·kQuarter, (q + 1)·kQuarter)
  std::vector<std::array<double, 2>> open;  // the samples since the last vertex: the growing last chord
  std::size_t hint = 0;                     // the last query's nearest chord: where the path was

  /// The finished chord nearest to p by Boost.Geometry's comparable distance (what an R-tree's
  /// nearest query compares), the lowest index among equals, and that distance; chords.size() when
  /// there is none. Exact: the last query's nearest chord and the next are measured first (the
  /// follower moved on by a sample, so the best is there or close), then a group of boxes, a box or a
  /// quarter of a box is skipped when it is farther than the best chord so far (with a margin for
  /// rounding: a box's distance is never above its chords' but for rounding), so only the few boxes
  /// near the best chord are opened.
  std::pair<std::size_t, double> nearest(const Point& p) {
    if (chords.empty()) return {chords.size(), HUGE_VAL};
    std::size_t best = std::min(hint, chords.size() - 1);
    double best_d = chord_distance2(p, chords[best]), bound = best_d * (1.0 + 1e-9);
    const auto measure = [&](std::size_t i) {
      if (const double d = chord_distance2(p, chords[i]); d < best_d || (d == best_d && i < best))
        best = i, best_d = d, bound = best_d * (1.0 + 1e-9);
    };
    if (best + 1 < chords.size()) measure(best + 1);  // where the follower moves on to
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (groups[g].distance2(p.x(), p.y()) > bound) continue;
      for (std::size_t b = g * kGroup; b < std::min(boxes.size(), (g + 1) * kGroup); ++b) {
        if (boxes[b].distance2(p.x(), p.y()) > bound) continue;
        for (std::size_t q = b * (kBlock / kQuarter); q < std::min(quarters.size(), (b + 1) * (kBlock / kQuarter)); ++q)
          if (quarters[q].distance2(p.x(), p.y()) <= bound)
            for (std::size_t i = q * kQuarter; i < std::min(chords.size(), (q + 1) * kQuarter); ++i) measure(i);
      }
    }
    return {hint = best, best_d};
  }
};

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
  for (Box* box : {&d.groups.back(), &d.boxes.back(), &d.quarters.back()}) box->add(d.chords.back());
  d.open.erase(d.open.begin(), d.open.end() - 2);
}

std::optional<double> TracedPath::abreast_distance(double x, double y) {
  Index& d = *index_;
  if (d.open.size() < 2) return std::nullopt;
  const Point p(x, y);
  const Segment last(Point(d.open.front()[0], d.open.front()[1]), Point(d.open.back()[0], d.open.back()[1]));
  const auto [i, di] = d.nearest(p);
  const bool is_last = i == d.chords.size() || chord_distance2(p, last) < di;
  const Segment& s = is_last ? last : d.chords[i];
  const long index = is_last ? static_cast<long>(d.chords.size()) : static_cast<long>(i);
  const double ax = bg::get<0, 0>(s), ay = bg::get<0, 1>(s);
  const double dx = bg::get<1, 0>(s) - ax, dy = bg::get<1, 1>(s) - ay;
  const double len2 = dx * dx + dy * dy;
  const double u = len2 > 0.0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0.0;  // foot of the perpendicular
  if ((index == 0 && u <= 0.0) || (index == static_cast<long>(d.chords.size()) && u >= 1.0)) return std::nullopt;
  return bg::distance(p, s);
}

}  // namespace ntrailer
