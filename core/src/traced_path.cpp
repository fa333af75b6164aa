#include "ntrailer/traced_path.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <iterator>
#include <utility>
#include <vector>

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using Point = bg::model::d2::point_xy<double>;
using Segment = bg::model::segment<Point>;
using Value = std::pair<Segment, long>;  // a segment and its index along the polyline
}  // namespace

struct TracedPath::Index {
  bgi::rtree<Value, bgi::linear<16>> tree;
  std::optional<Point> last;
  long segments = 0;
};

TracedPath::TracedPath() : index_(std::make_unique<Index>()) {}
TracedPath::~TracedPath() = default;
TracedPath::TracedPath(TracedPath&&) noexcept = default;
TracedPath& TracedPath::operator=(TracedPath&&) noexcept = default;

void TracedPath::append(double x, double y) {
  const Point p(x, y);
  if (index_->last) index_->tree.insert({Segment(*index_->last, p), index_->segments++});
  index_->last = p;
}

std::optional<double> TracedPath::abreast_distance(double x, double y) const {
  if (index_->segments == 0) return std::nullopt;
  const Point p(x, y);
  std::vector<Value> nearest;
  index_->tree.query(bgi::nearest(p, 1), std::back_inserter(nearest));
  const Segment& s = nearest.front().first;
  const double ax = bg::get<0, 0>(s), ay = bg::get<0, 1>(s);
  const double dx = bg::get<1, 0>(s) - ax, dy = bg::get<1, 1>(s) - ay;
  const double len2 = dx * dx + dy * dy;
  const double u = len2 > 0.0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0.0;  // foot of the perpendicular
  const long i = nearest.front().second;
  if ((i == 0 && u <= 0.0) || (i == index_->segments - 1 && u >= 1.0)) return std::nullopt;
  return bg::distance(p, s);
}

}  // namespace ntrailer
