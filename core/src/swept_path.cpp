#include "ntrailer/swept_path.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point, false>;  // counter-clockwise, closed
using Area = bg::model::multi_polygon<Polygon>;
using Box = bg::model::box<Point>;
using Quad = std::array<std::array<double, 2>, 4>;

/// The union of all quads: merged pairwise, level by level (each union sees two similar sizes).
Area union_of(const std::vector<Quad>& quads) {
  std::vector<Area> level;
  for (const Quad& q : quads) {
    Polygon p;
    for (const auto& c : q) p.outer().emplace_back(c[0], c[1]);
    p.outer().emplace_back(q[0][0], q[0][1]);
    level.push_back(Area{p});
  }
  while (level.size() > 1) {
    std::vector<Area> next;
    for (std::size_t i = 0; i + 1 < level.size(); i += 2) {
      Area u;
      bg::union_(level[i], level[i + 1], u);
      next.push_back(std::move(u));
    }
    if (level.size() % 2) next.push_back(std::move(level.back()));
    level = std::move(next);
  }
  return level.empty() ? Area{} : level.front();
}

/// The interval of s where p + s n lies inside the convex counter-clockwise quad q (empty: lo > hi).
std::pair<double, double> clip(const Quad& q, double px, double py, double nx, double ny) {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const auto& a = q[i];
    const auto& b = q[(i + 1) % 4];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double c0 = ex * (py - a[1]) - ey * (px - a[0]), c1 = ex * ny - ey * nx;  // c0 + s c1 ≥ 0 inside
    if (c1 > 0) lo = std::max(lo, -c0 / c1);
    else if (c1 < 0) hi = std::min(hi, -c0 / c1);
    else if (c0 < 0) return {1.0, -1.0};
  }
  return {lo, hi};
}

/// The length of the piece of the union of `intervals` that holds s = 0, or of the piece nearest to it.
double piece_at_zero(std::vector<std::pair<double, double>>& intervals) {
  std::sort(intervals.begin(), intervals.end());
  double best = 0.0, best_gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < intervals.size();) {
    double lo = intervals[i].first, hi = intervals[i].second;
    for (++i; i < intervals.size() && intervals[i].first <= hi; ++i) hi = std::max(hi, intervals[i].second);
    const double gap = lo > 0 ? lo : hi < 0 ? -hi : 0.0;
    if (gap < best_gap) best_gap = gap, best = hi - lo;
  }
  return best;
}

}  // namespace

SweptPath::SweptPath(const Plant& plant, Footprint footprint, long every)
    : plant_(plant), footprint_(std::move(footprint)), every_(every), reach_(0.0) {
  for (double L : plant.lengths()) reach_ += L;
  for (int i = 0; i < footprint_.segments(); ++i)
    reach_ += footprint_.front[i] + footprint_.rear[i] + footprint_.width[i];
}

std::optional<LoopStop> SweptPath::on_sample(const LoopState& s) {
  if (s.k() % every_ != 0) return std::nullopt;
  const std::vector<Posture<double>> seg = plant_.segments(s.continuous());
  for (int i = 0; i < footprint_.segments(); ++i) quads_.push_back(footprint_corners(footprint_, i, seg[i]));
  reference_.push_back(s.reference().q);
  return std::nullopt;
}

void SweptPath::finish(RunSummary& out) const {
  out.swept_area = bg::area(union_of(quads_));
  bgi::rtree<std::pair<Box, std::size_t>, bgi::quadratic<16>> boxes;
  for (std::size_t i = 0; i < quads_.size(); ++i) {
    Box b(Point(quads_[i][0][0], quads_[i][0][1]), Point(quads_[i][0][0], quads_[i][0][1]));
    for (const auto& c : quads_[i]) bg::expand(b, Point(c[0], c[1]));
    boxes.insert({b, i});
  }
  double width = 0.0;
  std::vector<std::pair<Box, std::size_t>> hits;
  std::vector<std::pair<double, double>> intervals;
  for (const Posture<double>& r : reference_) {
    const double nx = -std::sin(r.theta), ny = std::cos(r.theta);  // the reference's left normal
    Box line(Point(r.x - reach_ * std::abs(nx), r.y - reach_ * std::abs(ny)),
             Point(r.x + reach_ * std::abs(nx), r.y + reach_ * std::abs(ny)));
    hits.clear();
    boxes.query(bgi::intersects(line), std::back_inserter(hits));
    intervals.clear();
    for (const auto& h : hits) {
      auto [lo, hi] = clip(quads_[h.second], r.x, r.y, nx, ny);
      lo = std::max(lo, -reach_), hi = std::min(hi, reach_);
      if (lo <= hi) intervals.emplace_back(lo, hi);
    }
    width = std::max(width, piece_at_zero(intervals));
  }
  out.swept_width_max = width;
}

}  // namespace ntrailer
