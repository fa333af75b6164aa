// The scenario metrics of summary.json against closed forms: off-tracking on a steady circle
// (R_0 − R_N with R_{i−1}² = R_i² + L_i²), the cross-track offset of a shifted start, the traced
// path's abreast rule and its thinning, the jack-knife margin, the swept region against dense footprints.
#include <gtest/gtest.h>
#include <unistd.h>

#include <boost/geometry.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config.hpp"
#include "ntrailer/simulator.hpp"
#include "ntrailer/swept_region.hpp"
#include "ntrailer/traced_path.hpp"

using namespace ntrailer;

namespace {

/// A run of the standard N-trailer (L_i = 0.25 m) on the unicycle reference ω_t, v_t constant,
/// started on the reference (β(0) = β_t(0)) plus `offset`.
RunSummary circle(int N, double omega, double v, const std::string& offset = "{theta: 0, x: 0, y: 0}",
                  double horizon = 12.0) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("scenario_metrics_" + std::to_string(::getpid()) + "_" + std::to_string(N) + ".yaml");
  const double gains[] = {78.125, 31.25, 12.5, 5, 2};
  std::ostringstream y;
  y << "horizon: " << horizon << "\nplant: {lengths: [";
  for (int i = 0; i < N; ++i) y << (i ? ", " : "") << 0.25;
  y << "], initial: {near_reference: " << offset << "}}\nreference: {omega: " << omega << ", v: " << v
    << "}\ncontroller: {gains: [";
  for (int i = 0; i < N; ++i) y << (i ? ", " : "") << gains[5 - N + i];
  y << "], sample_period: 0.001, tracker: {plugin: vfo, params: {k_a: 0.5, k_p: 0.3}}, "
       "estimators: {plugin: filtered, params: {T_F: 0.5}}}\n";
  std::ofstream(file) << y.str();
  const Config c = load_config(file, {}, {});
  std::filesystem::remove(file);
  return simulate(instantiate(c).loop());
}

double closed_form_off_tracking(int N, double R_N, double L) {
  double R = R_N;
  for (int i = 0; i < N; ++i) R = std::sqrt(R * R + L * L);  // R_{i−1}² = R_i² + L_i²
  return R - R_N;
}

}  // namespace

TEST(ScenarioMetrics, OffTrackingOnASteadyCircleIsTheClosedForm) {
  for (int N : {1, 3, 5})
    for (double v : {0.2, -0.2}) {  // forward: the last trailer follows; backward: the tractor follows
      const RunSummary r = circle(N, 0.15, v);
      ASSERT_TRUE(r.ok()) << r.status;
      ASSERT_TRUE(r.off_tracking_max) << "N = " << N;
      const double want = closed_form_off_tracking(N, std::abs(v) / 0.15, 0.25);
      EXPECT_NEAR(*r.off_tracking_max / want, 1.0, 1e-3) << "N = " << N << ", v = " << v;
      EXPECT_LT(r.cross_track_max, 1e-9);  // started on the reference, it stays on it
      EXPECT_EQ(r.completed, true);
    }
}

TEST(ScenarioMetrics, CrossTrackIsTheOffsetAlongTheReferenceNormal) {
  // A straight reference along x; the last trailer starts 5 cm to its left: d_0 = 0.05.
  const RunSummary r = circle(1, 0.0, 0.2, "{theta: 0, x: 0, y: 0.05}", 0.002);
  EXPECT_NEAR(r.cross_track_max, 0.05, 1e-4);
  EXPECT_NEAR(r.cross_track_rms, 0.05, 1e-4);
  EXPECT_FALSE(r.off_tracking_max);  // 2 ms: the trailer is not yet abreast of the tractor's path
}

TEST(ScenarioMetrics, JackKnifeMarginIsTheLimitLessTheLargestAngle) {
  const RunSummary r = circle(3, 0.15, 0.2);
  EXPECT_DOUBLE_EQ(r.jack_knife_margin, 2.8 - r.max_abs_beta);
  EXPECT_GT(r.jack_knife_margin, 0.0);
}

TEST(TracedPath, DistanceOnlyWhereAbreast) {
  TracedPath p;
  EXPECT_FALSE(p.abreast_distance(0, 1));
  for (double x : {0.0, 1.0, 2.0, 3.0}) p.append(x, 0.0);
  EXPECT_DOUBLE_EQ(*p.abreast_distance(1.5, 0.7), 0.7);
  EXPECT_DOUBLE_EQ(*p.abreast_distance(2.0, -0.3), 0.3);
  EXPECT_FALSE(p.abreast_distance(-0.5, 0.2));  // behind the first point
  EXPECT_FALSE(p.abreast_distance(3.5, 0.2));   // ahead of the last
  p.append(3.0, 3.0);                           // a corner: the nearest segment is the new one
  EXPECT_DOUBLE_EQ(*p.abreast_distance(3.5, 2.0), 0.5);
}

TEST(SweptPath, SteadyCircleSweepsTheAnnulusOfTheOuterCornerAndTheInnerEdge) {
  // Tractor and one trailer (L = 0.25 m), both 0.2 m wide, 0.1 m ahead of and behind the axle, one full
  // turn of radius R_1 = v/ω = 1 m (R_0 = sqrt(R_1² + L²)). A rectangle whose axle moves on radius R
  // sweeps the annulus from R − w/2 (its inner edge) to sqrt((R + w/2)² + f²) (its outer corners).
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("swept_annulus_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << "horizon: 23\nplant: {lengths: [0.25], initial: {near_reference: {theta: 0, x: 0, y: 0}},\n"
                         "  footprint: {width: [0.2, 0.2], front: [0.1, 0.1], rear: [0.1, 0.1]}}\n"
                         "reference: {omega: 0.3, v: 0.3}\nsimulation: {log_period: 0.005}\n"
                         "controller: {gains: [2], sample_period: 0.001, tracker: {plugin: vfo, params: {k_a: 0.5, "
                         "k_p: 0.3}}, estimators: {plugin: filtered, params: {T_F: 0.5}}}\n";
  const Config c = load_config(file, {}, {});
  std::filesystem::remove(file);
  const RunSummary r = simulate(instantiate(c).loop());
  ASSERT_TRUE(r.ok()) << r.status;
  const double R1 = 1.0, R0 = std::hypot(R1, 0.25), w = 0.2, f = 0.1;
  const double inner = std::min(R0, R1) - w / 2, outer = std::max(std::hypot(R0 + w / 2, f), std::hypot(R1 + w / 2, f));
  ASSERT_TRUE(r.swept_area && r.swept_width_max);
  EXPECT_NEAR(*r.swept_area / (M_PI * (outer * outer - inner * inner)), 1.0, 1e-3);
  EXPECT_NEAR(*r.swept_width_max / (outer - inner), 1.0, 1e-3);
  EXPECT_LE(*r.swept_area, M_PI * (outer * outer - inner * inner));  // sampled footprints: never more
}

TEST(SweptPath, AbsentWithoutAFootprint) {
  const RunSummary r = circle(1, 0.15, 0.2, "{theta: 0, x: 0, y: 0}", 1.0);
  EXPECT_FALSE(r.swept_area);
  EXPECT_FALSE(r.swept_width_max);
}

namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, false>;
using BgArea = bg::model::multi_polygon<BgPolygon>;

/// The union of the rings, merged pairwise level by level.
BgArea union_of(const std::vector<Ring>& rings) {
  std::vector<BgArea> level;
  for (const Ring& r : rings) {
    BgPolygon p;
    for (const auto& c : r) p.outer().emplace_back(c[0], c[1]);
    p.outer().emplace_back(r.front()[0], r.front()[1]);
    level.push_back({p});
  }
  while (level.size() > 1) {
    std::vector<BgArea> next((level.size() + 1) / 2);
    for (std::size_t i = 0; i < level.size(); i += 2)
      if (i + 1 < level.size()) bg::union_(level[i], level[i + 1], next[i / 2]);
      else next[i / 2] = level[i];
    level = std::move(next);
  }
  return level.front();
}

/// A kinematic segment (its axle midpoint moving along its heading) driven by v(t), ω(t), sampled
/// every `dt` (exact for piecewise-constant inputs between fine Euler substeps).
std::vector<Posture<double>> drive(double T, double dt, double (*v)(double), double (*w)(double)) {
  std::vector<Posture<double>> out{{0.0, 0.0, 0.0}};
  Posture<double> p{};
  const int sub = 50;
  for (double t = 0; t < T - 1e-12; t += dt) {
    for (int k = 0; k < sub; ++k) {
      const double s = t + (k + 0.5) * dt / sub, h = dt / sub;
      p.theta += 0.5 * h * w(s);
      p.x += h * v(s) * std::cos(p.theta), p.y += h * v(s) * std::sin(p.theta);
      p.theta += 0.5 * h * w(s);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

TEST(SweptRegion, MatchesTheUnionOfDenselySampledFootprints) {
  // S-turns forward, a turn on the spot (ω ≠ 0 at v = 0) and a backward turn: the few polygons of
  // swept_region (every 10 ms) against the union of the footprints every 2 ms, which misses only
  // first-order slivers f·ωΔt/2 deep on the leading corners' sides.
  const Footprint f{{0.2}, {0.15}, {0.05}};
  auto v = +[](double t) { return t < 8 ? 0.3 : t < 8.2 ? 0.0 : -0.2; };
  auto w = +[](double t) { return t < 8 ? 0.8 * std::sin(t) : t < 8.2 ? 1.5 : -0.6; };
  const double tol = 1e-4;
  const std::vector<Ring> rings = swept_region(f, 0, drive(12, 0.01, v, w), tol);
  std::vector<Ring> dense;
  for (const Posture<double>& p : drive(12, 0.002, v, w)) {
    const auto c = footprint_corners(f, 0, p);
    dense.emplace_back(c.begin(), c.end());
  }
  EXPECT_LT(rings.size(), 80u) << rings.size();  // a few per stretch (and a hull per turning-on-the-spot step), not 1201
  const BgArea a = union_of(rings), b = union_of(dense);
  const double perimeter = bg::perimeter(b);
  EXPECT_NEAR(bg::area(a), bg::area(b), 2 * tol * perimeter);  // the stated bound, with the dense union's own slivers
  BgArea only_dense, only_ribbons;
  bg::difference(b, a, only_dense);
  bg::difference(a, b, only_ribbons);
  EXPECT_LT(bg::area(only_dense), tol * perimeter);    // nothing the footprints covered is missed…
  EXPECT_LT(bg::area(only_ribbons), tol * perimeter);  // …and nothing far from them is added
}

TEST(SweptRegion, TrailingSideRibbonKeepsOnlyGroundNoEarlierFootprintHolds) {
  // A steady forward circle (R = 1 m, one π/2 stretch after another), the robot's body: past the
  // first 2·atan(r/(R + w/2)) ≈ 0.09 rad of each stretch the right-rear half only crosses ground
  // one earlier footprint holds, so its ribbon adds few vertices: against the same body without a
  // rear overhang (no such ribbon), under a tenth more (untrimmed: two more traces beside the
  // front's three). The region stays the union of the dense footprints (the test above trims too).
  auto v = +[](double) { return 0.2; };
  auto w = +[](double) { return 0.2; };
  const std::vector<Posture<double>> poses = drive(60, 0.01, v, w);  // 1.9 turns
  const auto vertices = [&](const Footprint& f) {
    std::size_t n = 0;
    for (const Ring& r : swept_region(f, 0, poses, 1e-4)) n += r.size();
    return n;
  };
  const std::size_t with = vertices({{0.15}, {0.2}, {0.05}}), without = vertices({{0.15}, {0.2}, {0.0}});
  EXPECT_GT(with, without);               // the first stretch's bulge beside the first footprint
  EXPECT_LT(with, without + without / 10) << with << " against " << without;
}

TEST(TracedPath, ThinnedToChordsWithinTheTolerance) {
  TracedPath all, thinned(1e-4);
  for (int k = 0; k <= 2000; ++k) {  // a half circle of radius 1, every 1.6 mrad (chord error 3e-7)
    const double a = M_PI * k / 2000;
    all.append(std::cos(a), std::sin(a));
    thinned.append(std::cos(a), std::sin(a));
  }
  for (double a : {0.3, 1.0, 2.0, 3.0}) {
    const double x = 0.8 * std::cos(a), y = 0.8 * std::sin(a);  // 0.2 m inside the arc
    ASSERT_TRUE(all.abreast_distance(x, y) && thinned.abreast_distance(x, y));
    EXPECT_NEAR(*thinned.abreast_distance(x, y), *all.abreast_distance(x, y), 1e-4);
    EXPECT_NE(*thinned.abreast_distance(x, y), *all.abreast_distance(x, y));  // the chords do differ
  }
  EXPECT_FALSE(thinned.abreast_distance(1.2, -0.1));  // behind the first point
}
