// star_union (swept_star.hpp): the outline of a union of convex polygons about a common interior point
// is in every direction the farthest of theirs (within rounding), a valid simple polygon, of the area
// Boost.Geometry's union_ gives — on a rectangle turning about a point inside it (the runs swept_region.hpp gives
// it) and on random convex polygons, with vertices on the angle's cut at ±π.
#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "ntrailer/swept_star.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point, false>;
using Area = bg::model::multi_polygon<Polygon>;

Polygon polygon(const Ring& r) {
  Polygon p;
  for (const auto& c : r) p.outer().emplace_back(c[0], c[1]);
  p.outer().emplace_back(r.front()[0], r.front()[1]);
  return p;
}

/// The convex hull of the points, as a ring.
Ring hull(const std::vector<std::array<double, 2>>& points) {
  bg::model::multi_point<Point> m;
  for (const auto& p : points) m.emplace_back(p[0], p[1]);
  Polygon h;
  bg::convex_hull(m, h);
  Ring r;
  for (std::size_t k = 0; k + 1 < h.outer().size(); ++k) r.push_back({h.outer()[k].x(), h.outer()[k].y()});
  return r;
}

/// The distance from c along the unit direction u to the farthest crossing with the ring's edges.
double ray(const Ring& r, std::array<double, 2> c, double ux, double uy) {
  double best = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const auto& a = r[k];
    const auto& b = r[(k + 1) % r.size()];
    const double dx = b[0] - a[0], dy = b[1] - a[1], ax = a[0] - c[0], ay = a[1] - c[1];
    const double den = ux * dy - uy * dx;
    if (den == 0) continue;
    const double t = (ax * dy - ay * dx) / den, s = (ax * uy - ay * ux) / den;  // along u, along the edge
    if (s >= -1e-12 && s <= 1 + 1e-12) best = std::max(best, t);
  }
  return best;
}

/// star_union against the polygons themselves: along 4,000 directions and through every vertex the
/// star's outline is the farthest of theirs (1e-12 relative); a valid polygon; its area that of
/// Boost.Geometry's union of them within 1e-7 relative (the overlay's own error with the integer
/// rescaling of Boost 1.74, which this test's build has on).
void expect_union(const std::vector<Ring>& convex, std::array<double, 2> c) {
  const Ring star = star_union(convex, c);
  std::string why;
  EXPECT_TRUE(bg::is_valid(polygon(star), why)) << why;
  std::vector<double> angles;
  for (int k = 0; k < 4000; ++k) angles.push_back(2 * std::numbers::pi * (k + 0.5) / 4000);
  for (const Ring& r : convex)
    for (const auto& q : r) angles.push_back(std::atan2(q[1] - c[1], q[0] - c[0]));
  double worst = 0.0;
  for (double a : angles) {
    double farthest = 0.0;
    for (const Ring& r : convex) farthest = std::max(farthest, ray(r, c, std::cos(a), std::sin(a)));
    worst = std::max(worst, std::abs(ray(star, c, std::cos(a), std::sin(a)) - farthest) / farthest);
  }
  EXPECT_LT(worst, 1e-12);
  Area boost;
  for (const Ring& r : convex) {
    Area u;
    bg::union_(boost, Area{polygon(r)}, u);
    boost = std::move(u);
  }
  EXPECT_NEAR(bg::area(polygon(star)), bg::area(boost), 1e-7 * bg::area(boost));
}

TEST(StarUnion, RectangleTurningAboutAPointInsideIsTheOverlaysUnion) {
  // 0.2 m × 0.25 m, turning 0.05 rad per step about a point 0.03 m from its centre, while that point
  // drifts: the hulls of consecutive footprints, as a run of turning on the spot gives them
  const auto corners = [](double th, double cx) {
    std::vector<std::array<double, 2>> c;
    for (auto [a, l] : {std::pair{0.2, 0.1}, {0.2, -0.1}, {-0.05, -0.1}, {-0.05, 0.1}}) {
      a -= 0.105, l -= 0.03;  // about the turning point
      c.push_back({cx + a * std::cos(th) - l * std::sin(th), a * std::sin(th) + l * std::cos(th)});
    }
    return c;
  };
  std::vector<Ring> hulls;
  for (int k = 0; k < 40; ++k) {
    std::vector<std::array<double, 2>> c = corners(0.05 * k, 1e-3 * k), d = corners(0.05 * (k + 1), 1e-3 * (k + 1));
    c.insert(c.end(), d.begin(), d.end());
    hulls.push_back(hull(c));
  }
  expect_union(hulls, {0.0, 0.0});
  EXPECT_GT(star_union(hulls, {0.0, 0.0}).size(), 8u);  // a turned outline, not one footprint
}

TEST(StarUnion, RandomConvexPolygonsAreTheOverlaysUnion) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Ring> convex;
    const int n = 1 + trial % 7;
    for (int k = 0; k < n; ++k) {
      std::vector<std::array<double, 2>> pts;
      const int m = 3 + static_cast<int>(unit(rng) * 8);
      for (int j = 0; j < m; ++j) {  // about the centre (1, 2), 0.2 … 1 from it
        const double a = 2 * std::numbers::pi * unit(rng), r = 0.2 + 0.8 * unit(rng);
        pts.push_back({1 + r * std::cos(a), 2 + r * std::sin(a)});
      }
      pts.push_back({1 - 0.5 - unit(rng), 2.0});  // a vertex on the cut at angle π
      pts.push_back({1.15, 2.15}), pts.push_back({0.85, 2.15}), pts.push_back({1.0, 1.85});  // the centre inside
      convex.push_back(hull(pts));
    }
    SCOPED_TRACE(trial);
    expect_union(convex, {1.0, 2.0});
  }
}

TEST(StarUnion, OnePolygonIsItself) {
  const Ring square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Ring s = star_union(std::vector<Ring>{square}, {0.5, 0.5});
  ASSERT_EQ(s.size(), 4u);
  EXPECT_NEAR(bg::area(polygon(s)), 1.0, 1e-15);
}

}  // namespace
}  // namespace ntrailer
