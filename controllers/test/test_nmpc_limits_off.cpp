// Study (docs/baselines.md §5, "Limits off"; run with --gtest_also_run_disabled_tests): where the
// first non-finite value appears when Sim2 runs from the paper's start with the input bounds off.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nmpc/nmpc.hpp"
#include "ntrailer/baselines/discretization.hpp"
#include "scenarios.hpp"

namespace ntrailer::baselines {
namespace {

TEST(NmpcLimitsOff, DISABLED_WhereTheFirstNonFiniteValueAppears) {
  const std::vector<double> L(3, 0.25);
  const UnicycleReference ref = test::sim_reference(false, 40.0);
  const FullReference full(ref, L);
  NmpcParameters p;
  p.ocp.omega_max = 1000.0;
  p.ocp.v_max = 1000.0;
  const NmpcController c(FullModel(L), p);
  NmpcController::State s = c.make_state();
  const std::vector<double> q0 = test::sim_start(false, 3);
  Vector q = Eigen::Map<const Vector>(q0.data(), 6);
  const StandardNTrailer plant(L);
  for (int k = 0; k < 400; ++k) {
    const double t = k * p.update_period;
    NmpcController::State before = s;
    Input u;
    try {
      u = c.step(s, t, q, full);
    } catch (const std::exception& e) {
      std::printf("t %.2f: %s\n", t, e.what());
      const Trajectory z = c.ocp().shifted(before.z, t, full, before.terminal);
      int first_bad = -1;
      for (int j = 0; j <= p.ocp.stages && first_bad < 0; ++j)
        if (!z.s.col(j).allFinite()) first_bad = j;
      std::printf("  warm start: max|s| %.3g max|u| %.3g first non-finite node %d; q finite %d\n",
                  z.s.cwiseAbs().maxCoeff(), z.u.cwiseAbs().maxCoeff(), first_bad, int(q.allFinite()));
      for (int j = 0; j < p.ocp.stages; ++j) {
        const DiscreteStep d = rk4_step_sensitivity(c.model(), z.s.col(j), z.u.col(j), p.ocp.stage_dt, p.ocp.substeps);
        if (!d.A.allFinite() || !d.x.allFinite()) {
          std::printf("  linearisation non-finite at stage %d: s %s u %g %g\n", j,
                      "(see below)", z.u(0, j), z.u(1, j));
          break;
        }
      }
      break;
    }
    const Trajectory& z = s.z;
    if (k % 10 == 0 || t > 4.9)
      std::printf("t %.2f: u %.3g %.3g, plan max|ω| %.3g max|v| %.3g max|β| %.3g max|s| %.3g gap %.3g step %.3g qp %d conv %d\n",
                  t, u[0], u[1], z.u.row(0).cwiseAbs().maxCoeff(), z.u.row(1).cwiseAbs().maxCoeff(),
                  z.s.topRows(3).cwiseAbs().maxCoeff(), z.s.cwiseAbs().maxCoeff(), s.last.gap_norm, s.last.step_norm,
                  s.last.qp_iterations, int(s.last.qp_converged));
    Vector next = q;
    for (int i = 0; i < 20; ++i) next = rk4_step(c.model(), next, u, 1e-3, 4);
    q = next;
    if (!q.allFinite()) {
      std::printf("t %.2f: plant state non-finite\n", t);
      break;
    }
  }
}

}  // namespace
}  // namespace ntrailer::baselines
