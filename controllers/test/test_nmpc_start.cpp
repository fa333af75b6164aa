// The RTI's robust start (nmpc/sqp.hpp): one step without the line search is the RTI bit for bit;
// the line search never increases the l1 merit; from a large start where one Gauss–Newton step
// per update folds the chain, several line-searched steps per update converge.
#include <gtest/gtest.h>

#include <algorithm>
#include <ctime>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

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

/// A line search that finds no step (no α ≥ 2⁻¹⁰ meets Armijo's condition) is reported, and the
/// controller makes it a notice of the run, once. With start_tolerance 0 an update iterates until
/// φ_μ no longer decreases: from Sim2's paper start with the default bounds (2 rad/s, 1 m/s) the
/// line search fails in the first update, after 58 steps (measured: in each of the first 10 updates,
/// 20 ms apart, 439 steps in all; with the raised bounds of Sim2Start in 1 of 10).
TEST(NmpcStart, AFailedLineSearchIsReportedAndIsOneNoticeOfTheRun) {
  Sim2Start c;
  c.p = OcpParameters{};  // the default bounds
  const Ocp ocp(FullModel(c.L), c.p);
  StageCache cache;
  const SqpOptions o{100, 0.0, true};
  Trajectory z = ocp.initial_guess(0.0, c.q, c.full, cache);
  const SqpReport r = sqp_iterate(ocp, z, c.q, Input::Zero(), kNoInputBefore, {}, o);
  std::printf("[nmpc start] the line search failed after %d steps (merit %.17g)\n", r.iterations, r.merit.back().before);
  EXPECT_TRUE(r.stats.line_search_failed);
  EXPECT_LT(r.iterations, o.iterations);
  EXPECT_EQ(r.merit.back().alpha, 0.0);
  EXPECT_TRUE(z.u.allFinite() && z.s.allFinite());

  NmpcParameters p;
  p.ocp = c.p;
  p.solver = std::make_shared<SqpHorizonSolver>(o, p.qp);
  RunNotices notices;
  const NmpcController controller(FullModel(c.L), p, &notices);
  NmpcController::State s = controller.make_state();
  for (int k = 0; k < 3; ++k) controller.step(s, k * p.update_period, c.q, c.full);
  EXPECT_GE(s.line_search_failures, 1);
  ASSERT_EQ(notices.texts().size(), 1u);  // once per run, however many updates failed
  EXPECT_EQ(notices.texts()[0].rfind("nmpc: the robust start's line search found no step at the update of t = 0 s", 0), 0u)
      << notices.texts()[0];
  const NmpcController quiet(FullModel(c.L), p);  // no channel: counted only
  NmpcController::State q = quiet.make_state();
  quiet.step(q, 0.0, c.q, c.full);
  EXPECT_EQ(q.line_search_failures, 1);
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

/// The robust start's solver, recording each update's Gauss–Newton steps and CPU time.
class TimedSqp final : public HorizonSolver {
 public:
  TimedSqp(SqpOptions o, std::vector<std::pair<int, double>>& log, int& failed) : o_(o), log_(log), failed_(failed) {}
  IterationStats solve(const Ocp& ocp, Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                       std::any&) const override {
    const std::clock_t c0 = std::clock();
    const SqpReport r = sqp_iterate(ocp, z, q, u_prev, dt_prev, {}, o_);
    log_.emplace_back(r.iterations, double(std::clock() - c0) / CLOCKS_PER_SEC);
    failed_ += r.stats.line_search_failed;
    return r.stats;
  }

 private:
  SqpOptions o_;
  std::vector<std::pair<int, double>>& log_;
  int& failed_;
};

/// The study behind docs/baselines.md §3's cost of the robust start (seconds; run with
/// --gtest_also_run_disabled_tests): Sim2 from the paper's start (default bounds) and backward-folded
/// (raised bounds), 20 ms updates over 20 s; per update the Gauss–Newton steps and the solver's CPU time,
/// and the updates whose line search found no α.
TEST(NmpcStart, DISABLED_CostPerUpdate) {
  const std::vector<double> L(3, 0.25);
  for (const bool folded : {false, true})
    for (const SqpOptions o : {SqpOptions{1, 1e-2, false}, SqpOptions{10, 1e-2, true}, SqpOptions{50, 1e-6, true}}) {
      const UnicycleReference ref = folded ? UnicycleReference(Profile{0, 0, 0, 0}, Profile{-0.2, 0, 0, 0}, {test::kPi, 0.0, 0.0}, 40.0)
                                           : test::sim_reference(false, 40.0);
      const FullReference full(ref, L, {}, 40.0);
      std::vector<std::pair<int, double>> log;
      int failed = 0;
      NmpcParameters p;
      if (folded) p.ocp.omega_max = 10.0, p.ocp.v_max = 5.0;
      p.solver = std::make_shared<TimedSqp>(o, log, failed);
      const NmpcController c(FullModel(L), p);
      NmpcController::State s = c.make_state();
      LoopOptions lo;
      lo.horizon = 20.0;
      const std::vector<double> q0 = folded ? std::vector<double>{0, 0, 0.8, test::kPi, 0, 0} : test::sim_start(false, 3);
      run_local_loop(StandardNTrailer(L), full, q0, lo, [&](double t, const Vector& q) { return c.step(s, t, q, full); });
      double total = 0.0, worst = 0.0, first = 0.0;
      int steps = 0, most = 0;
      for (std::size_t k = 0; k < log.size(); ++k) {
        total += log[k].second, steps += log[k].first;
        worst = std::max(worst, log[k].second), most = std::max(most, log[k].first);
        if (k < 50) first = std::max(first, log[k].second);
      }
      std::printf("[cost %s, {%d, %g, %d}] %zu updates: %.2f steps per update (most %d), CPU mean %.3g ms, max %.3g ms "
                  "(first second %.3g ms); line search failed in %d updates\n",
                  folded ? "backward-folded 10/5" : "sim2", o.iterations, o.tolerance, int(o.line_search), log.size(),
                  double(steps) / log.size(), most, 1e3 * total / log.size(), 1e3 * worst, 1e3 * first, failed);
    }
}

}  // namespace
}  // namespace ntrailer::baselines
