// The scenario metrics of summary.json against closed forms: off-tracking on a steady circle
// (R_0 − R_N with R_{i−1}² = R_i² + L_i²), the cross-track offset of a shifted start, the traced
// path's abreast rule, the jack-knife margin.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config.hpp"
#include "ntrailer/simulator.hpp"
#include "ntrailer/traced_path.hpp"

using namespace ntrailer;

namespace {

/// A run of the standard N-trailer (L_i = 0.25 m) on the unicycle reference ω_t, v_t constant,
/// started on the reference (β(0) = β_t(0)) plus `offset`.
RunSummary circle(int N, double omega, double v, const std::string& offset = "{theta: 0, x: 0, y: 0}",
                  double horizon = 12.0) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("scenario_metrics_" + std::to_string(N) + ".yaml");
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
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "swept_annulus.yaml";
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
