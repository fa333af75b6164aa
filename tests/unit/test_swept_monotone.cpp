// monotone_simple (swept_monotone.hpp), the swept path's cheap simplicity test of its ribbons: it
// may only say "simple" where Boost.Geometry's bg::is_valid does (random monotone rings, half of them
// with crossing chains), and says so on the ribbons a turn sweeps; it says nothing on a clockwise,
// twisted, spiked or non-finite ring, or one with no strict order along the direction.
#include <gtest/gtest.h>

#include <array>
#include <boost/geometry.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "ntrailer/swept_monotone.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
using MonoRing = std::vector<std::array<double, 2>>;

bool mono_boost_valid(const MonoRing& r) {
  bg::model::polygon<bg::model::d2::point_xy<double>, false> p;
  for (const auto& c : r) p.outer().emplace_back(c[0], c[1]);
  p.outer().emplace_back(r.front()[0], r.front()[1]);
  return bg::is_valid(p);
}

/// A ring monotone along x turned by a: a lower chain from x = 0 to 1 and an upper chain back, with
/// random heights; the chains cross when the upper's heights dip below the lower's.
MonoRing mono_random(std::mt19937& gen, double a, double dip) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> xl, xu;
  for (int k = 0; k < 8; ++k) xl.push_back(u(gen)), xu.push_back(u(gen));
  std::sort(xl.begin(), xl.end());
  std::sort(xu.begin(), xu.end(), std::greater<>());
  MonoRing r{{0.0, 0.45}};  // the lower chain below 0.45, the upper above (without a dip)
  for (double x : xl) r.push_back({x, 0.3 * u(gen)});
  r.push_back({1.0, 0.45});
  for (double x : xu) r.push_back({x, 0.6 + 0.3 * u(gen) - dip * u(gen)});
  for (auto& p : r) p = {p[0] * std::cos(a) - p[1] * std::sin(a), p[0] * std::sin(a) + p[1] * std::cos(a)};
  return r;
}

/// The ribbon between the traces of radii r0 < r1 about the origin from angle a0 to a1 (a0 < a1),
/// counter-clockwise: the outer trace forward, the inner back.
MonoRing mono_sector(double r0, double r1, double a0, double a1, int n) {
  MonoRing r;
  for (int k = 0; k <= n; ++k) r.push_back({r1 * std::cos(a0 + (a1 - a0) * k / n), r1 * std::sin(a0 + (a1 - a0) * k / n)});
  for (int k = n; k >= 0; --k) r.push_back({r0 * std::cos(a0 + (a1 - a0) * k / n), r0 * std::sin(a0 + (a1 - a0) * k / n)});
  return r;
}

}  // namespace

TEST(SweptMonotone, SaysSimpleOnlyWhereBoostGeometryDoes) {
  std::mt19937 gen(7);
  int simple = 0, crossing = 0;
  for (int k = 0; k < 2000; ++k) {
    const double a = 2 * std::numbers::pi * k / 2000;
    const MonoRing r = mono_random(gen, a, k % 2 ? 0.9 : 0.0);
    const bool valid = mono_boost_valid(r);
    const bool mono = monotone_simple(r, std::cos(a), std::sin(a));
    if (mono) {
      EXPECT_TRUE(valid) << "ring " << k;
    }
    if (valid) {
      EXPECT_TRUE(mono) << "ring " << k;  // strictly monotone along that direction: decided exactly
    }
    if (k % 2 == 0) {
      EXPECT_TRUE(valid) << "ring " << k;  // no dip: the chains are apart
    }
    simple += mono, crossing += !valid;
  }
  EXPECT_GT(simple, 900);   // every ring without a dip, and some with
  EXPECT_GT(crossing, 500);  // and many crossing ones refused
}

TEST(SweptMonotone, TheRibbonOfATurnIsMonotoneAlongItsTurnedMeanHeading) {
  // 0.4π of a left turn about the origin: the heading goes from π/2 to 0.9π, mean 0.7π, turned back by
  // π/4: 0.45π. Along 0.2π the traces' middles stick out (not monotone)
  const MonoRing r = mono_sector(0.5, 1.0, 0.0, 0.4 * std::numbers::pi, 50);
  ASSERT_TRUE(mono_boost_valid(r));
  const auto along = [&](const MonoRing& ring, double a) { return monotone_simple(ring, std::cos(a), std::sin(a)); };
  EXPECT_TRUE(along(r, 0.45 * std::numbers::pi));
  EXPECT_FALSE(along(r, 0.2 * std::numbers::pi));
  EXPECT_FALSE(along(MonoRing(r.rbegin(), r.rend()), 0.45 * std::numbers::pi));  // clockwise
}

TEST(SweptMonotone, RefusesTwistedSpikedTiedAndNonFiniteRings) {
  const MonoRing bowtie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  EXPECT_FALSE(mono_boost_valid(bowtie));
  EXPECT_FALSE(monotone_simple(bowtie, 1.0, 0.1));
  const MonoRing square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_FALSE(monotone_simple(square, 1.0, 0.0));  // two lowest vertices: no strict order
  EXPECT_TRUE(monotone_simple(square, 1.0, 0.1));
  const MonoRing spike{{0, 0}, {1, 0}, {2, 0.5}, {1, 0}, {1, 1}, {0, 1}};  // out to (2, 0.5) and back
  EXPECT_FALSE(monotone_simple(spike, 1.0, 0.1));
  const MonoRing repeated{{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_FALSE(monotone_simple(repeated, 1.0, 0.1));
  MonoRing nan = square;
  nan[2][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(monotone_simple(nan, 1.0, 0.1));
  EXPECT_FALSE(monotone_simple(MonoRing{{0, 0}, {1, 0}}, 1.0, 0.1));
  EXPECT_FALSE(monotone_simple(square, 0.0, 0.0));  // no direction
}

}  // namespace ntrailer
