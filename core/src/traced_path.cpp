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
constexpr std::size_t kBlock = 16;       // chords per bounding box, boxes per group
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
    const double dx = std::max({x0 - x, 0.0, x - x1}), dy = std::max({y0 - y, 0.0, y - y1});
    return dx * dx + dy * dy;
  }
};
}  // namespace

struct TracedPath::Index {
  double tolerance;
  std::vector<Segment> chords;              // finished chords, in order along the polyline
  std::vector<Box> boxes;                   // box b bounds chords [b·kBlock, (b + 1)·kBlock)
  std::vector<Box> groups;                  // group g bounds boxes [g·kBlock, (g + 1)·kBlock)
  std::vector<Box> quarters;                // quarter q bounds chords [q·kQuarter, (q + 1)·kQuarter)
  std::vector<std::array<double, 2>> open;  // the samples since the last vertex: the growing last chord
  std::size_t hint = 0;                     // the last query's nearest box: where the path was
  // The query's squared distances, measured by nearest_box and reused by nearest: to each group, and
  // to each box of the groups it scanned (scanned[g] = 1).
  std::vector<double> group_d, box_d;
  std::vector<char> scanned;

  /// The box nearest to (x, y) by its squared distance, the lowest index among equals (boxes not
  /// empty). A group's distance is never above its boxes' (min/max and the rounded differences are
  /// monotone), so a group farther than the best box so far holds no better and no equal box
  /// of a lower index than the best: the last query's box, measured first, makes most groups skip.
  std::size_t nearest_box(double x, double y) {
    std::size_t best = std::min(hint, boxes.size() - 1);
    double best_d = boxes[best].distance2(x, y);
    group_d.resize(groups.size()), box_d.resize(boxes.size()), scanned.assign(groups.size(), 0);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if ((group_d[g] = groups[g].distance2(x, y)) > best_d) continue;
      scanned[g] = 1;
      for (std::size_t b = g * kBlock; b < std::min(boxes.size(), (g + 1) * kBlock); ++b)
        if (const double d = box_d[b] = boxes[b].distance2(x, y); d < best_d || (d == best_d && b < best)) best = b, best_d = d;
    }
    return hint = best;
  }

  /// The finished chord nearest to p by Boost.Geometry's comparable distance (what an R-tree's
  /// nearest query compares), and that distance; chords.size() when there is none. Exact: a box is
  /// skipped only when it is farther than the best chord so far (with a margin for rounding), and so
  /// is a group of boxes or a quarter of a box. The nearest box is searched first, then the others in
  /// order; the first chord of the least distance in that order wins.
  std::pair<std::size_t, double> nearest(const Point& p) {
    std::size_t best = chords.size();
    double best_d = HUGE_VAL;
    if (boxes.empty()) return {best, best_d};
    const auto visit = [&](std::size_t b) {  // a box's chords, a quarter skipped as a box is
      for (std::size_t q = b * (kBlock / kQuarter); q < std::min(quarters.size(), (b + 1) * (kBlock / kQuarter)); ++q) {
        if (quarters[q].distance2(p.x(), p.y()) > best_d * (1.0 + 1e-9)) continue;
        for (std::size_t i = q * kQuarter; i < std::min(chords.size(), (q + 1) * kQuarter); ++i)
          if (const double d = bg::comparable_distance(p, chords[i]); d < best_d) best = i, best_d = d;
      }
    };
    const std::size_t first = nearest_box(p.x(), p.y());  // its chords bound the others'
    visit(first);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (group_d[g] > best_d * (1.0 + 1e-9)) continue;
      for (std::size_t b = g * kBlock; b < std::min(boxes.size(), (g + 1) * kBlock); ++b)
        if (b != first && (scanned[g] ? box_d[b] : boxes[b].distance2(p.x(), p.y())) <= best_d * (1.0 + 1e-9)) visit(b);
    }
    return {best, best_d};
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
  if (d.chords.size() % kBlock == 0 && d.boxes.size() % kBlock == 0) d.groups.emplace_back();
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
  const bool is_last = i == d.chords.size() || bg::comparable_distance(p, last) < di;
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
