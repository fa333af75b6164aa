// NMPC (real-time iteration) against core's StandardNTrailer in the local loop: Sim2 from the
// paper's start converges to the circle and the closed-form steady β; with input bounds active
// the applied inputs never exceed them (the bound is a constraint of the QP, nothing is clipped).
#include <gtest/gtest.h>

#include <algorithm>

#include "nmpc/nmpc.hpp"
#include "ntrailer/baselines/discretization.hpp"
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

/// The stage-wise (Riccati) form of the QP against the condensed one along one closed loop: Sim2
/// from the paper's start on the nominal model with the condensed controller's inputs; at every
/// update the Riccati form starts from a copy of the condensed controller's state (the same
/// horizon, measurement and held input), so each update compares one QP solved both ways.
struct FormComparison {
  double max_input_difference = 0.0;  // max |u_riccati − u_condensed| over the updates
  int differing_iteration_counts = 0;
  int updates = 0, unconverged = 0;
  int max_iterations = 0;  // of either form's QP at one update
};

FormComparison riccati_against_condensed(NmpcParameters p, double horizon) {
  const std::vector<double> L(3, 0.25);
  const UnicycleReference ref = test::sim_reference(false, horizon + 20.0);
  const FullReference full(ref, L);
  p.ocp.qp_form = QpForm::condensed;
  const NmpcController dense(L, p);
  p.ocp.qp_form = QpForm::riccati;
  const NmpcController stage(L, p);
  NmpcController::State sd = dense.make_state();
  const std::vector<double> q0 = test::sim_start(false, 3);
  Vector q = Eigen::Map<const Vector>(q0.data(), static_cast<Eigen::Index>(q0.size()));  // N + 3
  FormComparison f;
  for (double t = 0.0; t < horizon; t += p.update_period) {
    NmpcController::State ss = sd;
    const Input ud = dense.step(sd, t, q, full), us = stage.step(ss, t, q, full);
    f.max_input_difference = std::max(f.max_input_difference, (ud - us).cwiseAbs().maxCoeff());
    f.differing_iteration_counts += sd.last.qp_iterations != ss.last.qp_iterations;
    f.max_iterations = std::max({f.max_iterations, sd.last.qp_iterations, ss.last.qp_iterations});
    f.unconverged += !sd.last.qp_converged + !ss.last.qp_converged;
    ++f.updates;
    q = rk4_step(dense.model(), q, ud, p.update_period, 4);
  }
  std::printf("[riccati vs condensed] %d updates: max |du| %.3g, %d differing iteration counts, %d unconverged, "
              "at most %d QP iterations\n",
              f.updates, f.max_input_difference, f.differing_iteration_counts, f.unconverged, f.max_iterations);
  return f;
}

/// The two forms take the same steps (the same interior-point iterates up to round-off): from the
/// paper's Sim2 start with the input bounds active at first, 151 updates. Both converge to the QP
/// tolerance 1e-10 on the scaled KKT residuals, i.e. to about 1e-7 in the inputs (the dual residual
/// ≤ 1e-10 · (1 + max|g|), max|g| up to ~1e3, the reduced Hessian's curvature ≥ 2 r = 2): measured
/// 2.0e-8, one update one iteration apart.
TEST(Nmpc, RiccatiFormTakesTheCondensedFormsSteps) {
  const FormComparison f = riccati_against_condensed(every_stage(), 15.0);
  EXPECT_LT(f.max_input_difference, 1e-7);
  EXPECT_LE(f.differing_iteration_counts, 3);
  EXPECT_EQ(f.unconverged, 0);
}

/// With rate bounds the Riccati form augments the state by the previous input and takes the rate
/// rows as stage rows on (x̃_k, δu_k) (ocp_qp.cpp): the condensed form's rows, start and Newton
/// steps, so the same iterates up to round-off. Sim2 from the paper's start, 30 stages, 3 rad/s²
/// and 1 m/s² (both active at first), 151 updates: inputs within 1e-7 (measured 2.7e-9), iteration
/// counts equal but for ≤ 3 updates (measured: all equal), every QP converged.
TEST(Nmpc, RiccatiFormWithRateBoundsTakesTheCondensedFormsSteps) {
  NmpcParameters p = every_stage();
  p.ocp.stages = 30;
  p.ocp.omega_rate_max = 3.0;
  p.ocp.v_rate_max = 1.0;
  const FormComparison f = riccati_against_condensed(p, 15.0);
  EXPECT_EQ(f.updates, 151);
  EXPECT_LT(f.max_input_difference, 1e-7);
  EXPECT_LE(f.differing_iteration_counts, 3);
  EXPECT_EQ(f.unconverged, 0);
}

/// The OCP's rows have one description (Ocp::constraint_rows) that both QP forms read: u_0's box
/// with its rate against the input before intersected, the other inputs' box, rate·Δ between stages,
/// ±β_max on the nodes 1 … H; the QPs' sides are those less the horizon's values.
TEST(Nmpc, BothQpFormsReadTheOcpsConstraintRows) {
  const std::vector<double> L(3, 0.25);
  const UnicycleReference ref = test::sim_reference(false, 30.0);
  const FullReference full(ref, L, {}, 30.0);
  OcpParameters p;
  p.stages = 6;
  p.omega_rate_max = 3.0;
  p.v_rate_max = 1.0;
  const Ocp ocp(FullModel(L), p);
  StageCache cache;
  const Vector q = Eigen::Map<const Vector>(test::sim_start(false, 3).data(), 6);
  const Trajectory z = ocp.initial_guess(0.0, q, full, cache);
  const Input before(1.9, -0.2);
  const ConstraintRows r = ocp.constraint_rows(before, 0.1);
  EXPECT_EQ(r.input_lo.col(0), Input(1.9 - 3.0 * 0.1, -0.2 - 1.0 * 0.1));  // |u_0 − before| ≤ (3, 1)·0.1 in the box
  EXPECT_EQ(r.input_hi.col(0), Input(2.0, -0.1));
  EXPECT_EQ(r.input_hi.col(3), Input(2.0, 1.0));
  ASSERT_EQ(r.rate_lo.cols(), p.stages - 1);
  EXPECT_EQ(r.rate_hi.col(2), Input(3.0 * p.stage_dt, 1.0 * p.stage_dt));
  EXPECT_EQ(r.joint_lo.rows(), 3);
  EXPECT_TRUE((r.joint_hi.array() == 2.6).all());
  const RtiQp qp = ocp.qp_data(z, q, before, 0.1);
  const Eigen::Map<const Vector> u(z.u.data(), 2 * p.stages), lo(r.input_lo.data(), 2 * p.stages);
  EXPECT_EQ(qp.condensed.lb, Vector(lo - u));
  for (int k = 0; k < p.stages; ++k) {
    const QpStage& st = qp.stagewise.stages[k];
    EXPECT_EQ(st.lbu, Vector(r.input_lo.col(k) - z.u.col(k)));
    EXPECT_EQ(st.ubx.head(3), Vector(r.joint_hi.col(k) - z.s.col(k + 1).head(3)));
    if (k > 0) {
      EXPECT_EQ(st.ug, Vector(r.rate_hi.col(k - 1) - (z.u.col(k) - z.u.col(k - 1))));
    }
  }
  EXPECT_EQ(Ocp(FullModel(L), OcpParameters{}).constraint_rows(before, 0.1).rate_lo.cols(), 0);  // no rate bounds
}

/// Tight rates, 1 rad/s² and 0.3 m/s², at the default 20 ms period (51 updates, 1 s): with
/// Mehrotra's rule as is, some QPs of both forms end at the iteration limit (the dual residual at
/// its round-off floor just above the tolerance while μ is driven to 1e-25: QpOptions::centring_floor);
/// with the centring target floored at tolerance / 10 (the default) every QP of both forms converges
/// and the forms agree to 1e-7.
TEST(Nmpc, TightRateBoundsConvergeWithTheCentringFloor) {
  NmpcParameters p;
  p.ocp.omega_rate_max = 1.0;
  p.ocp.v_rate_max = 0.3;
  p.qp.centring_floor = 0.0;
  const FormComparison plain = riccati_against_condensed(p, 1.01);
  p.qp.centring_floor = 0.1 * p.qp.tolerance;
  const FormComparison floored = riccati_against_condensed(p, 1.01);
  EXPECT_EQ(floored.updates, 51);
  EXPECT_GT(plain.unconverged, 0);  // the failure the floor removes
  EXPECT_EQ(floored.unconverged, 0);
  EXPECT_LT(floored.max_input_difference, 1e-7);
}

/// The off-axle model with every b_i = 0 against the standard model: at each of 151 updates from
/// the paper's Sim2 start (bounds active at first) both controllers start from the same state
/// (a copy of the standard one's), so each update compares one RTI step on the two models.
TEST(Nmpc, ZeroHitchOffsetsTakeTheStandardSteps) {
  const std::vector<double> L(3, 0.25);
  const NmpcParameters p = every_stage();
  const UnicycleReference ref = test::sim_reference(false, 35.0);
  const FullReference full(ref, L);
  const NmpcController standard(L, p), zero(FullModel(L, {0.0, 0.0, 0.0}), p);
  ASSERT_TRUE(zero.model().off_axle());
  NmpcController::State ss = standard.make_state();
  const std::vector<double> q0 = test::sim_start(false, 3);
  Vector q = Eigen::Map<const Vector>(q0.data(), 6);
  double max_du = 0.0;
  for (int k = 0; k <= 150; ++k) {
    const double t = k * p.update_period;
    NmpcController::State sz = ss;
    const Input us = standard.step(ss, t, q, full), uz = zero.step(sz, t, q, full);
    max_du = std::max(max_du, (us - uz).cwiseAbs().maxCoeff());
    EXPECT_EQ(ss.last.qp_iterations, sz.last.qp_iterations) << "update " << k;
    q = rk4_step(standard.model(), q, us, p.update_period, 4);
  }
  std::printf("[zero offsets vs standard] 151 updates: max |du| %.3g\n", max_du);
  EXPECT_LT(max_du, 1e-12);
}

/// Fig. 7's plant (0.01 m hitch offsets) on Sim2 from the paper's start: the NMPC whose model and
/// reference are the off-axle chain converges; the standard-model NMPC on the same plant keeps a
/// posture error (its model and its β_t are off by O(b)) — measured in docs/baselines.md.
TEST(Nmpc, OffAxleModelTracksAnOffAxlePlantBetter) {
  const auto m = test::sim2_on_the_off_axle_plant<NmpcController>("nmpc", every_stage(), test::sim_start(false, 3));
  EXPECT_LT(m[1].e_norm_tail_max, 1e-6);
  EXPECT_LT(100.0 * m[1].e_norm_tail_max, m[0].e_norm_tail_max);
}

}  // namespace
}  // namespace ntrailer::baselines
