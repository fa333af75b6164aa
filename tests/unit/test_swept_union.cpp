// swept_union (swept_union.hpp): Clipper's union of the swept rings on its integer grid against
// Boost.Geometry's overlay in doubles (random rotated rectangles along an S curve, as a stretch's
// footprints are), against itself on a 16× finer grid, and the outline's structure: holes, islands
// inside holes, rings of either orientation, a ring with a non-finite vertex, no rings.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "ntrailer/swept_union.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;

/// A w × h rectangle centred on (x, y), turned by a, counter-clockwise.
Ring box(double x, double y, double a, double w, double h) {
  const double c = std::cos(a), s = std::sin(a);
  Ring r;
  for (const auto& [u, v] : {std::pair{0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}})
    r.push_back({x + u * w * c - v * h * s, y + u * w * s + v * h * c});
  return r;
}

/// n rectangles `length` × 0.1 around the circle of radius 1, each along it: a band with a hole.
std::vector<Ring> band(int n, double length) {
  std::vector<Ring> rings;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    rings.push_back(box(std::cos(a), std::sin(a), a + std::numbers::pi / 2, length, 0.1));
  }
  return rings;
}

swept::Area overlay(const std::vector<Ring>& rings) {
  swept::Area a;
  for (const Ring& r : rings) {
    swept::Polygon p;
    for (const auto& c : r) p.outer().emplace_back(c[0], c[1]);
    p.outer().emplace_back(r.front()[0], r.front()[1]);
    bg::correct(p);
    swept::Area u;
    bg::union_(a, swept::Area{p}, u);
    a = std::move(u);
  }
  return a;
}

/// Rectangles along an S curve, each a little turned and shifted at random: overlapping neighbours
/// with nearly coincident edges, and two turns that close loops (holes).
std::vector<Ring> s_curve(unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  std::vector<Ring> rings;
  for (int k = 0; k < 300; ++k) {
    const double t = 4 * std::numbers::pi * k / 300, R = 1.0 + 0.1 * std::sin(t / 2);
    rings.push_back(box(R * std::cos(t) + jitter(gen), R * std::sin(t) + t / 4 + jitter(gen), t + jitter(gen), 0.3, 0.15));
  }
  return rings;
}

}  // namespace

TEST(SweptUnion, AgreesWithAFinerGridAndTheOverlay) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<Ring> rings = s_curve(seed);
    const swept::Area clip = swept_union(rings), fine = swept_union(rings, kSweptUnionBits + 4), boost = overlay(rings);
    // the grid: the rings' box is about 2.6 m × 5.5 m, half its larger side < 4 = 2², q = 2^(2 − kSweptUnionBits)
    const double q = std::ldexp(1.0, 2 - kSweptUnionBits), perimeter = bg::perimeter(boost);
    EXPECT_GT(perimeter, 10.0);
    // Boost.Geometry's overlay in this test build has 1.74's integer rescaling on: its own error is
    // ≈ 1e-8 relative (test_swept_star.cpp), far above the grid's bound, so it is held to 1e-7
    EXPECT_NEAR(bg::area(clip) / bg::area(boost), 1.0, 1e-7) << "seed " << seed;
    EXPECT_NEAR(bg::area(clip), bg::area(fine), std::sqrt(2.0) * q * perimeter) << "seed " << seed;
    EXPECT_NE(bg::area(clip), bg::area(fine));  // the grids do differ
    const auto holes = [](const swept::Area& a) {
      std::size_t n = 0;
      for (const swept::Polygon& p : a) n += p.inners().size();
      return n;
    };
    EXPECT_EQ(clip.size(), boost.size());
    EXPECT_EQ(holes(clip), holes(boost));
    EXPECT_GT(holes(clip), 0u);  // the S curve's turns close loops
    std::string why;
    EXPECT_TRUE(bg::is_valid(clip, why)) << why;
  }
}

TEST(SweptUnion, RingsPiledOnTheSameGroundAgreeWithTheOverlay) {
  // A vehicle wobbling on the spot: 400 small rectangles turned at random about five nearby
  // centres, each on ground its neighbours cover mostly; the groups of level 0 end where their
  // rings' boxes overlap three times the group's box (kOverlap: after four to ten rings here, not 32),
  // and the levels above take what comes. The same region as the overlay and the finer grid.
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05), turn(-std::numbers::pi, std::numbers::pi);
  std::vector<Ring> rings;
  for (int k = 0; k < 400; ++k) {
    const double cx = 0.2 * (k / 80), cy = 0.1 * std::sin(k / 80);
    rings.push_back(box(cx + jitter(gen), cy + jitter(gen), turn(gen), 0.25, 0.15));
  }
  const swept::Area clip = swept_union(rings), fine = swept_union(rings, kSweptUnionBits + 4), boost = overlay(rings);
  const double q = std::ldexp(1.0, 0 - kSweptUnionBits), perimeter = bg::perimeter(boost);  // the box's half side < 1
  EXPECT_NEAR(bg::area(clip) / bg::area(boost), 1.0, 1e-7);
  EXPECT_NEAR(bg::area(clip), bg::area(fine), std::sqrt(2.0) * q * perimeter);
  EXPECT_EQ(clip.size(), boost.size());
  std::string why;
  EXPECT_TRUE(bg::is_valid(clip, why)) << why;
}

TEST(SweptUnion, ARingAnEarlierGroupHoldsIsLeftOutButNotOneInOrAroundItsHole) {
  // A first group of 32 rectangles around a circle of radius 1 (its union: a band with a hole),
  // then rings that come after it (swept_held.hpp): a small square in the band (held: left out),
  // a square in the hole and a 64-gon of radius 1 along the band's middle, which holds the hole
  // and has every vertex in the band (neither is held; the 64-gon fills the hole). The same region
  // as the overlay: no hole, the centre covered.
  std::vector<Ring> rings = band(32, 0.3);
  rings.push_back(box(1.0, 0.0, 0.0, 0.02, 0.02));
  rings.push_back(box(0.0, 0.0, 0.2, 0.2, 0.2));
  Ring gon;
  for (int k = 0; k < 64; ++k) gon.push_back({std::cos(2 * std::numbers::pi * k / 64), std::sin(2 * std::numbers::pi * k / 64)});
  rings.push_back(gon);
  const swept::Area a = swept_union(rings), b = overlay(rings);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_TRUE(a.front().inners().empty());
  EXPECT_TRUE(bg::within(swept::Point(0.5, 0.3), a));  // in the 64-gon, outside the square
  EXPECT_NEAR(bg::area(a) / bg::area(b), 1.0, 1e-7);
}

TEST(SweptUnion, ARingThatRunsOverHeldGroundIsTrimmedToTheSameRegion) {
  // The band of the test above (a first group, its union kept as held ground), then a 64-gon of
  // radius 1 along the band's middle with one vertex pulled out to radius 1.3, either way round:
  // not held, but its other 63 vertices lie in the band (swept_held.hpp, HeldGround::trim). Their
  // run's polygon holds the band's hole, a half circle's chord and a quarter's cross it, arcs of
  // 360/64 · 4 degrees stay in it: those runs lose their inner vertices, and the region is the
  // overlay's, its hole filled by the 64-gon.
  for (const bool reversed : {false, true}) {
    std::vector<Ring> rings = band(32, 0.3);
    Ring gon;
    for (int k = 0; k < 64; ++k) {
      const double a = 2 * std::numbers::pi * k / 64, r = k == 0 ? 1.3 : 1.0;
      gon.push_back({r * std::cos(a), r * std::sin(a)});
    }
    if (reversed) std::reverse(gon.begin(), gon.end());
    rings.push_back(gon);
    SweptUnion u;
    for (const Ring& r : rings) u.add(Ring(r));
    const SweptUnion::Counts c = u.counts();
    const swept::Area a = u.finish(), b = overlay(rings);
    EXPECT_EQ(c.rings, 33u);
    EXPECT_EQ(c.held, 0u);
    EXPECT_GT(c.trimmed, 20u) << reversed;       // the short arcs' inner vertices
    EXPECT_LT(c.trimmed, 63u - 16u) << reversed;  // not the long runs'
    EXPECT_EQ(c.vertices, 32 * 4 + 64 - c.trimmed);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_TRUE(a.front().inners().empty()) << reversed;
    EXPECT_TRUE(bg::within(swept::Point(0.0, 0.0), a));
    EXPECT_TRUE(bg::within(swept::Point(1.2, 0.0), a));  // the pulled-out vertex's ground
    EXPECT_NEAR(bg::area(a) / bg::area(b), 1.0, 1e-7) << reversed;
  }
}

TEST(SweptUnion, TrimmedConcaveRingsPiledOnEachOtherAgreeWithTheOverlay) {
  // 300 concave rings (24-gons of random radii about a centre that creeps along a line, each a
  // little turned), most of each on ground the earlier ones cover, their runs of vertices inside
  // a kept union cut to chords that must not leave it (HeldGround::trim): the same region as the
  // overlay, for several draws.
  for (unsigned seed : {3u, 4u, 5u}) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> radius(0.05, 0.15), turn(0.0, 2 * std::numbers::pi);
    std::vector<Ring> rings;
    for (int k = 0; k < 300; ++k) {
      const double cx = 0.002 * k, cy = 0.05 * std::sin(0.05 * k), a0 = turn(gen);
      Ring r;
      for (int j = 0; j < 24; ++j) {
        const double a = a0 + 2 * std::numbers::pi * j / 24, rho = radius(gen);
        r.push_back({cx + rho * std::cos(a), cy + rho * std::sin(a)});
      }
      rings.push_back(r);
    }
    SweptUnion u;
    for (const Ring& r : rings) u.add(Ring(r));
    const SweptUnion::Counts c = u.counts();
    const swept::Area a = u.finish(), b = overlay(rings);
    EXPECT_GT(c.trimmed, c.vertices / 10) << seed;  // the trim is at work
    EXPECT_NEAR(bg::area(a) / bg::area(b), 1.0, 1e-7) << seed;
    EXPECT_EQ(a.size(), b.size()) << seed;
    std::string why;
    EXPECT_TRUE(bg::is_valid(a, why)) << why;
  }
}

TEST(SweptUnion, KeepsHolesAndTheIslandsInsideThem) {
  // 64 rectangles around a circle of radius 1 (an annulus with a hole), a square on the centre.
  std::vector<Ring> rings = band(64, 0.2);
  rings.push_back(box(0.0, 0.0, 0.3, 0.4, 0.4));
  const swept::Area a = swept_union(rings), b = overlay(rings);
  ASSERT_EQ(a.size(), 2u);
  std::size_t holes = 0;
  for (const swept::Polygon& p : a) holes += p.inners().size();
  EXPECT_EQ(holes, 1u);
  EXPECT_TRUE(bg::within(swept::Point(0.05, 0.0), a));   // the island
  EXPECT_FALSE(bg::within(swept::Point(0.5, 0.0), a));   // the hole around it
  EXPECT_TRUE(bg::within(swept::Point(1.0, 0.0), a));    // the ring
  EXPECT_NEAR(bg::area(a) / bg::area(b), 1.0, 1e-7);  // the overlay's rescaling error (first test)
}

TEST(SweptUnion, EitherOrientationCountsAndANonFiniteRingIsLeftOut) {
  Ring ccw = box(0, 0, 0.2, 1.0, 0.5), other = box(0.6, 0.1, -0.4, 1.0, 0.5), cw = other;
  std::reverse(cw.begin(), cw.end());
  const double both = bg::area(swept_union(std::vector<Ring>{ccw, other}));
  EXPECT_NEAR(both / bg::area(overlay({ccw, other})), 1.0, 1e-7);
  EXPECT_GT(both, 0.6);                                                  // more than either (0.5 each)
  EXPECT_EQ(bg::area(swept_union(std::vector<Ring>{ccw, cw})), both);  // a union, not a difference
  Ring bad = box(5, 5, 0, 1, 1);
  bad[2][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(bg::area(swept_union(std::vector<Ring>{ccw, cw, bad})), both);
  EXPECT_TRUE(swept_union(std::vector<Ring>{}).empty());
  EXPECT_THROW(swept_union(std::vector<Ring>{ccw}, 61), std::invalid_argument);
}

TEST(SweptUnion, EveryGroupOfEveryLevelIsUnited) {
  // n disjoint squares (side 1/2, 2 apart, on a dyadic grid: no rounding) through the tree of calls:
  // one call (n ≤ 32), one level of groups (≤ 32²), two levels; each count at a group's edge
  for (std::size_t n : {1u, 32u, 33u, 64u, 65u, 1024u, 1025u, 1057u}) {
    std::vector<Ring> rings;
    for (std::size_t k = 0; k < n; ++k) rings.push_back(box(2.0 * static_cast<double>(k % 40), 2.0 * static_cast<double>(k / 40), 0, 0.5, 0.5));
    const swept::Area a = swept_union(rings);
    EXPECT_EQ(a.size(), n) << n;
    EXPECT_EQ(bg::area(a), 0.25 * static_cast<double>(n)) << n;
  }
}

TEST(SweptUnion, ConsumingTheRingsGivesTheSameOutline) {
  for (unsigned seed : {1u, 2u}) {
    std::vector<Ring> rings = s_curve(seed);
    rings.push_back(rings.front());
    rings.back()[1][0] = std::numeric_limits<double>::infinity();  // left out either way
    const swept::Area kept = swept_union(rings), consumed = swept_union(std::move(rings));
    EXPECT_TRUE(rings.empty());  // NOLINT(bugprone-use-after-move): the overload's contract
    ASSERT_EQ(kept.size(), consumed.size());
    // every vertex, to the bit
    const auto same = [](const swept::Polygon::ring_type& a, const swept::Polygon::ring_type& b) {
      return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& p, const auto& q) { return p.x() == q.x() && p.y() == q.y(); });
    };
    for (std::size_t i = 0; i < kept.size(); ++i) {
      EXPECT_TRUE(same(kept[i].outer(), consumed[i].outer())) << seed << " " << i;
      ASSERT_EQ(kept[i].inners().size(), consumed[i].inners().size());
      for (std::size_t h = 0; h < kept[i].inners().size(); ++h) EXPECT_TRUE(same(kept[i].inners()[h], consumed[i].inners()[h])) << seed << " " << i;
    }
  }
}

}  // namespace ntrailer
