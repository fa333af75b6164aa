#include "ntrailer/swept_hull.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <stdexcept>

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
using HullPoint = bg::model::d2::point_xy<double>;
using Side = bg::strategy::side::side_by_triangle<>;  // graham_andrew's side strategy (cartesian)

/// A few points on the stack (graham_andrew's containers).
struct Points {
  std::array<HullPoint, 10> p;
  std::size_t n = 0;
  void push(const HullPoint& q) { p[n++] = q; }
};

/// graham_andrew::add_to_hull<Factor>: p appended, then the middle of the last three removed while
/// they do not turn the hull's way.
template <int Factor>
void add_to_hull(const HullPoint& q, Points& out) {
  out.push(q);
  while (out.n >= 3) {
    const HullPoint last = out.p[out.n - 1];
    if (Factor * Side::apply(out.p[out.n - 3], last, out.p[out.n - 2]) > 0) return;
    out.p[out.n - 2] = last;
    --out.n;
  }
}

/// graham_andrew::build_half_hull<Factor>.
template <int Factor>
Points half_hull(const Points& in, const HullPoint& left, const HullPoint& right) {
  Points out;
  out.push(left);
  for (std::size_t k = 0; k < in.n; ++k) add_to_hull<Factor>(in.p[k], out);
  add_to_hull<Factor>(right, out);
  return out;
}

}  // namespace

Ring convex_hull_of(std::span<const std::array<double, 2>> points) {
  if (points.size() > 8) throw std::invalid_argument("convex_hull_of: at most 8 points (two footprints)");
  if (points.empty()) return {};
  Points in;
  for (const auto& c : points) in.push(HullPoint(c[0], c[1]));
  const bg::less<HullPoint> less;
  const bg::greater<HullPoint> greater;
  std::size_t l = 0, r = 0;  // get_extremes: the first least and the first greatest
  for (std::size_t k = 1; k < in.n; ++k) {
    if (less(in.p[k], in.p[l])) l = k;
    if (greater(in.p[k], in.p[r])) r = k;
  }
  const HullPoint left = in.p[l], right = in.p[r];
  Points lower, upper;  // assign_range: by the side of the line left → right, points on it left out
  for (std::size_t k = 0; k < in.n; ++k) {
    const int side = Side::apply(left, right, in.p[k]);
    if (side == 1) upper.push(in.p[k]);
    else if (side == -1) lower.push(in.p[k]);
  }
  std::sort(lower.p.begin(), lower.p.begin() + lower.n, less);
  std::sort(upper.p.begin(), upper.p.begin() + upper.n, less);
  const Points lo = half_hull<-1>(lower, left, right), up = half_hull<1>(upper, left, right);
  // output_ranges (counter-clockwise, closed): the lower hull, then the upper one backward without
  // its first point (the right end) down to the left end; the closing point is left out here
  Ring out;
  for (std::size_t k = 0; k < lo.n; ++k) out.push_back({lo.p[k].x(), lo.p[k].y()});
  for (std::size_t k = up.n - 1; k-- > 1;) out.push_back({up.p[k].x(), up.p[k].y()});
  if (lo.n + up.n - 1 < 4) out.push_back(out.front());  // output_ranges repeats the first point then
  return out;
}

}  // namespace ntrailer
