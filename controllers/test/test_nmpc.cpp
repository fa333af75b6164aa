// NMPC (real-time iteration) against core's StandardNTrailer in the local loop: Sim2 from the
// paper's start converges to the circle and the closed-form steady β; with input bounds active
// the applied inputs never exceed them (the bound is a constraint of the QP, nothing is clipped).
#include <gtest/gtest.h>

#include "nmpc/nmpc.hpp"
#include "ntrailer/baselines/local_loop.hpp"
#include "scenarios.hpp"
#include "ntrailer/unicycle_reference.hpp"

namespace ntrailer::baselines {
namespace {

struct NmpcRun {
  LoopMetrics m;
  long updates = 0, qp_iterations = 0;
};

NmpcRun run_nmpc(bool sim1, int N, double horizon, const NmpcParameters& p, std::vector<double> q0 = {}) {
  if (q0.empty()) q0 = test::sim_start(sim1, N);
  NmpcRun r;
  r.m = test::run_law<NmpcController>(sim1, N, horizon, p, q0, [&](const NmpcController::State& s) {
    r.updates = s.updates;
    r.qp_iterations = s.qp_iterations;
  });
  std::printf("[nmpc %s N=%d] tail %.3g settle %.3g max|beta| %.4f max|w0| %.4f max|v0| %.4f e_beta %.3g "
              "step median %.3g max %.3g s, update mean %.3g s, %.1f QP iterations per update\n",
              sim1 ? "sim1" : "sim2", N, r.m.e_norm_tail_max, r.m.settle_time_1e2.value_or(-1), r.m.max_abs_beta,
              r.m.max_abs_omega0, r.m.max_abs_v0, r.m.e_beta_norm_final, r.m.compute.median_s, r.m.compute.max_s,
              r.m.compute.total_s / std::max(1L, r.updates), double(r.qp_iterations) / std::max(1L, r.updates));
  return r;
}

/// The closed-loop tests update every Δ = 0.1 s (5× fewer RTI steps than the default 20 ms, to keep
/// ctest fast); InputBoundsHoldInTheQp runs the default period.
NmpcParameters every_stage() {
  NmpcParameters p;
  p.update_period = p.ocp.stage_dt;
  return p;
}

TEST(Nmpc, Sim2ConvergesFromThePapersStart) {
  const NmpcRun r = run_nmpc(false, 3, 60.0, every_stage());
  ASSERT_FALSE(r.m.jackknifed);
  EXPECT_LT(r.m.e_norm_tail_max, 1e-6);
  EXPECT_NEAR(r.m.beta_final[0], -0.17929, 1e-4);
  EXPECT_NEAR(r.m.beta_final[1], -0.18224, 1e-4);
  EXPECT_NEAR(r.m.beta_final[2], -0.18535, 1e-4);
}

/// On the time-varying Sim1 reference the held (piecewise-constant) stage inputs cannot
/// reproduce u_t(τ) exactly: practical convergence, documented tolerance 1e-3 m.
TEST(Nmpc, Sim1ConvergesPractically) {
  const NmpcRun r = run_nmpc(true, 3, 60.0, every_stage());
  ASSERT_FALSE(r.m.jackknifed);
  EXPECT_LT(r.m.e_norm_tail_max, 1e-3);
  EXPECT_LT(r.m.e_beta_norm_final, 1e-3);
}

/// N = 10 on Sim1's reference from 2 cm beside it, where the cascade jack-knifes (docs/scale.md).
TEST(Nmpc, TenTrailersTrackSim1) {
  const std::vector<double> L(10, 0.25);
  const UnicycleReference ref = test::sim_reference(true, 1.0);
  const NmpcRun r = run_nmpc(true, 10, 30.0, every_stage(), test::near_start(FullReference(ref, L).at(0.0).q));
  ASSERT_FALSE(r.m.jackknifed);
  EXPECT_LT(r.m.e_norm_tail_max, 1e-2);
  EXPECT_LT(r.m.max_abs_beta, 0.5);
}

TEST(Nmpc, InputBoundsHoldInTheQp) {
  NmpcParameters p;
  p.ocp.omega_max = 0.4;
  p.ocp.v_max = 0.25;
  const NmpcRun r = run_nmpc(false, 3, 20.0, p);
  ASSERT_FALSE(r.m.jackknifed);
  EXPECT_LE(r.m.max_abs_omega0, 0.4 * (1 + 1e-12));
  EXPECT_LE(r.m.max_abs_v0, 0.25 * (1 + 1e-12));
  EXPECT_GT(r.m.max_abs_omega0, 0.4 * (1 - 1e-6));  // the bound was active
}

}  // namespace
}  // namespace ntrailer::baselines
