// TracedPath's nearest chord (traced_path.hpp: boxes over consecutive chords, skipped only when
// farther than the best chord so far) against a brute-force search over every segment of the same
// polyline: with tolerance 0 every sample is a vertex, so the polyline is known to the test.
#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "ntrailer/off_tracking.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/traced_path.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Segment = bg::model::segment<Point>;

/// abreast_distance of the polyline through `pts`, searched over every segment.
std::optional<double> brute_force(const std::vector<Point>& pts, double x, double y) {
  if (pts.size() < 2) return std::nullopt;
  const Point p(x, y);
  std::size_t best = 0;
  double best_d = HUGE_VAL;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    if (const double d = bg::comparable_distance(p, Segment(pts[i], pts[i + 1])); d < best_d) best = i, best_d = d;
  const Point &a = pts[best], &b = pts[best + 1];
  const double dx = b.x() - a.x(), dy = b.y() - a.y(), len2 = dx * dx + dy * dy;
  const double u = len2 > 0.0 ? ((x - a.x()) * dx + (y - a.y()) * dy) / len2 : 0.0;
  if ((best == 0 && u <= 0.0) || (best + 2 == pts.size() && u >= 1.0)) return std::nullopt;
  return bg::distance(p, Segment(a, b));
}

/// One query of both: abreast in both or in neither, and then the same bits; counts the abreast ones.
void same_as_brute_force(TracedPath& path, const std::vector<Point>& pts, double qx, double qy, int k, int& abreast) {
  const std::optional<double> got = path.abreast_distance(qx, qy), want = brute_force(pts, qx, qy);
  ASSERT_EQ(got.has_value(), want.has_value()) << "sample " << k;
  if (!want) return;
  ASSERT_EQ(*got, *want) << "sample " << k;
  ++abreast;
}

TEST(TracedPath, NearestChordIsTheBruteForceOne) {
  // A random walk that turns a lot (it crosses and revisits its own path, so many boxes are near)
  // and a follower at a random offset behind it: 3,000 queries, every one the brute force's bits.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> turn(0.0, 0.4), offset(0.0, 0.3);
  TracedPath path;  // tolerance 0: every sample a vertex
  std::vector<Point> pts;
  double x = 0, y = 0, heading = 0;
  int abreast = 0;
  for (int k = 0; k < 3000; ++k) {
    heading += turn(rng);
    x += 0.05 * std::cos(heading);
    y += 0.05 * std::sin(heading);
    path.append(x, y);
    pts.emplace_back(x, y);
    const std::size_t back = pts.size() > 20 ? pts.size() - 20 : 0;
    const double qx = pts[back].x() + offset(rng), qy = pts[back].y() + offset(rng);
    ASSERT_NO_FATAL_FAILURE(same_as_brute_force(path, pts, qx, qy, k, abreast));
  }
  EXPECT_GT(abreast, 2500);
}

TEST(TracedPath, SmoothFollowerCarriesItsBoundsExactly) {
  // A follower that moves on smoothly (a sample's step), as the off-tracking's does, so the search
  // skips most chords by the lower bounds carried from earlier queries: a leader that winds and
  // comes back over its own path (a slowly turning circle drifting sideways), the follower 30
  // samples behind at an offset that grows, shrinks and crosses the path, and now and then exactly
  // on a vertex; 4,000 queries, every one the brute force's bits.
  TracedPath path;
  std::vector<Point> pts;
  int abreast = 0;
  for (int k = 0; k < 4000; ++k) {
    const double s = 0.02 * k;
    const double x = 3.0 * std::cos(0.4 * s) + 0.05 * s, y = 2.0 * std::sin(0.4 * s) + 0.3 * std::sin(0.05 * s);
    path.append(x, y);
    pts.emplace_back(x, y);
    const std::size_t back = pts.size() > 30 ? pts.size() - 30 : 0;
    const double off = k % 97 == 0 ? 0.0 : 0.6 * std::sin(0.013 * k);
    const double qx = pts[back].x() + off * std::cos(0.4 * s), qy = pts[back].y() + off * std::sin(0.4 * s);
    ASSERT_NO_FATAL_FAILURE(same_as_brute_force(path, pts, qx, qy, k, abreast));
    if (k % 500 == 250) {  // a NaN query: NaN as Boost's distance, never a number; later ones exact
      const std::optional<double> d = path.abreast_distance(qx, std::nan(""));
      EXPECT_TRUE(!d || std::isnan(*d)) << "sample " << k;
    }
  }
  EXPECT_GT(abreast, 3500);
}

TEST(TracedPath, TiesGoToTheLowestIndexAsInTheBruteForce) {
  // A lattice walk (unit steps, turns of ±90°, so it touches and runs along itself) queried at
  // quarter-lattice points: many chords at exactly equal distances, the lowest index wins in both
  // (its u decides "abreast"), and every distance the brute force's bits. A straight run is one
  // chord even at tolerance 0 (its samples lie on it exactly): the test's polyline merges it too.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> turn(-1, 1), quarter(-12, 12);
  TracedPath path;
  std::vector<Point> pts;
  int x = 0, y = 0, dir = 0, abreast = 0;
  const int dx[] = {1, 0, -1, 0}, dy[] = {0, 1, 0, -1};
  for (int k = 0; k < 2000; ++k) {
    const int before = dir;
    dir = (dir + 4 + turn(rng)) % 4;
    x += dx[dir], y += dy[dir];
    path.append(x, y);
    if (pts.size() >= 2 && dir == before) pts.back() = Point(x, y);
    else pts.emplace_back(x, y);
    // Every other query around the start, where a tie with the first chord decides by its u.
    const Point& at = k % 2 ? pts.front() : pts.back();
    const double qx = at.x() + 0.25 * quarter(rng), qy = at.y() + 0.25 * quarter(rng);
    ASSERT_NO_FATAL_FAILURE(same_as_brute_force(path, pts, qx, qy, k, abreast));
  }
  EXPECT_GT(abreast, 1000);
}

TEST(TracedPath, BeyondAFloorIsTheSameAnswerAboveIt) {
  // abreast_distance_beyond (the off-tracking's query once it has a maximum) against
  // abreast_distance on a twin path fed the same samples: the same bits above the floor, none at
  // or below it, for the running maximum as the floor (most queries within it, answered without
  // the search, which moves the twin's hint on differently) and for random floors around the
  // distance; the leader winds back over its path, the follower's offset grows, shrinks, crosses
  // the path and jumps now and then (the hint far behind), NaN queries between them.
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> around(-0.05, 0.05);
  TracedPath plain(1e-4), beyond(1e-4);
  std::optional<double> max;
  int above = 0, within = 0;
  for (int k = 0; k < 6000; ++k) {
    const double s = 0.02 * k;
    const double x = 3.0 * std::cos(0.4 * s) + 0.05 * s, y = 2.0 * std::sin(0.4 * s) + 0.3 * std::sin(0.05 * s);
    plain.append(x, y);
    beyond.append(x, y);
    const double back = s - (k % 311 == 0 ? 3.0 : 0.6);
    const double off = 0.5 * std::sin(0.011 * k) + 0.1 * std::sin(0.07 * k);
    const double qx = 3.0 * std::cos(0.4 * back) + 0.05 * back + off * std::cos(0.4 * back);
    const double qy = (k % 1000 == 500 ? std::nan("") : 2.0 * std::sin(0.4 * back) + 0.3 * std::sin(0.05 * back)) +
                      off * std::sin(0.4 * back);
    const std::optional<double> want = plain.abreast_distance(qx, qy);
    const double floor = k % 3 == 0 && want ? *want + around(rng) : max.value_or(-HUGE_VAL);
    const std::optional<double> got = beyond.abreast_distance_beyond(qx, qy, floor);
    if (want && *want > floor) {
      ASSERT_TRUE(got.has_value()) << "sample " << k;
      ASSERT_EQ(*got, *want) << "sample " << k;
      ++above;
    } else {
      ASSERT_FALSE(got.has_value()) << "sample " << k;
      within += want.has_value();
    }
    if (want && !std::isnan(*want)) max = std::max(max.value_or(0.0), *want);
  }
  EXPECT_GT(above, 900);  // 985: both answers exercised
  EXPECT_GT(within, 3000);
}

TEST(OffTracking, TracesOnlyTheLeadersPathOnceAGearIsEngaged) {
  // OffTracking appends to the follower's path only while no gear is engaged yet (v_0 = 0 so far):
  // its maximum after every sample is the one of both paths traced throughout (the paths restarted
  // at each gear change), over standstills at the start, cusps both ways and v_0 = 0 within a gear.
  const StandardNTrailer plant({0.25, 0.25});
  OffTracking off(plant);
  const double tolerance = 2e-5 * 0.5;
  TracedPath tractor(tolerance), trailer(tolerance);
  int gear = 0, abreast = 0;
  double s = 0.0;  // the way driven: along v_0, so backward the tractor follows the trailer's path
  std::optional<double> want;
  for (int k = 0; k < 3000; ++k) {
    // v_0: 0 for 40 samples, then backward and forward stretches of 460–500, some stops within them.
    const double v0 = k < 40 ? 0.0 : k % 97 == 0 ? 0.0 : (k / 500) % 2 ? 0.2 : -0.2;  // backward first
    s += 0.05 * v0;
    const double w = 0.7 * std::sin(0.3 * s);
    std::vector<Posture<double>> segments(3);
    segments[0] = {w, 2.0 * std::cos(0.3 * s) + 0.1 * s, 1.5 * std::sin(0.3 * s)};
    segments[1] = {w, segments[0].x - 0.25 * std::cos(w), segments[0].y - 0.25 * std::sin(w)};
    segments[2] = {w, segments[1].x - 0.25 * std::cos(w + 0.2), segments[1].y - 0.25 * std::sin(w + 0.2)};
    off.add(segments, v0);
    const int g = v0 > 0.0 ? 1 : v0 < 0.0 ? -1 : gear;
    if (gear != 0 && g != gear) tractor = TracedPath(tolerance), trailer = TracedPath(tolerance);
    gear = g;
    tractor.append(segments[0].x, segments[0].y);
    trailer.append(segments[2].x, segments[2].y);
    const std::optional<double> d = gear >= 0 ? tractor.abreast_distance(segments[2].x, segments[2].y)
                                              : trailer.abreast_distance(segments[0].x, segments[0].y);
    if (d) {
      want = std::max(want.value_or(0.0), *d);
      ++abreast;
    }
    ASSERT_EQ(off.max().has_value(), want.has_value()) << "sample " << k;
    if (want) {
      ASSERT_EQ(*off.max(), *want) << "sample " << k;
    }
  }
  EXPECT_GT(abreast, 2500);
}

}  // namespace
}  // namespace ntrailer
