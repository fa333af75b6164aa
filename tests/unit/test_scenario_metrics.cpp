// The scenario metrics of summary.json against closed forms: off-tracking on a steady circle
// (R_0 − R_N with R_{i−1}² = R_i² + L_i²), the cross-track offset of a shifted start, the traced
// path's abreast rule and its thinning, the jack-knife margin, the swept region against dense footprints.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <boost/geometry.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>

#include "config.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/simulator.hpp"
#include "ntrailer/swept_hull.hpp"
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

namespace {

/// The annulus runs: tractor and one trailer (L = 0.25 m), both 0.2 m wide, 0.1 m ahead of and
/// behind the axle, one full turn of radius R_1 = v/ω = 1 m (R_0 = sqrt(R_1² + L²)); `footprint`'s
/// extra keys appended to plant.footprint (e.g. ", tolerance: 0.01").
Config annulus_config(const std::string& footprint = "") {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("swept_annulus_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << "horizon: 23\nplant: {lengths: [0.25], initial: {near_reference: {theta: 0, x: 0, y: 0}},\n"
                         "  footprint: {width: [0.2, 0.2], front: [0.1, 0.1], rear: [0.1, 0.1]" << footprint << "}}\n"
                         "reference: {omega: 0.3, v: 0.3}\nsimulation: {log_period: 0.005}\n"
                         "controller: {gains: [2], sample_period: 0.001, tracker: {plugin: vfo, params: {k_a: 0.5, "
                         "k_p: 0.3}}, estimators: {plugin: filtered, params: {T_F: 0.5}}}\n";
  Config c = load_config(file, {}, {});
  std::filesystem::remove(file);
  return c;
}

/// The annulus those runs sweep: a rectangle whose axle moves on radius R sweeps from R − w/2 (its
/// inner edge) to sqrt((R + w/2)² + f²) (its outer corners); {inner, outer} over both segments.
std::array<double, 2> annulus_radii() {
  const double R1 = 1.0, R0 = std::hypot(R1, 0.25), w = 0.2, f = 0.1;
  return {std::min(R0, R1) - w / 2, std::max(std::hypot(R0 + w / 2, f), std::hypot(R1 + w / 2, f))};
}

}  // namespace

TEST(SweptPath, SteadyCircleSweepsTheAnnulusOfTheOuterCornerAndTheInnerEdge) {
  // At tolerance 5·10⁻⁴ (ε = 0.1 mm) the closed form within 10⁻³; at the default 2·10⁻³ (ε = 0.4
  // mm) within its bounds (4ε × the perimeter, the width 8ε: ACoarserToleranceMovesTheOutlineWithinItsBound),
  // the width 2.9·10⁻³ wide: the inner circle's chords cut up to 2.25ε into the hole.
  const auto [inner, outer] = annulus_radii();
  const double exact = M_PI * (outer * outer - inner * inner), perimeter = 2 * M_PI * (outer + inner);
  const RunSummary r = simulate(instantiate(annulus_config(", tolerance: 5e-4")).loop());
  const RunSummary d = simulate(instantiate(annulus_config()).loop());
  ASSERT_TRUE(r.ok() && d.ok()) << r.status << d.status;
  ASSERT_TRUE(r.swept_area && r.swept_width_max && d.swept_area && d.swept_width_max);
  EXPECT_NEAR(*r.swept_area / exact, 1.0, 1e-3);
  EXPECT_NEAR(*r.swept_width_max / (outer - inner), 1.0, 1e-3);
  const double eps = Footprint{}.tolerance * 0.2;
  EXPECT_NEAR(*d.swept_area, exact, 4 * eps * perimeter);
  EXPECT_NEAR(*d.swept_width_max, outer - inner, 8 * eps);
  // the traces are chords: the outer circle's lose more area (R_out²) than the inner one's add (R_in²)
  EXPECT_LE(*r.swept_area, exact);
  EXPECT_LE(*d.swept_area, exact);
}

TEST(SweptPath, ACoarserToleranceMovesTheOutlineWithinItsBound) {
  // The annulus with plant.footprint.tolerance = 10⁻² (ε = 2 mm, the key's largest) against the
  // default's 2·10⁻³ (ε_f = 0.4 mm): each outline is within 4 times its ε of the sampled motion's
  // region (its traces within 2.25ε, a left-out side ribbon up to 4ε deep: docs/scenarios.md,
  // "Accuracy"), so the two areas within 4(ε + ε_f) × the perimeter of each other, the coarse one
  // within 4ε × it of the annulus' and its width within 8ε; and the coarse area is not the default's.
  const Config fine_config = annulus_config(), coarse_config = annulus_config(", tolerance: 0.01");
  EXPECT_EQ(fine_config.footprint->tolerance, 2e-3);
  EXPECT_EQ(coarse_config.footprint->tolerance, 0.01);
  const RunSummary fine = simulate(instantiate(fine_config).loop()), coarse = simulate(instantiate(coarse_config).loop());
  ASSERT_TRUE(fine.ok() && coarse.ok()) << coarse.status;
  ASSERT_TRUE(fine.swept_area && coarse.swept_area && coarse.swept_width_max);
  const auto [inner, outer] = annulus_radii();
  const double eps = 0.01 * 0.2, eps_fine = 2e-3 * 0.2, perimeter = 2 * M_PI * (outer + inner);
  EXPECT_NEAR(*coarse.swept_area, *fine.swept_area, 4 * (eps + eps_fine) * perimeter);
  EXPECT_NEAR(*coarse.swept_area, M_PI * (outer * outer - inner * inner), 4 * eps * perimeter);
  EXPECT_NEAR(*coarse.swept_width_max, outer - inner, 8 * eps);
  EXPECT_NE(*coarse.swept_area, *fine.swept_area);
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
std::vector<Posture<double>> drive(double T, double dt, const std::function<double(double)>& v,
                                   const std::function<double(double)>& w) {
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


/// FNV-1a over the rings' sizes and their coordinates' bits.
std::uint64_t bits_hash(const std::vector<Ring>& rings) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  const auto mix = [&](std::uint64_t x) {
    for (int b = 0; b < 8; ++b) h = (h ^ ((x >> (8 * b)) & 0xff)) * 0x100000001b3ull;
  };
  for (const Ring& r : rings) {
    mix(r.size());
    for (const auto& c : r) mix(std::bit_cast<std::uint64_t>(c[0])), mix(std::bit_cast<std::uint64_t>(c[1]));
  }
  return h;
}

/// Every kind of piece, every 10 ms: 2 s straight ahead, 7 s of a left turn (2.8 rad: broken after
/// π/2), 1 s of a right turn (other edges), 2 s turning on the spot (3 rad: the first footprint's
/// centre leaves after ≈ 2.1 rad), 4 s of a backward turn, then 120 samples zigzagging sideways 0.3 m
/// (not a kinematic motion) on a left turn of radius 2 m: the traces of the front edge's ribbon cross,
/// it is not simple, and that stretch falls back to the hulls of its thinned frames' footprints.
std::vector<Posture<double>> every_kind() {
  auto v = +[](double t) { return t < 10 ? 0.3 : t < 12 ? 0.0 : -0.2; };
  auto w = +[](double t) { return t < 2 ? 0.0 : t < 9 ? 0.4 : t < 10 ? -0.4 : t < 12 ? 1.5 : -0.6; };
  std::vector<Posture<double>> poses = drive(16, 0.01, v, w);
  Posture<double> p = poses.back();
  for (int k = 0; k < 120; ++k) {
    const double side = (k / 6) % 2 ? -0.05 : 0.05, c = std::cos(p.theta), s = std::sin(p.theta);  // 0.3 m one way, then back
    p.x += 0.01 * c - side * s, p.y += 0.01 * s + side * c, p.theta += 0.005;
    poses.push_back(p);
  }
  return poses;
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

TEST(SweptRegion, ATrailingSideThatWidensAndNarrowsKeepsItsStretch) {
  // Forward at 0.3 m/s on a left turn whose radius swings between 2 and 6 m (ω = 0.1 + 0.05 sin 2t):
  // the rear half's ribbon r²/(2R) crosses its limit 4ε (at R = 3.125 m) 12 times, the front half's
  // never (up to 28 m) and the turn keeps its sign. The trailing side's width is no part of a
  // stretch's key (sixteenth session): the stretches end only at each π/2 of heading (two in 1.9 rad),
  // not at each crossing — until then every crossing closed one, with its end edge's ribbon — and
  // the rear half's ribbon is kept over its wide frames only. The region is still the union of the
  // dense footprints within the outline's bound.
  auto v = +[](double) { return 0.3; };
  auto w = +[](double t) { return 0.1 + 0.05 * std::sin(2 * t); };
  const Footprint f{{0.2}, {0.15}, {0.05}};
  const double tol = 1e-4;
  const std::vector<Posture<double>> poses = drive(19, 0.01, v, w);
  int crossings = 0;
  for (std::size_t k = 2; k < poses.size(); ++k) {
    const auto wide = [&](std::size_t j) {  // the rear half's step (j − 1, j): R = |Δs|/|Δθ| below 3.125 m
      const double ds = std::hypot(poses[j].x - poses[j - 1].x, poses[j].y - poses[j - 1].y);
      return 0.05 * 0.05 > 2 * 4 * tol * ds / std::abs(poses[j].theta - poses[j - 1].theta);
    };
    crossings += wide(k) != wide(k - 1);
  }
  ASSERT_EQ(crossings, 12);
  SweptRegion region(f, 0, tol);
  int closed = 0;  // the pieces closed before the end: a step that began a new stretch
  for (const Posture<double>& p : poses) {
    const std::size_t before = region.rings();
    region.add(p);
    closed += region.rings() > before && before > 0;
  }
  EXPECT_EQ(closed, 1);  // at π/2 of heading; the rest is closed by finish()
  const std::vector<Ring> rings = region.finish();
  std::vector<Ring> dense;
  for (const Posture<double>& p : drive(19, 0.002, v, w)) {
    const auto c = footprint_corners(f, 0, p);
    dense.emplace_back(c.begin(), c.end());
  }
  const BgArea a = union_of(rings), b = union_of(dense);
  const double perimeter = bg::perimeter(b);
  BgArea only_dense, only_ribbons;
  bg::difference(b, a, only_dense);
  bg::difference(a, b, only_ribbons);
  EXPECT_LT(bg::area(only_dense), tol * perimeter);    // nothing the footprints covered is missed…
  EXPECT_LT(bg::area(only_ribbons), tol * perimeter);  // …and nothing far from them is added
}

TEST(SweptRegion, FedOnePostureAtATimeItGivesTheRingsOfTheWholeBatchToTheBit) {
  // The builder, fed the postures one at a time and holding only the open stretch's thinned frames,
  // against the batch of ec93511 (every posture kept to the end, the pieces found in one pass over
  // them): the count, the vertices and the bits (bits_hash) of that build's swept_region on the same
  // postures, on every kind of piece (every_kind), for the test body and for one of no length (no
  // inside: a hull per turning-on-the-spot step). One change since: a stretch that is not simple
  // (the zigzag's, the test body's last 120 rings) falls back to the hulls of its consecutive frames'
  // footprints (fourteenth session; SweptRegion.ANotSimpleStretchFallsBackToTheHullsOfItsFrames), so
  // for the test body ec93511's bits are those of its first 14 rings, the pieces before it. And one
  // since that (seventeenth session): star_union orders its vertices by a pseudo-angle, not atan2
  // (swept_star.cpp), which drops 5 vertices of the two stars among those 14 rings (546 → 543 and
  // 252 → 250) that lay a rounding error from a neighbour: the stars' areas move by 6·10⁻¹⁷ m² and
  // 0, the 13 runs of tests/bench/swept_change.py not at all. And one since that (nineteenth
  // session): a spin run's centre is the axle midpoint where the footprint holds it (spin_centre;
  // SweptRegion.ATurnOnTheSpotIsOneStarAboutTheAxleMidpoint), which joins two of the test body's
  // spin runs into one: 134 → 133 rings, the first 14 rings' vertices 1 182 → 1 283; their union's
  // area 1.3874622284313876 → 1.3874622281333571 m² (−2.1·10⁻¹⁰, the union grid's rounding: the
  // same hulls). The hash is that build's now.
  struct Want {
    Footprint f;
    std::size_t rings, same, vertices;  // all of them; the first `same` of them: ec93511's `vertices` and `hash`
    std::uint64_t hash;
    std::size_t longest;  // the longest stretch's thinned frames
  };
  const std::vector<Posture<double>> poses = every_kind();
  // The longest stretches: π/2 of the left turn at 0.4 rad/s (392 steps of 4 mrad, 1.2 mm), its
  // frames every 3 steps (thinned to ε/4: (Δs + reach·Δθ)·Δθ ≤ 2ε); with no length the sides never
  // lead, and the straight run's 200 steps (no turn: one frame) go on into that turn's.
  for (const Want& want : {Want{{{0.2}, {0.15}, {0.05}}, 133, 14, 1283, 0xb7c85f666b8be791ull, 131},
                           Want{{{0.2}, {0.0}, {0.0}}, 207, 207, 1175, 0x2f6be56b79df1722ull, 132}}) {
    SweptRegion region(want.f, 0, 1e-4);
    std::size_t held = 0;
    for (const Posture<double>& p : poses) {
      region.add(p);
      held = std::max(held, region.held());
    }
    const std::vector<Ring> rings = region.finish();
    ASSERT_EQ(rings.size(), want.rings);
    const std::vector<Ring> same(rings.begin(), rings.begin() + static_cast<std::ptrdiff_t>(want.same));
    std::size_t vertices = 0;
    for (const Ring& r : same) vertices += r.size();
    EXPECT_EQ(vertices, want.vertices);
    EXPECT_EQ(bits_hash(same), want.hash);
    EXPECT_EQ(held, want.longest);  // the frames held: the longest stretch's thinned ones, not the 1 721 samples
    EXPECT_EQ(region.held(), 0u);
    EXPECT_TRUE(swept_region(want.f, 0, poses, 1e-4) == rings);  // the batch form: the same builder
  }
}

TEST(SweptRegion, ANotSimpleStretchFallsBackToTheHullsOfItsFrames) {
  // every_kind()'s zigzag (120 sideways steps of 5 cm, not a kinematic motion): its front edge's
  // traces cross, so its stretch falls back; every step is kept by the thinning (|Δ| ≈ 5 cm a step),
  // so its polygons are exactly the convex hulls of each two consecutive footprints — they hold the
  // ground between the samples, not only the sampled footprints (the fallback until the thirteenth
  // session, which left out the triangles between two footprints 5 cm apart sideways).
  const std::vector<Posture<double>> poses = every_kind();
  const Footprint f{{0.2}, {0.15}, {0.05}};
  const std::vector<Ring> rings = swept_region(f, 0, poses, 1e-4);
  ASSERT_GE(rings.size(), 120u);
  for (std::size_t k = 0; k < 120; ++k) {
    const std::size_t j = poses.size() - 120 + k;  // the step (j − 1, j)
    std::array<std::array<double, 2>, 8> corners;
    const auto a = footprint_corners(f, 0, poses[j - 1]), b = footprint_corners(f, 0, poses[j]);
    std::copy(a.begin(), a.end(), corners.begin());
    std::copy(b.begin(), b.end(), corners.begin() + 4);
    EXPECT_TRUE(rings[rings.size() - 120 + k] == convex_hull_of(corners)) << k;
  }
  // the hulls cover more than the footprints: the region between them, a few cm² here
  std::vector<Ring> footprints;
  for (std::size_t j = poses.size() - 121; j < poses.size(); ++j) {
    const auto c = footprint_corners(f, 0, poses[j]);
    footprints.emplace_back(c.begin(), c.end());
  }
  const std::vector<Ring> hulls(rings.end() - 120, rings.end());
  EXPECT_GT(bg::area(union_of(hulls)), bg::area(union_of(footprints)) + 1e-4);
}

TEST(SweptRegion, StretchesEndAtEachQuarterTurnAndOnlyTheirThinnedFramesAreHeld) {
  // A steady circle (R = 1 m, 0.2 rad/s every 10 ms: 2 mrad and 2 mm a step) of 1.9 turns: a
  // stretch per π/2 (785 steps). The builder holds only the open stretch's thinned frames: one per
  // n steps, n the most with (n·Δs + reach·n·Δθ)·n·Δθ ≤ 8·ε/4 (SweptRegion::thin), so at most
  // 785/n + 2 of the 6 001 postures; its rings are those of the stretches one at a time (each a batch
  // of its own postures, less its first footprint).
  auto v = +[](double) { return 0.2; };
  auto w = +[](double) { return 0.2; };
  const std::vector<Posture<double>> poses = drive(60, 0.01, v, w);
  const Footprint f{{0.15}, {0.2}, {0.05}};
  const double eps = 1e-4, reach = std::hypot(0.2, 0.075);
  const auto n = static_cast<std::size_t>(std::sqrt(8 * 0.25 * eps / ((1 + reach) * 0.002 * 0.002)));
  ASSERT_EQ(n, 6u);
  SweptRegion region(f, 0, eps);
  std::vector<std::size_t> starts{0};  // where each stretch began: the step that closed the one before
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const std::size_t before = region.rings();
    region.add(poses[k]);
    ASSERT_LE(region.held(), 785 / n + 2) << k;
    if (k > 1 && region.rings() > before) starts.push_back(k - 1);
  }
  const std::vector<Ring> rings = region.finish();
  ASSERT_EQ(starts.size(), 8u);  // 1.9 turns: 7 full quarters and the rest
  std::vector<Ring> pieces{rings.front()};
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const std::size_t end = s + 1 < starts.size() ? starts[s + 1] : poses.size() - 1;
    EXPECT_LE(end - starts[s], 785u);
    const std::vector<Ring> r = swept_region(f, 0, std::span(poses).subspan(starts[s], end - starts[s] + 1), 1e-4);
    pieces.insert(pieces.end(), r.begin() + 1, r.end());
  }
  EXPECT_TRUE(pieces == rings);
}

TEST(SweptRegion, AFastStepIsSplitAlongTheRotationAboutItsPole) {
  // Three steady motions sampled every 100 ms against every 1 ms: a forward circle (R = 0.2 m,
  // 0.1 rad a sample), a backward one (R = 0.1 m, 0.3 rad) and a turn on the spot (R = 1 cm, inside
  // the body's half width: 1 rad a sample). A sample's chords and hulls alone leave out the arcs
  // between two samples (the spin: −9 % of the area until the thirteenth session); a step whose
  // chord bound exceeds 2ε is now split into sub-steps along the rotation about its displacement's
  // pole (the turning centre of a constant-curvature step), so the coarse region is the fine one
  // within the outline's bound (2.25ε + 2ε) × perimeter.
  struct Motion {
    double v, w, T;
  };
  const Footprint f{{0.15}, {0.2}, {0.05}};
  const double eps = 7.5e-5;
  for (const Motion m : {Motion{0.2, 1.0, 5.6}, Motion{-0.3, 3.0, 2.0}, Motion{0.1, 10.0, 0.6}}) {
    const auto v = [&](double) { return m.v; };
    const auto w = [&](double) { return m.w; };
    const BgArea coarse = union_of(swept_region(f, 0, drive(m.T, 0.1, v, w), eps));
    const BgArea fine = union_of(swept_region(f, 0, drive(m.T, 0.001, v, w), eps));
    EXPECT_NEAR(bg::area(coarse), bg::area(fine), 4.25 * eps * bg::perimeter(fine)) << m.v << " " << m.w;
  }
}

TEST(SweptRegion, ATurnOnTheSpotIsOneStarAboutTheAxleMidpoint) {
  // A turn and a quarter on the spot (v = 0, ω = 2 rad/s, 0.02 rad a 10-ms sample) turns the body
  // about its axle midpoint, so it sweeps the disc of its farthest corner, ρ = hypot(f, w/2). The
  // spin run's centre is that midpoint (spin_centre), which every footprint holds: one star, not a
  // new one each time the footprint's middle, (f − r)/2 ahead, left the turned footprint (every
  // ≈ 50° until the nineteenth session: 10 stars here). The star is the union of the steps' hulls,
  // inside the disc, short of it by at most the corners' chords' sagitta ρ(1 − cos(Δθ/2)) along
  // its circumference.
  const Footprint f{{0.15}, {0.2}, {0.05}};
  const double omega = 2.0, dt = 0.01, rho = std::hypot(0.2, 0.075), disc = std::numbers::pi * rho * rho;
  const std::vector<Posture<double>> poses = drive(1.25 * 2 * std::numbers::pi / omega, dt, [](double) { return 0.0; }, [&](double) { return omega; });
  const std::vector<Ring> rings = swept_region(f, 0, poses, 7.5e-5);
  EXPECT_EQ(rings.size(), 2u);  // the first footprint and the star
  const double area = bg::area(union_of(rings));
  EXPECT_LE(area, disc * (1 + 1e-12));
  EXPECT_GE(area, disc - 2 * std::numbers::pi * rho * rho * (1 - std::cos(0.5 * omega * dt)));
}

TEST(SweptRegion, ASplitStepOfATinyTurnStaysOnItsArc) {
  // A step of 10⁶ m and a turn of 10⁻⁷ rad (a run gone astray): its chord bound exceeds 2ε, so it is
  // split, along the rotation's arc computed from the chord. The arc's radius is 10¹³ m, its
  // sagitta 2·10¹³·sin²(2.5·10⁻⁸) = 1.25·10⁻² m, so the body's half width (0.075 m) plus that is the
  // farthest any vertex may lie from the chord's line, up to ε; with the rotation's fixed point
  // ((I − R(φ)) c = p_b − R(φ) p_a, 1 − cos φ with few digits left) the vertices were 1.2 mm farther.
  // A turn of 0 (a straight step, not split) and of π (a half turn about the chord's midpoint,
  // sideways: 4 096 sub-steps, the most) give finite vertices too.
  const Footprint f{{0.15}, {0.2}, {0.05}};
  for (const double phi : {1e-7, 0.0, 3.141592653589793}) {
    const std::vector<Posture<double>> poses{{.theta = 0.0, .x = 0.0, .y = 0.0}, {.theta = phi, .x = 1e6, .y = 0.0}};
    const std::vector<Ring> rings = swept_region(f, 0, poses, 7.5e-5);
    ASSERT_FALSE(rings.empty());
    double off = 0.0;
    for (const Ring& r : rings)
      for (const auto& c : r) {
        ASSERT_TRUE(std::isfinite(c[0]) && std::isfinite(c[1])) << phi;
        off = std::max(off, std::abs(c[1]));
      }
    if (phi > 1) continue;
    const double sagitta = phi > 0 ? 2 * (0.5e6 / std::sin(0.5 * phi)) * std::pow(std::sin(0.25 * phi), 2) : 0.0;
    EXPECT_LT(off, 0.075 + sagitta + 7.5e-5) << phi;
  }
}

TEST(SweptRegion, AStraightDriveHoldsOneFrameAndSweepsItsRectangle) {
  // 60 s straight ahead at 0.2 m/s (6 001 postures, one stretch): no turn, so the thinning keeps no
  // frame between its ends and the builder holds one frame all along (until the thirteenth session
  // every posture of the stretch); the region is the rectangle w × (12 m + f + r).
  auto v = +[](double) { return 0.2; };
  auto w = +[](double) { return 0.0; };
  const std::vector<Posture<double>> poses = drive(60, 0.01, v, w);
  const Footprint f{{0.15}, {0.2}, {0.05}};
  SweptRegion region(f, 0, 1e-4);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    region.add(poses[k]);
    ASSERT_LE(region.held(), 1u) << k;
  }
  const std::vector<Ring> rings = region.finish();
  EXPECT_EQ(rings.size(), 2u);  // the first footprint and the front edge's ribbon
  EXPECT_NEAR(bg::area(union_of(rings)), 0.15 * (poses.back().x + 0.25), 1e-12);
}

TEST(SweptRegion, AStopHoldsOneFrameAndAddsNothing) {
  // A 5-s turn, then 20 s at rest: the stop is one stretch with no leading edge, so it sweeps no
  // ribbon; the builder keeps its first frame, not 2 000 postures, and the rings are the drive's.
  auto v = +[](double) { return 0.2; };
  auto w = +[](double) { return 0.2; };
  const std::vector<Posture<double>> drive_only = drive(5, 0.01, v, w);
  std::vector<Posture<double>> poses = drive_only;
  poses.insert(poses.end(), 2000, poses.back());
  const Footprint f{{0.15}, {0.2}, {0.05}};
  SweptRegion region(f, 0, 1e-4);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    region.add(poses[k]);
    if (k >= drive_only.size()) {
      ASSERT_LE(region.held(), 1u) << k;
    }
  }
  EXPECT_TRUE(region.finish() == swept_region(f, 0, drive_only, 1e-4));
}

TEST(SweptRegion, TakesThePolygonsOfEachPieceAsItCloses) {
  // A drive with a turn on the spot and a reversal: pieces of every kind. A piece closes at the
  // posture whose step ends it (its polygons appear then); the rest at finish(). SweptPath feeds
  // each to the union as it comes (the union's first level runs while the run goes).
  auto v = +[](double t) { return t < 3 ? 0.3 : t < 4 ? 0.0 : t < 6 ? -0.2 : 0.3; };
  auto w = +[](double t) { return t < 3 ? 0.4 : t < 4 ? 2.0 : t < 6 ? -0.3 : 0.0; };
  const std::vector<Posture<double>> poses = drive(8, 0.01, v, w);
  const Footprint f{{0.15}, {0.2}, {0.05}};
  SweptRegion region(f, 0, 1e-4);
  std::vector<Ring> taken, closed;
  std::set<std::size_t> at;  // the postures that closed a piece
  for (std::size_t k = 0; k < poses.size(); ++k) {
    region.add(poses[k]);
    if (region.rings() == 0) continue;
    region.take(closed);
    EXPECT_EQ(region.rings(), 0u);
    at.insert(k);
    taken.insert(taken.end(), closed.begin(), closed.end());
  }
  EXPECT_GT(at.size(), 3u);  // several closes before the end
  const std::vector<Ring> rest = region.finish();
  EXPECT_FALSE(rest.empty());  // the open piece
  taken.insert(taken.end(), rest.begin(), rest.end());
  EXPECT_TRUE(taken == swept_region(f, 0, poses, 1e-4));
}

TEST(SweptPath, ASecondFinishWritesTheSameValues) {
  // The builders give their rings to the union at the first finish(); a second one must not measure
  // an emptied path (swept_area 0) but write the first one's values again.
  auto v = +[](double) { return 0.2; };
  auto w = +[](double t) { return 0.4 * std::sin(0.5 * t); };
  const std::vector<Posture<double>> poses = drive(20, 0.01, v, w);
  const StandardNTrailer plant({0.25});
  SweptPath path(plant, Footprint{{0.15, 0.15}, {0.2, 0.2}, {0.05, 0.05}});
  for (const Posture<double>& p : poses) {
    const std::array<Posture<double>, 2> segments{p, p};
    path.add(segments, p);
  }
  RunSummary first, second;
  path.finish(first);
  path.finish(second);
  ASSERT_TRUE(first.swept_area && first.swept_width_max);
  EXPECT_GT(*first.swept_area, 0.0);
  EXPECT_EQ(second.swept_area, first.swept_area);
  EXPECT_EQ(second.swept_width_max, first.swept_width_max);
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
