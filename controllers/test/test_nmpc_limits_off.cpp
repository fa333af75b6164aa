// Study (docs/baselines.md §5, "Limits off"; run with --gtest_also_run_disabled_tests): where the
// first non-finite value appears when Sim2 runs from the paper's start with the input bounds off
// (1000 rad/s, 1000 m/s; the local loop of the tests, as `ntrailer run`: 1 ms, RK4 × 4); and the
// controller's end of such a run: a failed update ends it with the reason and the horizon's size.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "nmpc/nmpc.hpp"
#include "scenarios.hpp"

namespace ntrailer::baselines {
namespace {

/// One update's horizon after its iteration: the nodes' size and the plan's inputs.
void print_update(double t, const NmpcController::State& s, int N) {
  const Trajectory& z = s.z;
  std::printf("t %.2f: u_0 (%.3g, %.3g), plan max|ω_0| %.3g max|v_0| %.3g, nodes max|β| %.3g max|s| %.3g; gap %.3g "
              "step %.3g, QP %d iterations converged %d\n",
              t, s.held[0], s.held[1], z.u.row(0).cwiseAbs().maxCoeff(), z.u.row(1).cwiseAbs().maxCoeff(),
              z.s.topRows(N).cwiseAbs().maxCoeff(), z.s.cwiseAbs().maxCoeff(), s.last.gap_norm, s.last.step_norm,
              s.last.qp_iterations, int(s.last.qp_converged));
}

TEST(NmpcLimitsOff, DISABLED_WhereTheFirstNonFiniteValueAppears) {
  const std::vector<double> L(3, 0.25);
  const UnicycleReference ref = test::sim_reference(false, 40.0);
  const FullReference full(ref, L);
  NmpcParameters p;
  p.ocp.omega_max = 1000.0;
  p.ocp.v_max = 1000.0;
  const NmpcController c(FullModel(L), p);
  NmpcController::State s = c.make_state();
  LoopOptions o;
  o.horizon = 8.0;
  long printed = 0;
  try {
    run_local_loop(StandardNTrailer(L), full, test::sim_start(false, 3), o, [&](double t, const Vector& q) {
      const Input u = c.step(s, t, q, full);
      if (s.updates != printed && (s.updates % 25 == 0 || t > 4.5)) print_update(t, s, 3), printed = s.updates;
      return u;
    });
  } catch (const std::exception& e) {
    std::printf("ended: %s\n", e.what());
  }
}

/// A solver failing as the limits-off run's last updates do: the QP's factorisation throws on the
/// overflowing nodes (the riccati form), or its step comes back non-finite (the condensed form).
class FailingSolver final : public HorizonSolver {
 public:
  explicit FailingSolver(bool throws) : throws_(throws) {}
  IterationStats solve(const Ocp& ocp, Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                       std::any&) const override {
    if (z.t0 == 0.0) return ocp.iterate(z, q, u_prev, dt_prev);  // the first update: a good plan
    if (throws_) throw std::runtime_error("solve_stage_qp: non-finite stage block");
    z.u(0, 0) = std::numeric_limits<double>::quiet_NaN();
    return {60, false, 1.0, 1.0};
  }

 private:
  bool throws_;
};

/// The second update fails on a horizon with β_3 = 16.7 rad at a node: the run ends naming the
/// cause, the horizon's size and the QP before; the first update's plan keeps |β| ≤ β_max.
TEST(NmpcLimitsOff, AFailedUpdateEndsTheRunWithTheReason) {
  const std::vector<double> L(3, 0.25);
  const UnicycleReference ref = test::sim_reference(false, 30.0);
  const FullReference full(ref, L);
  const std::vector<double> q0 = test::sim_start(false, 3);
  const Vector q = Eigen::Map<const Vector>(q0.data(), 6);
  for (const bool throws : {true, false}) {
    NmpcParameters p;
    p.solver = std::make_shared<FailingSolver>(throws);
    const NmpcController c(FullModel(L), p);
    NmpcController::State s = c.make_state();
    c.step(s, 0.0, q, full);
    EXPECT_LE(s.z.s.topRows(3).cwiseAbs().maxCoeff(), p.ocp.beta_max + 1e-9);
    s.z.s(2, 9) = 16.7;  // where the limits-off run's nodes were at 5.14 s
    try {
      c.step(s, p.ocp.stage_dt, q, full);  // one whole stage on: the nodes shift exactly
      FAIL() << "the failed update returned a plan";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(throws ? "nmpc: the prediction diverged: solve_stage_qp: non-finite stage block (the horizon "
                                   "before the update: max|beta| 16.7 rad"
                                 : "nmpc: the prediction diverged: the plan's first input is not finite (its QP not "
                                   "converged after 60 iterations) (the horizon before the update: max|beta| 16.7 rad"),
                std::string::npos)
          << what;
      EXPECT_NE(what.find("the previous QP converged"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace ntrailer::baselines
