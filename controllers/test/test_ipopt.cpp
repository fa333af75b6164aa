// The real-time iteration's problem solved two ways on a short horizon (H = 10, Δ = 0.1 s):
// Gauss–Newton SQP (the RTI step repeated without shifting) and Ipopt agree on the optimal cost;
// warm-starting Ipopt from the previous horizon shifted (primal and dual) takes fewer iterations than
// a cold start; with input-rate bounds both keep them and agree. The exact Hessian of the
// Lagrangian: each stage's ∇²(λᵀF) against central differences of the exact gradient (A, B)ᵀλ, and
// Ipopt with it against Ipopt with L-BFGS (the same optimum, fewer iterations).
#include <gtest/gtest.h>

#include <limits>

#include "nmpc/ipopt_ocp.hpp"
#include "nmpc/ipopt_optimality.hpp"
#include "ntrailer/baselines/discretization.hpp"
#include "scenarios.hpp"
#include "ntrailer/unicycle_reference.hpp"

namespace ntrailer::baselines {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Problem {
  std::vector<double> L = std::vector<double>(3, 0.25);
  UnicycleReference ref = test::sim_reference(true, 30.0);
  FullReference full{ref, L};
  OcpParameters p = [] {
    OcpParameters p;
    p.stages = 10;
    p.omega_max = 0.4;  // active in the first stages from the displaced start below
    return p;
  }();
  Ocp ocp{L, p};
  /// q_t(t) displaced by 0.15 m in x, 0.2 rad in θ_N and 0.1 rad in β_1.
  Vector start(double t) const {
    Vector q = full.at(t).q;
    q[0] += 0.1;
    q[3] += 0.2;
    q[4] += 0.15;
    return q;
  }
};

/// Ipopt on the problem at t from q, cold from the reference.
IpoptSolution solve_cold(const Problem& pr, double t, const Vector& q, const IpoptOptions& o = {}) {
  StageCache cache;
  return solve_with_ipopt(pr.ocp, pr.ocp.initial_guess(t, q, pr.full, cache), q, o);
}

Trajectory sqp(const Ocp& ocp, Trajectory z, const Vector& q, int& iterations, const PreviousInput& prev = {}) {
  for (iterations = 1; iterations <= 50; ++iterations)
    if (ocp.iterate(z, q, prev.u, prev.dt).step_norm < 1e-12) break;
  return z;
}

TEST(NmpcIpopt, GaussNewtonSqpAndIpoptAgreeOnTheCost) {
  const Problem pr;
  StageCache cache;
  const Vector q = pr.start(5.0);
  const Trajectory guess = pr.ocp.initial_guess(5.0, q, pr.full, cache);
  Trajectory rti = guess;
  pr.ocp.iterate(rti, q, Input::Zero(), kInf);  // one real-time iteration from the reference
  int iterations = 0;
  const Trajectory z = sqp(pr.ocp, guess, q, iterations);
  const IpoptSolution s = solve_with_ipopt(pr.ocp, guess, q);
  ASSERT_TRUE(s.solved) << "Ipopt status " << s.status;
  const double J = pr.ocp.cost(z);
  std::printf("[nmpc ipopt] SQP cost %.12g (%d iterations), Ipopt %.12g (%d iterations), one RTI from the "
              "reference %.12g; |omega_0| bound active: %d\n",
              J, iterations, s.cost, s.iterations, pr.ocp.cost(rti), z.u.row(0).cwiseAbs().maxCoeff() > 0.4 - 1e-6);
  EXPECT_LT(pr.ocp.infeasibility(z, q), 1e-10);
  EXPECT_NEAR(J, s.cost, 1e-6 * std::max(1.0, J));  // stated tolerance: 1e-6 relative
  EXPECT_LT((z.u - s.z.u).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_NEAR(z.u.row(0).cwiseAbs().maxCoeff(), 0.4, 1e-9);  // the bound is active at the optimum
}

/// The rate bounds are constraints of Ipopt's problem (linear rows on consecutive inputs, the first
/// input against the one applied 0.1 s before): 1 rad/s² and 0.5 m/s² from the displaced start,
/// the previous input the reference's. Ipopt's inputs keep every rate to Ipopt's primal accuracy:
/// its sides relaxed by bound_relax_factor · max(1, |side|) = 1e-8 and the violation of the relaxed
/// rows within tol = 1e-8, so at most 2e-8 outside a side (measured 2.0e-8); the ω rate is active, and the Gauss–Newton SQP with the same rate rows reaches the same cost (1e-6
/// relative, the tolerance of the test above) and inputs (1e-4).
TEST(NmpcIpopt, RateBoundsHoldAndSqpAndIpoptAgree) {
  Problem pr;
  pr.p.omega_rate_max = 1.0;
  pr.p.v_rate_max = 0.5;
  const Ocp ocp(pr.L, pr.p);
  StageCache cache;
  const Vector q = pr.start(5.0);
  const PreviousInput prev{pr.full.at(4.9).u, 0.1};
  const Trajectory guess = ocp.initial_guess(5.0, q, pr.full, cache);
  int iterations = 0;
  const Trajectory z = sqp(ocp, guess, q, iterations, prev);
  const IpoptSolution s = solve_with_ipopt(ocp, guess, q, {}, nullptr, prev);
  ASSERT_TRUE(s.solved) << "Ipopt status " << s.status;
  const Eigen::Vector2d band(0.1, 0.05);  // rate · Δ
  Matrix du(2, pr.p.stages);  // u_k − u_{k−1}, u_{−1} = prev.u
  du.col(0) = s.z.u.col(0) - prev.u;
  du.rightCols(pr.p.stages - 1) = s.z.u.rightCols(pr.p.stages - 1) - s.z.u.leftCols(pr.p.stages - 1);
  const Eigen::Vector2d peak = du.cwiseAbs().rowwise().maxCoeff();
  const double J = ocp.cost(z);
  std::printf("[nmpc ipopt rates] SQP cost %.12g (%d iterations), Ipopt %.12g (%d iterations); max |du_k| - band "
              "%.3g (omega), %.3g (v); max |u_sqp - u_ipopt| %.3g\n",
              J, iterations, s.cost, s.iterations, peak[0] - band[0], peak[1] - band[1],
              (z.u - s.z.u).cwiseAbs().maxCoeff());
  for (int j = 0; j < 2; ++j) EXPECT_LE(peak[j], band[j] + 2e-8) << "channel " << j;
  EXPECT_GT(peak[0], band[0] * (1 - 1e-6));  // the ω rate is active
  EXPECT_LT(ocp.infeasibility(z, q), 1e-10);
  EXPECT_NEAR(J, s.cost, 1e-6 * std::max(1.0, J));
  EXPECT_LT((z.u - s.z.u).cwiseAbs().maxCoeff(), 1e-4);
}

/// ∇²(λᵀF) of one RK4 stage map (Δ = 0.1 s, 2 substeps, off the reference: β up to 0.3 rad, both
/// inputs nonzero) against central differences of the exact gradient g(z) = (A, B)ᵀλ with step
/// 1e-5: truncation h²/6·|∂³(λᵀF)| ≈ 2e-11·O(1) and round-off ε|g|/h ≈ 1e-11·O(1), so 1e-8 absolute
/// on entries of order 1 (the Hessian's largest entry is checked to be of that order).
void expect_hessian_matches_differences(const FullModel& m) {
  const int n = m.state_size();
  Vector x(n), lambda(n);
  for (int i = 0; i < n; ++i) x[i] = 0.3 * std::sin(1.3 * i + 0.2), lambda[i] = std::cos(0.9 * i) - 0.3;
  const Input u(0.35, -0.6);
  const auto gradient = [&](const Vector& z) {
    const DiscreteStep d = rk4_step_sensitivity(m, z.head(n), z.tail<2>(), 0.1, 2);
    Matrix J(n, n + 2);
    J << d.A, d.B;
    return Vector(J.transpose() * lambda);
  };
  Vector z(n + 2);
  z << x, u;
  const Matrix H = rk4_step_weighted_hessian(m, x, u, 0.1, 2, lambda);
  const double h = 1e-5;
  double worst = 0.0;
  for (int j = 0; j < n + 2; ++j) {
    Vector zp = z, zm = z;
    zp[j] += h;
    zm[j] -= h;
    worst = std::max(worst, ((gradient(zp) - gradient(zm)) / (2 * h) - H.col(j)).cwiseAbs().maxCoeff());
  }
  std::printf("[nmpc ipopt hessian] N = %d: max |H| %.3g, max |H - FD| %.3g\n", m.trailers(), H.cwiseAbs().maxCoeff(),
              worst);
  EXPECT_GT(H.cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT(worst, 1e-8);
  EXPECT_EQ(H, H.transpose());
}

TEST(NmpcIpopt, StageHessianMatchesDifferencesOfTheExactGradient) {
  expect_hessian_matches_differences(FullModel(std::vector<double>(3, 0.25)));
  expect_hessian_matches_differences(FullModel(std::vector<double>(10, 0.25)));
  expect_hessian_matches_differences(FullModel({0.25, 0.3, 0.2}, {0.05, -0.04, 0.06}));
}

/// Ipopt with the exact Hessian and with L-BFGS from the same cold start reach the same optimum
/// (1e-6 relative, as above); the exact one in fewer iterations.
TEST(NmpcIpopt, ExactHessianTakesFewerIterationsThanLbfgs) {
  const Problem pr;
  const Vector q = pr.start(5.0);
  IpoptOptions lbfgs;
  lbfgs.hessian = IpoptHessian::limited_memory;
  const IpoptSolution exact = solve_cold(pr, 5.0, q);
  const IpoptSolution learnt = solve_cold(pr, 5.0, q, lbfgs);
  ASSERT_TRUE(exact.solved) << "status " << exact.status;
  ASSERT_TRUE(learnt.solved) << "status " << learnt.status;
  std::printf("[nmpc ipopt hessian] cold start, H = 10: exact %d iterations (cost %.12g), L-BFGS %d (%.12g)\n",
              exact.iterations, exact.cost, learnt.iterations, learnt.cost);
  EXPECT_LT(exact.iterations, learnt.iterations);
  EXPECT_NEAR(exact.cost, learnt.cost, 1e-6 * std::max(1.0, exact.cost));
}

/// The H = 10 problem's Ipopt solution meets the optimality conditions: the KKT residual within
/// Ipopt's tolerance (1e-8 scaled; 1e-6 absolute here), and the exact Hessian reduced to the null
/// space of the active constraints positive definite (the ω bound active on u_0): a strict local minimum.
TEST(NmpcIpopt, SolutionMeetsTheSecondOrderConditions) {
  const Problem pr;
  const Vector q = pr.start(5.0);
  const IpoptSolution s = solve_cold(pr, 5.0, q);
  ASSERT_TRUE(s.solved);
  const OptimalityCheck c = optimality_check(pr.ocp, s, q);
  std::printf("[nmpc ipopt kkt] stationarity %.3g, feasibility %.3g, %d active bounds, null space %d, reduced "
              "Hessian eigenvalues %.3g ... %.3g\n",
              c.stationarity, c.feasibility, c.active_bounds, c.null_space, c.reduced_eigenvalues.minCoeff(),
              c.reduced_eigenvalues.maxCoeff());
  EXPECT_LT(c.stationarity, 1e-6);
  EXPECT_LT(c.feasibility, 1e-8);
  EXPECT_GE(c.active_bounds, 1);
  EXPECT_EQ(c.null_space, 2 * pr.p.stages - c.active_bounds);
  EXPECT_GT(c.reduced_eigenvalues.minCoeff(), 0.0);
}

/// Solves the problem from `guess` with either Hessian and prints each answer and its optimality
/// conditions; returns the costs (exact, L-BFGS).
std::pair<double, double> solve_both_ways(const Ocp& ocp, const Trajectory& guess, const Vector& q, const char* name) {
  IpoptOptions lbfgs;
  lbfgs.hessian = IpoptHessian::limited_memory;
  std::pair<double, double> costs;
  for (const IpoptOptions& o : {IpoptOptions{}, lbfgs}) {
    const IpoptSolution s = solve_with_ipopt(ocp, guess, q, o);
    const OptimalityCheck c = optimality_check(ocp, s, q);
    const bool exact = o.hessian == IpoptHessian::exact;
    (exact ? costs.first : costs.second) = s.cost;
    std::printf("[nmpc ipopt fold] %s, %s: status %s, %d iterations, cost %.10g, u_0 (%.4g, %.4g), min beta_3 %.4f; "
                "stationarity %.3g, %d active bounds, null space %d, reduced eigenvalues %.4g %.4g ... %.4g "
                "(%ld negative)\n",
                name, exact ? "exact" : "L-BFGS", s.status.c_str(), s.iterations, s.cost, s.z.u(0, 0), s.z.u(1, 0),
                s.z.s.row(2).minCoeff(), c.stationarity, c.active_bounds, c.null_space, c.reduced_eigenvalues[0],
                c.reduced_eigenvalues[1], c.reduced_eigenvalues.maxCoeff(),
                static_cast<long>((c.reduced_eigenvalues.array() < 0).count()));
  }
  return costs;
}

/// Sim2 from the paper's start (configs/baselines/sim2-nmpc.yaml: H = 20, Δ = 0.1 s, 100 terminal
/// stages, bounds 2, 1, 2.6). (1) The first update, cold from the reference, with either Hessian.
/// (2) The L-BFGS closed loop of docs/baselines.md §5 (fifth session) held the chain folded at
/// 10 s, β_3 on its bound −2.6, v_0 ≈ 5e-12: its state at 10 s (its timeseries, 17 digits); the
/// problem there from the folded plan (nodes held at q, u = 0) and from the reference, either
/// Hessian, each answer's optimality conditions. Run by hand (≈ 5 s: the L-BFGS solves).
TEST(NmpcIpopt, DISABLED_Sim2FoldStudy) {
  const std::vector<double> L(3, 0.25);
  const UnicycleReference ref = test::sim_reference(false, 60.0);
  const FullReference full(ref, L);
  const Ocp ocp(L, OcpParameters{});
  StageCache cache;
  const std::vector<double> start = test::sim_start(false, 3);
  const Vector q0 = Eigen::Map<const Vector>(start.data(), 6);
  const auto [first_exact, first_lbfgs] = solve_both_ways(ocp, ocp.initial_guess(0.0, q0, full, cache), q0, "t = 0");
  Vector q(6);
  q << 0.008499668843594781, -0.560478578458606, -2.6000000259997864, 2.4244216377867667, -0.889689500953149,
      -0.06574292859446883;
  Trajectory folded = ocp.initial_guess(10.0, q, full, cache);
  folded.s = q.replicate(1, folded.s.cols());
  folded.s.row(2) = folded.s.row(2).cwiseMax(-ocp.parameters().beta_max);
  folded.u.setZero();
  const auto [fold_exact, fold_lbfgs] = solve_both_ways(ocp, folded, q, "t = 10 from the folded plan");
  const auto [ref_exact, ref_lbfgs] = solve_both_ways(ocp, ocp.initial_guess(10.0, q, full, cache), q, "t = 10 from the reference");
  EXPECT_NEAR(fold_exact, fold_lbfgs, 1e-6 * fold_exact);
  EXPECT_NEAR(ref_exact, ref_lbfgs, 1e-6 * ref_exact);
  EXPECT_LT(fold_exact, ref_exact);  // the fold is the better of the two minima found at 10 s
  // At the first update the two Hessians end in different strict local minima, L-BFGS in the lower one.
  EXPECT_GT(first_exact, first_lbfgs * (1 + 1e-6));
}

TEST(NmpcIpopt, WarmStartReducesIterations) {
  const Problem pr;
  StageCache cache;
  const Vector q0 = pr.start(5.0);
  const IpoptSolution first = solve_cold(pr, 5.0, q0);
  ASSERT_TRUE(first.solved);
  // The plant moves on by one stage under the optimal first input; the next problem at t = 5.1.
  const Vector q1 = rk4_step(pr.ocp.model(), q0, first.z.u.col(0), 0.1, 4);
  const IpoptSolution cold = solve_with_ipopt(pr.ocp, pr.ocp.initial_guess(5.1, q1, pr.full, cache), q1);
  const IpoptMultipliers duals = shifted(first.multipliers, pr.ocp.state_size(), pr.p.stages, 1);
  const IpoptSolution warm = solve_with_ipopt(pr.ocp, pr.ocp.shifted(first.z, 5.1, pr.full, cache), q1, {}, &duals);
  const IpoptSolution primal = solve_with_ipopt(pr.ocp, pr.ocp.shifted(first.z, 5.1, pr.full, cache), q1);
  ASSERT_TRUE(cold.solved);
  ASSERT_TRUE(warm.solved) << "status " << warm.status << " after " << warm.iterations;
  std::printf("[nmpc ipopt] iterations at t = 5.1: cold %d, primal warm start %d, primal-dual warm start %d\n",
              cold.iterations, primal.iterations, warm.iterations);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.cost, cold.cost, 1e-6 * std::max(1.0, cold.cost));
}

}  // namespace
}  // namespace ntrailer::baselines
