// Which form of the RTI's QP is accurate at long horizons (docs/baselines.md §3, "Which form is
// right"): both forms' answers against an independent reference — the original, uncondensed QP's
// KKT system with the final active set, solved in long double (qp_reference.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "nmpc/nmpc.hpp"
#include "ntrailer/baselines/discretization.hpp"
#include "qp_reference.hpp"
#include "scenarios.hpp"

namespace ntrailer::baselines {
namespace {

/// One QP solved both ways and by the reference.
struct FormErrors {
  double condensed = 0.0, riccati = 0.0;  // max |u − u_ref| of each form's inputs
  double forms = 0.0;                     // max |u_condensed − u_riccati|
  long double cost_condensed = 0.0L, cost_riccati = 0.0L;  // cost above the reference's
  bool optimal = false;                   // the reference certified (KKT signs and feasibility)
  long double stationarity = 0.0L;
  int active = 0, changed = 0;  // rows in the reference's active set; changes from the solver's
};

FormErrors compare(const RtiQp& qp, const QpOptions& o) {
  const QpResult c = solve_qp(qp.condensed, o), r = solve_stage_qp(qp.stagewise, o);
  const int nu = static_cast<int>(c.x.size());
  const std::vector<test::ActiveRow> active = test::active_rows(r.multipliers, 1e-6);
  int changed = 0;
  const test::ReferenceSolution ref = test::certified_reference(qp.stagewise, active, 20, changed);
  const test::LongVector uref = ref.w.head(nu);
  const test::Evaluation best = test::evaluate(qp.stagewise, uref);
  FormErrors e;
  e.condensed = static_cast<double>((c.x.cast<long double>() - uref).cwiseAbs().maxCoeff());
  e.riccati = static_cast<double>((r.x.head(nu).cast<long double>() - uref).cwiseAbs().maxCoeff());
  e.forms = (c.x - r.x.head(nu)).cwiseAbs().maxCoeff();
  e.cost_condensed = test::evaluate(qp.stagewise, c.x.cast<long double>()).cost - best.cost;
  e.cost_riccati = test::evaluate(qp.stagewise, r.x.head(nu).cast<long double>()).cost - best.cost;
  e.optimal = ref.optimal();
  e.stationarity = ref.stationarity;
  e.active = static_cast<int>(ref.multipliers.size());
  e.changed = changed;
  return e;
}

/// The RTI's QPs along Sim2 from the paper's start with the condensed controller's inputs (as
/// test_nmpc.cpp's riccati_against_condensed): `visit(update, qp)` at every update.
template <class Visit>
void along_sim2(NmpcParameters p, int updates, Visit&& visit) {
  const std::vector<double> L(3, 0.25);
  const UnicycleReference ref = test::sim_reference(false, updates * p.update_period + 30.0);
  const FullReference full(ref, L);
  p.ocp.qp_form = QpForm::condensed;
  const NmpcController dense(L, p);
  NmpcController::State sd = dense.make_state();
  const std::vector<double> q0 = test::sim_start(false, 3);
  Vector q = Eigen::Map<const Vector>(q0.data(), static_cast<Eigen::Index>(q0.size()));
  for (int k = 0; k < updates; ++k) {
    const double t = k * p.update_period;
    NmpcController::State s = sd;
    const double dt_prev = s.started ? t - s.t_applied : std::numeric_limits<double>::infinity();
    const Trajectory z = s.started ? dense.ocp().shifted(s.z, t, full, s.terminal)
                                   : dense.ocp().initial_guess(t, q, full, s.terminal);
    visit(k, dense.ocp().qp_data(z, q, s.held, dt_prev));
    q = rk4_step(dense.model(), q, dense.step(sd, t, q, full), p.update_period, 4);
  }
}

/// How each form sees the QP's conditioning: the condensed Hessian 2GᵀW̄G + 2R̄ (cond₂), the largest
/// entry of G (the prediction's growth over the horizon), and the stage-wise form's Riccati
/// recursion on the cost alone: the largest cond₂ of R̄_k = R_k + B_kᵀP_{k+1}B_k and ‖P_k‖.
struct Conditioning {
  double condensed = 0.0, G = 0.0, riccati = 0.0, P = 0.0;
};

Conditioning conditioning(const RtiQp& qp) {
  auto cond = [](const Matrix& M) {
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Matrix>(M).singularValues();
    return sv[0] / sv[sv.size() - 1];
  };
  Conditioning c{cond(qp.condensed.H), qp.G.cwiseAbs().maxCoeff()};
  Matrix P = qp.stagewise.stages.back().Q;
  for (int k = static_cast<int>(qp.stagewise.stages.size()) - 1; k >= 0; --k) {
    const QpStage& s = qp.stagewise.stages[k];
    const Matrix R = s.R + s.B.transpose() * P * s.B, S = s.B.transpose() * P * s.A;
    c.riccati = std::max(c.riccati, cond(R));
    c.P = std::max(c.P, P.norm());
    P = s.A.transpose() * P * s.A - S.transpose() * R.llt().solve(S);
    if (k > 0) P += qp.stagewise.stages[k - 1].Q;
  }
  return c;
}

/// The finding on one QP: the fifth update from the paper's Sim2 start with 80 stages (8 s of
/// reversing, where the trailers' angles are unstable). The condensed Hessian carries GᵀPG with G's
/// entries grown to ~1e3 over the horizon: cond₂ ~1e11 (the prediction's growth squared), and its
/// inputs are ~1e-5 off the true solution; the Riccati recursion's blocks R̄_k have cond₂ < 100 and
/// its inputs are within 1e-8. (Measured: cond₂ 7.7e10 against 17; condensed 5.7e-6 off, riccati
/// 8.6e-10; the reference certified.)
TEST(QpAccuracy, RiccatiFormIsAccurateWhereCondensingIsIllConditioned) {
  NmpcParameters p;
  p.ocp.stages = 80;
  along_sim2(p, 5, [&](int k, const RtiQp& qp) {
    if (k < 4) return;
    const Conditioning c = conditioning(qp);
    const FormErrors e = compare(qp, p.qp);
    std::printf("[H=80 update 4] cond condensed %.3g, Riccati max cond R̄ %.3g; |u − u_ref| condensed %.3g, "
                "riccati %.3g\n", c.condensed, c.riccati, e.condensed, e.riccati);
    ASSERT_TRUE(e.optimal);
    EXPECT_LT(e.stationarity, 1e-12L);
    EXPECT_GT(c.condensed, 1e10);
    EXPECT_LT(c.riccati, 100.0);
    EXPECT_LT(e.riccati, 1e-8);
    EXPECT_GT(e.condensed, 1e-6);  // the condensed form's round-off, ~ε · cond
  });
}

/// The study behind docs/baselines.md §3 (minutes: run with --gtest_also_run_disabled_tests).
TEST(QpAccuracy, DISABLED_Study) {
  for (const int stages : {20, 40, 80}) {
    NmpcParameters p;
    p.ocp.stages = stages;
    FormErrors worst;
    int at = -1, uncertified = 0;
    along_sim2(p, 151, [&](int k, const RtiQp& qp) {
      const FormErrors e = compare(qp, p.qp);
      uncertified += !e.optimal;
      if (e.forms > worst.forms) worst = e, at = k;
      const Conditioning c = conditioning(qp);
      std::printf("H=%d update %3d: cond condensed %.3g, max|G| %.3g, Riccati max cond R̄ %.3g, max ‖P‖ %.3g, max|g| %.3g\n",
                  stages, k, c.condensed, c.G, c.riccati, c.P, qp.condensed.g.cwiseAbs().maxCoeff());
      std::printf("H=%d update %3d: |du| forms %.3g, condensed %.3g, riccati %.3g from the reference; cost above "
                  "it %.3Lg / %.3Lg; active %d (%d changed), certified %d, stationarity %.3Lg\n",
                  stages, k, e.forms, e.condensed, e.riccati, e.cost_condensed, e.cost_riccati, e.active, e.changed, e.optimal,
                  e.stationarity);
    });
    std::printf("H=%d worst at update %d: forms %.3g, condensed %.3g, riccati %.3g; %d uncertified\n", stages, at,
                worst.forms, worst.condensed, worst.riccati, uncertified);
  }
}

/// The study behind docs/baselines.md §5, "Why sim2-offaxle-nmpc's transient at H = 20 is
/// ill-conditioned" (seconds: run with --gtest_also_run_disabled_tests): along the off-axle Sim2 of
/// configs/baselines/sim2-offaxle-nmpc.yaml (the defaults: H = 20, 20 ms, the Riccati form, floor
/// 1e-11; the off-axle chain as plant and model), per update cond₂ of the condensed Hessian and the
/// Riccati blocks R̄_k (as `conditioning` above), and how far each QP's first input moves when only
/// the centring floor changes (1e-11 → 3e-11) — one QP's sensitivity, against the closed loop's
/// ×10 per 0.1 s between the two runs.
TEST(QpAccuracy, DISABLED_OffAxleConditioning) {
  const std::vector<double> L(3, 0.25), b(3, 0.01);
  const FullModel model(L, b);
  const UnicycleReference ref = test::sim_reference(false, 40.0);
  const FullReference full(ref, L, b, 40.0);
  const NmpcParameters p;
  const NmpcController c(model, p);
  NmpcController::State s = c.make_state();
  const std::vector<double> q0 = test::sim_start(false, 3);
  Vector q = Eigen::Map<const Vector>(q0.data(), static_cast<Eigen::Index>(q0.size()));
  QpOptions other = p.qp;
  other.centring_floor = 3e-11;
  Conditioning worst;
  double worst_du = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double t = k * p.update_period;
    NmpcController::State w = s;
    const double dt_prev = w.started ? t - w.t_applied : std::numeric_limits<double>::infinity();
    const Trajectory z = w.started ? c.ocp().shifted(w.z, t, full, w.terminal) : c.ocp().initial_guess(t, q, full, w.terminal);
    const RtiQp qp = c.ocp().qp_data(z, q, w.held, dt_prev);
    const Conditioning cd = conditioning(qp);
    const QpResult a = solve_stage_qp(qp.stagewise, p.qp), o = solve_stage_qp(qp.stagewise, other);
    const double du = (a.x.head(2) - o.x.head(2)).cwiseAbs().maxCoeff();
    int at_bound = 0;
    for (int j = 0; j < 2 * p.ocp.stages; ++j)
      at_bound += std::min(a.x[j] - qp.stagewise.stages[j / 2].lbu[j % 2], qp.stagewise.stages[j / 2].ubu[j % 2] - a.x[j]) < 1e-6;
    std::printf("offaxle t %5.2f: cond condensed %.3g, max|G| %.3g, max cond R̄ %.3g, max ‖P‖ %.3g; floor 1e-11 → 3e-11: "
                "|Δu_0| %.3g (%d / %d iterations); inputs at a bound %d of %d\n",
                t, cd.condensed, cd.G, cd.riccati, cd.P, du, a.iterations, o.iterations, at_bound, 2 * p.ocp.stages);
    worst = {std::max(worst.condensed, cd.condensed), std::max(worst.G, cd.G), std::max(worst.riccati, cd.riccati),
             std::max(worst.P, cd.P)};
    worst_du = std::max(worst_du, du);
    q = rk4_step(model, q, c.step(s, t, q, full), p.update_period, 20);
  }
  std::printf("offaxle worst: cond condensed %.3g, max|G| %.3g, max cond R̄ %.3g, max ‖P‖ %.3g, |Δu_0| %.3g\n",
              worst.condensed, worst.G, worst.riccati, worst.P, worst_du);
}

}  // namespace
}  // namespace ntrailer::baselines
