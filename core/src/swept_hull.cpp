#include "ntrailer/swept_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <boost/geometry.hpp>
#include <stdexcept>

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
using HullPoint = bg::model::d2::point_xy<double>;
using Side = bg::strategy::side::side_by_triangle<>;  // graham_andrew's side strategy (cartesian)

/// Side::apply(a, b, c), answered from the plain determinant d = (b − a) × (c − a) where d is far
/// from 0. Side::apply returns 0 where two of the points are equal within ε·max(1, |coordinate|)
/// (ε = DBL_EPSILON), or where its determinant s, of the points cyclically permuted to start at the
/// lexicographically smallest, is within ε·max(1, |Δ|) of 0 (Δ: the differences s is made of), and
/// else the sign of s. With M = max(1, |Δ| of d) and C = max(1, |coordinate|): the permuted
/// differences are at most 2M, so s and d each lie within 3.1·u·(their two products' magnitudes)
/// of the exact value S (u = ε/2), that is s within 24.8·u·M² and d within 3.1·u·(|l| + |r|);
/// Side::apply's tolerance is at most 2εM; two points equal within εC in each coordinate give |S|
/// ≤ 4εCM. So where |d| exceeds the sum of those bounds (8εCM for the last), S, s and d have the
/// same sign, s is beyond the tolerance and no two points are equal: Side::apply gives sign(d).
/// Elsewhere it is called: the same decisions (headland-turn: convex_hull_of 11.2 → 8.5·10⁶
/// instructions, its rings to the bit).
/// `C`: max(1, |coordinate|) over all the hull's points.
int side(const HullPoint& a, const HullPoint& b, const HullPoint& c, double C) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y(), px = c.x() - a.x(), py = c.y() - a.y();
  const double l = dx * py, r = dy * px, d = l - r;
  const double M = std::max(std::max(1.0, std::max(std::abs(dx), std::abs(dy))), std::max(std::abs(px), std::abs(py)));
  constexpr double eps = std::numeric_limits<double>::epsilon(), u = 0.5 * eps;
  const double bound = 3.1 * u * (std::abs(l) + std::abs(r)) + (24.8 * u * M + 2 * eps + 8 * eps * C) * M;
  if (std::abs(d) > 2 * bound) return d > 0 ? 1 : -1;  // twice: the bound's own rounding
  return Side::apply(a, b, c);
}

/// A few points on the stack (graham_andrew's containers).
struct Points {
  std::array<HullPoint, 10> p;
  std::size_t n = 0;
  void push(const HullPoint& q) { p[n++] = q; }
};

/// graham_andrew::add_to_hull<Factor>: p appended, then the middle of the last three removed while
/// they do not turn the hull's way.
template <int Factor>
void add_to_hull(const HullPoint& q, Points& out, double C) {
  out.push(q);
  while (out.n >= 3) {
    const HullPoint last = out.p[out.n - 1];
    if (Factor * side(out.p[out.n - 3], last, out.p[out.n - 2], C) > 0) return;
    out.p[out.n - 2] = last;
    --out.n;
  }
}

/// graham_andrew::build_half_hull<Factor>.
template <int Factor>
Points half_hull(const Points& in, const HullPoint& left, const HullPoint& right, double C) {
  Points out;
  out.push(left);
  for (std::size_t k = 0; k < in.n; ++k) add_to_hull<Factor>(in.p[k], out, C);
  add_to_hull<Factor>(right, out, C);
  return out;
}

}  // namespace

Ring convex_hull_of(std::span<const std::array<double, 2>> points) {
  if (points.size() > 8) throw std::invalid_argument("convex_hull_of: at most 8 points (two footprints)");
  if (points.empty()) return {};
  Points in;
  double C = 1.0;  // side()'s max(1, |coordinate|)
  for (const auto& c : points) in.push(HullPoint(c[0], c[1])), C = std::max(C, std::max(std::abs(c[0]), std::abs(c[1])));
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
    const int at = side(left, right, in.p[k], C);
    if (at == 1) upper.push(in.p[k]);
    else if (at == -1) lower.push(in.p[k]);
  }
  std::sort(lower.p.begin(), lower.p.begin() + lower.n, less);
  std::sort(upper.p.begin(), upper.p.begin() + upper.n, less);
  const Points lo = half_hull<-1>(lower, left, right, C), up = half_hull<1>(upper, left, right, C);
  // output_ranges (counter-clockwise, closed): the lower hull, then the upper one backward without
  // its first point (the right end) down to the left end; the closing point is left out here
  Ring out;
  for (std::size_t k = 0; k < lo.n; ++k) out.push_back({lo.p[k].x(), lo.p[k].y()});
  for (std::size_t k = up.n - 1; k-- > 1;) out.push_back({up.p[k].x(), up.p[k].y()});
  if (lo.n + up.n - 1 < 4) out.push_back(out.front());  // output_ranges repeats the first point then
  return out;
}

}  // namespace ntrailer
