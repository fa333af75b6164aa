// The RTI's robust start (nmpc/sqp.hpp): one step without the line search is the RTI bit for bit;
// the line search never increases the l1 merit; from a large start where one Gauss–Newton step
// per update folds the chain, several line-searched steps per update converge.
#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "nmpc/sqp.hpp"
#include "scenarios.hpp"

namespace ntrailer::baselines {
namespace {

constexpr double kNoInputBefore = std::numeric_limits<double>::infinity();  // the first update's dt_prev

/// Sim2's reference and paper start (θ_0 = π, β = 0) with the scenario study's raised bounds.
struct Sim2Start {
  std::vector<double> L = std::vector<double>(3, 0.25);
  UnicycleReference ref = test::sim_reference(false, 30.0);
  FullReference full{ref, L, {}, 30.0};
  Vector q = Eigen::Map<const Vector>(test::sim_start(false, 3).data(), 6);
  OcpParameters p = [] {
    OcpParameters o;
    o.omega_max = 10.0;
    o.v_max = 5.0;
    return o;
  }();
};

TEST(NmpcStart, OneStepWithoutLineSearchIsTheRti) {
  const Sim2Start c;
  const Ocp ocp(FullModel(c.L), c.p);
  StageCache cache;
  Trajectory rti = ocp.initial_guess(0.0, c.q, c.full, cache);
  Trajectory sqp = rti;
  const IterationStats a = ocp.iterate(rti, c.q, Input::Zero(), kNoInputBefore);
  const SqpReport b = sqp_iterate(ocp, sqp, c.q, Input::Zero(), kNoInputBefore, {}, {});
  EXPECT_EQ(b.iterations, 1);
  EXPECT_TRUE(b.merit.empty());
  EXPECT_EQ(a.qp_iterations, b.stats.qp_iterations);
  EXPECT_TRUE((rti.u.array() == sqp.u.array()).all());  // bit for bit
  EXPECT_TRUE((rti.s.array() == sqp.s.array()).all());
}

/// From Sim2's start with the raised bounds the first updates' full steps are far from the
/// solution: the line search cuts some of them (α < 1), and no accepted step raises φ_μ.
TEST(NmpcStart, LineSearchNeverIncreasesTheMerit) {
  const Sim2Start c;
  const Ocp ocp(FullModel(c.L), c.p);
  StageCache cache;
  const SqpOptions o{8, 1e-6, true};
  Trajectory z = ocp.initial_guess(0.0, c.q, c.full, cache);
  int steps = 0, shortened = 0;
  for (int update = 0; update < 5; ++update) {
    if (update > 0) z = ocp.shifted(z, 0.1 * update, c.full, cache);
    const SqpReport r = sqp_iterate(ocp, z, c.q, Input::Zero(), kNoInputBefore, {}, o);
    for (const MeritStep& m : r.merit) {
      ++steps;
      shortened += m.alpha < 1.0;
      EXPECT_LE(m.after, m.before) << "update " << update << " α " << m.alpha;
      EXPECT_GT(m.alpha, 0.0);
    }
  }
  std::printf("[nmpc start] %d line-searched steps, %d shortened\n", steps, shortened);
  EXPECT_GT(steps, 5);
  EXPECT_GT(shortened, 0);
}

/// backward-folded's start (docs/scenarios.md: reversing along a line, β_3(0) = 0.8 rad) with the
/// scenario study's raised bounds, an update every 0.1 s for 4 s (short, for ctest): one
/// Gauss–Newton step per update jack-knifes at 3.66 s; ten line-searched steps per update while
/// the step is large converge (‖ē‖ 0.05 at 4 s, the fold never beyond the start's 0.8 rad) and
/// give the same run with either QP form. (Measured: RTI jack-knife at 3.66 s, max|β| 2.81;
/// robust ‖ē‖(4 s) 0.0505, max|β| 0.800.)
LoopMetrics backward_folded(QpForm form, const SqpOptions* start) {
  const std::vector<double> L(3, 0.25);
  const UnicycleReference ref(Profile{0, 0, 0, 0}, Profile{-0.2, 0, 0, 0}, {test::kPi, 0.0, 0.0}, 24.0);
  const FullReference full(ref, L, {}, 24.0);
  NmpcParameters p;
  p.update_period = p.ocp.stage_dt;
  p.ocp.omega_max = 10.0;
  p.ocp.v_max = 5.0;
  p.ocp.qp_form = form;
  if (start != nullptr) p.solver = std::make_shared<SqpHorizonSolver>(*start, p.qp);
  const NmpcController c(FullModel(L), p);
  NmpcController::State s = c.make_state();
  LoopOptions o;
  o.horizon = 4.0;
  const LoopMetrics m = run_local_loop(StandardNTrailer(L), full, {0, 0, 0.8, test::kPi, 0, 0}, o,
                                       [&](double t, const Vector& q) { return c.step(s, t, q, full); });
  std::printf("[backward-folded %s, %s] ‖ē‖(end) %.4g, max|β| %.4f, jack-knife %d at %.3f s\n",
              form == QpForm::riccati ? "riccati" : "condensed", start ? "robust start" : "RTI", m.e_norm_final,
              m.max_abs_beta, m.jackknifed, m.t_end);
  return m;
}

TEST(NmpcStart, ConvergesFromAFoldedStartWhereTheRtiJackknifes) {
  const SqpOptions robust{10, 1e-2, true};
  const LoopMetrics rti = backward_folded(QpForm::riccati, nullptr);
  const LoopMetrics riccati = backward_folded(QpForm::riccati, &robust);
  const LoopMetrics condensed = backward_folded(QpForm::condensed, &robust);
  EXPECT_TRUE(rti.jackknifed);
  for (const LoopMetrics* m : {&riccati, &condensed}) {
    EXPECT_FALSE(m->jackknifed);
    EXPECT_LT(m->e_norm_final, 0.1);
    EXPECT_LT(m->max_abs_beta, 0.81);
  }
  EXPECT_NEAR(riccati.e_norm_final, condensed.e_norm_final, 1e-6);
}

}  // namespace
}  // namespace ntrailer::baselines
