// TV-LQR against core's StandardNTrailer in the local loop (1 ms samples, 4 RK4 substeps), from a
// start 2 cm / 0.02 rad beside the feasible reference (a linear law is local: from the paper's
// Sim2 start, 1 m and π/2 away, it jack-knifes or crawls — docs/baselines.md): Sim2 converges to the
// circle and the closed-form steady β of Section 4; Sim1 converges; N = 10 on Sim1's reference
// (where the cascade jack-knifes, docs/scale.md) lasts longer than the cascade but jack-knifes.
#include <gtest/gtest.h>

#include "ntrailer/baselines/local_loop.hpp"
#include "scenarios.hpp"
#include "tvlqr/tvlqr.hpp"

namespace ntrailer::baselines {
namespace {

LoopMetrics run_tvlqr(bool sim1, int N, double horizon, std::vector<double> q0 = {}, const TvlqrParameters& p = {}) {
  const LoopMetrics m = test::run_law<TvlqrController>(sim1, N, horizon, p, q0, [](const auto&) {});
  std::printf("[tvlqr %s N=%d] tail %.3g settle %.3g max|beta| %.4f max|w0| %.4f max|v0| %.4f e_beta %.3g step median %.3g max %.3g s\n",
              sim1 ? "sim1" : "sim2", N, m.e_norm_tail_max, m.settle_time_1e2.value_or(-1), m.max_abs_beta,
              m.max_abs_omega0, m.max_abs_v0, m.e_beta_norm_final, m.compute.median_s, m.compute.max_s);
  return m;
}

TEST(Tvlqr, Sim2ConvergesToTheCircleAndTheSteadyBeta) {
  const LoopMetrics m = run_tvlqr(false, 3, 60.0);
  ASSERT_FALSE(m.jackknifed);
  EXPECT_LT(m.e_norm_tail_max, 1e-6);
  EXPECT_NEAR(m.beta_final[0], -0.17929, 1e-4);
  EXPECT_NEAR(m.beta_final[1], -0.18224, 1e-4);
  EXPECT_NEAR(m.beta_final[2], -0.18535, 1e-4);
  const std::vector<double> beta = test::circle_steady_beta({0.25, 0.25, 0.25}, 0.15, -0.2);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m.beta_final[i], beta[i], 1e-6) << "beta_" << i + 1;
}

TEST(Tvlqr, Sim1Converges) {
  const LoopMetrics m = run_tvlqr(true, 3, 60.0);
  ASSERT_FALSE(m.jackknifed);
  EXPECT_LT(m.e_norm_tail_max, 1e-6);
  EXPECT_LT(m.e_beta_norm_final, 1e-6);
}

/// N = 10 on Sim1's reference, finer stages (Δ = 0.04 s, 10 s preview): recorded as measured. The
/// law tracks at the centimetre level and outlasts the cascade (which jack-knifes at 20.6 s with its
/// LQR-designed gains, docs/scale.md), but it jack-knifes too, at 31.4 s: it does not track N = 10 on
/// Sim1 (NMPC does, test_nmpc.cpp).
TEST(Tvlqr, TenTrailersOnSim1OutlastTheCascadeButJackKnife) {
  TvlqrParameters p;
  p.stage_dt = 0.04;
  p.gain_period = 0.04;
  p.stages = 250;
  const LoopMetrics m = run_tvlqr(true, 10, 40.0, {}, p);
  EXPECT_TRUE(m.jackknifed);
  EXPECT_GT(m.t_end, 25.0);
}

/// From the paper's Sim2 start the linear law does not reach the circle within 60 s: recorded,
/// not hidden (the local method's limit; NMPC handles this start).
TEST(Tvlqr, PaperSim2StartIsOutsideItsRegion) {
  const LoopMetrics m = run_tvlqr(false, 3, 60.0, test::sim_start(false, 3));
  EXPECT_TRUE(m.jackknifed || m.e_norm_tail_max > 1e-3);
}

/// Sim2 on Fig. 7's off-axle plant (b_i = 0.01 m), both laws from one start 2 cm beside the
/// reference (β = the flat map's β_t(0), as sim2-offaxle-tvlqr.yaml's near_reference): linearised
/// along the off-axle chain's reference the law converges as on the standard plant; with the
/// standard model (2) it aims at the flat map's β_t, O(b) off what the plant can hold on the
/// circle, and stalls at that offset (docs/baselines.md §3a; the NMPC: 2.8e-8 against 1.2e-2).
TEST(Tvlqr, OffAxleModelTracksAnOffAxlePlantBetter) {
  const UnicycleReference ref = test::sim_reference(false, 80.0);
  const Vector q_t0 = FullReference(ref, std::vector<double>(3, 0.25)).at(0.0).q;
  const auto m = test::sim2_on_the_off_axle_plant<TvlqrController>("tvlqr", TvlqrParameters{}, test::near_start(q_t0));
  EXPECT_LT(m[1].e_norm_tail_max, 1e-6);
  EXPECT_LT(100.0 * m[1].e_norm_tail_max, m[0].e_norm_tail_max);
}

}  // namespace
}  // namespace ntrailer::baselines
