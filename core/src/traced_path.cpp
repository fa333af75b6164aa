#include "ntrailer/traced_path.hpp"

#include <array>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <iterator>
#include <utility>
#include <vector>

#include "ntrailer/chord.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using Point = bg::model::d2::point_xy<double>;
using Segment = bg::model::segment<Point>;
using Value = std::pair<Segment, long>;  // a chord and its index along the polyline
constexpr std::size_t kMaxSkipped = 64;  // a chord skips at most this many samples
}  // namespace

struct TracedPath::Index {
  double tolerance;
  bgi::rtree<Value, bgi::linear<16>> tree;
  std::vector<Value> unindexed;             // finished chords not yet in the tree
  std::vector<std::array<double, 2>> open;  // the samples since the last vertex: the growing last chord
  long chords = 0;                          // finished chords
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
  d.unindexed.push_back({Segment(Point(a[0], a[1]), Point(b[0], b[1])), d.chords++});
  d.open.erase(d.open.begin(), d.open.end() - 2);
}

std::optional<double> TracedPath::abreast_distance(double x, double y) {
  Index& d = *index_;
  if (d.open.size() < 2) return std::nullopt;
  if (!d.unindexed.empty()) {
    d.tree.insert(d.unindexed.begin(), d.unindexed.end());
    d.unindexed.clear();
  }
  const Point p(x, y);
  const Value last{Segment(Point(d.open.front()[0], d.open.front()[1]), Point(d.open.back()[0], d.open.back()[1])), d.chords};
  std::vector<Value> nearest;
  d.tree.query(bgi::nearest(p, 1), std::back_inserter(nearest));
  const Value& v = nearest.empty() || bg::comparable_distance(p, last.first) < bg::comparable_distance(p, nearest.front().first)
                       ? last
                       : nearest.front();
  const Segment& s = v.first;
  const double ax = bg::get<0, 0>(s), ay = bg::get<0, 1>(s);
  const double dx = bg::get<1, 0>(s) - ax, dy = bg::get<1, 1>(s) - ay;
  const double len2 = dx * dx + dy * dy;
  const double u = len2 > 0.0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0.0;  // foot of the perpendicular
  if ((v.second == 0 && u <= 0.0) || (v.second == d.chords && u >= 1.0)) return std::nullopt;
  return bg::distance(p, s);
}

}  // namespace ntrailer
