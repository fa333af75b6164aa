// convex_hull_of (swept_hull.hpp): the ring of bg::convex_hull, vertex for vertex and to the bit — on
// the two footprints of random steps (turning about points inside and outside the body, tiny and
// large), on a footprint that does not move, one that only slides along its axis (collinear
// corners), a quarter turn about its centre (corners shared), and on fewer points.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <iterator>
#include <random>
#include <vector>

#include "ntrailer/footprint.hpp"
#include "ntrailer/swept_hull.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point, false>;

std::vector<std::array<double, 2>> corners(const Footprint& f, const Posture<double>& a, const Posture<double>& b) {
  std::vector<std::array<double, 2>> out;
  for (const Posture<double>& p : {a, b})
    for (const auto& c : footprint_corners(f, 0, p)) out.push_back(c);
  return out;
}

/// convex_hull_of(pts) is bg::convex_hull's outer ring without its closing point: the same bits, in
/// the same order (as swept_region took that ring).
void expect_boost_hull(const std::vector<std::array<double, 2>>& pts) {
  const Ring got = convex_hull_of(pts);
  bg::model::multi_point<Point> in;
  std::transform(pts.begin(), pts.end(), std::back_inserter(in), [](const std::array<double, 2>& c) { return Point(c[0], c[1]); });
  Polygon want;
  bg::convex_hull(in, want);
  ASSERT_EQ(got.size() + 1, want.outer().size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k][0], want.outer()[k].x()) << k;
    EXPECT_EQ(got[k][1], want.outer()[k].y()) << k;
  }
}

TEST(SweptHull, IsBoostGeometrysConvexHullToTheBit) {
  const Footprint f{{0.15}, {0.2}, {0.05}};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-5.0, 5.0), angle(-10.0, 10.0), step(-0.02, 0.02), turn(-0.05, 0.05);
  for (int k = 0; k < 2000; ++k) {
    const Posture<double> a{angle(rng), pos(rng), pos(rng)};
    const double scale = k % 4 == 0 ? 1e-6 : k % 4 == 1 ? 1.0 : k % 4 == 2 ? 20.0 : 0.0;  // tiny, small, large steps; spins
    const Posture<double> b{a.theta + turn(rng), a.x + scale * step(rng), a.y + scale * step(rng)};
    expect_boost_hull(corners(f, a, b));
  }
  const Posture<double> p{0.3, 1.0, 2.0};
  expect_boost_hull(corners(f, p, p));                                                              // not moved
  expect_boost_hull(corners(f, p, {p.theta, p.x + 0.01 * std::cos(p.theta), p.y + 0.01 * std::sin(p.theta)}));  // along its axis
  expect_boost_hull(corners(f, {0.0, 0.0, 0.0}, {0.0, 0.1, 0.0}));                                   // axis-aligned
  expect_boost_hull(corners({{0.2}, {0.1}, {0.1}}, {0.0, 0.0, 0.0}, {M_PI / 2, 0.0, 0.0}));          // corners shared
  const auto c = footprint_corners(f, 0, p);
  for (std::size_t n = 1; n <= 4; ++n) expect_boost_hull(std::vector<std::array<double, 2>>(c.begin(), c.begin() + n));
  EXPECT_TRUE(convex_hull_of({}).empty());
}

TEST(SweptHull, NearlyCollinearAndNearlyEqualPointsAsBoostDecidesThem) {
  // where the side test's plain determinant is too close to 0 to decide (swept_hull.cpp, side()):
  // points on a line nudged by a few ulps, points a few ulps apart, at coordinates from 1 to 10⁶
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> ulps(-4, 4), count(3, 7);  // and one off the line: ≤ 8
  for (int k = 0; k < 4000; ++k) {
    const double scale = std::pow(10.0, k % 7), ox = scale * unit(rng), oy = scale * unit(rng);
    const double dx = unit(rng), dy = unit(rng);
    std::vector<std::array<double, 2>> pts;
    for (int n = count(rng), j = 0; j < n; ++j) {
      const double t = k % 2 ? unit(rng) : 0.25 * (j % 3);  // on a line, or three points repeated
      double x = ox + t * dx, y = oy + t * dy;
      for (int m = ulps(rng); m != 0; m += m > 0 ? -1 : 1) x = std::nextafter(x, m > 0 ? HUGE_VAL : -HUGE_VAL);
      for (int m = ulps(rng); m != 0; m += m > 0 ? -1 : 1) y = std::nextafter(y, m > 0 ? HUGE_VAL : -HUGE_VAL);
      pts.push_back({x, y});
    }
    pts.push_back({ox + dy, oy - dx});  // one point off the line, so that some hulls have an area
    if (k % 3 == 0) pts.pop_back();
    expect_boost_hull(pts);
  }
}

}  // namespace
}  // namespace ntrailer
