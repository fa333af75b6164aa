// The interior-point QP: unconstrained optimum, active box bounds with their multipliers (KKT),
// two-sided general rows, and the box holding at the solution to round-off.
#include <gtest/gtest.h>

#include <limits>

#include "nmpc/qp.hpp"

namespace ntrailer::baselines {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Qp random_qp(int n, int m, unsigned seed) {
  std::srand(seed);
  Qp qp;
  const Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
  qp.H = A * A.transpose() + Eigen::MatrixXd::Identity(n, n);
  qp.g = 5.0 * Eigen::VectorXd::Random(n);
  qp.lb = Eigen::VectorXd::Constant(n, -kInf);
  qp.ub = Eigen::VectorXd::Constant(n, kInf);
  qp.C = Eigen::MatrixXd::Random(m, n);
  qp.cl = Eigen::VectorXd::Constant(m, -kInf);
  qp.cu = Eigen::VectorXd::Constant(m, kInf);
  return qp;
}

TEST(Qp, UnconstrainedIsTheLinearSolve) {
  const Qp qp = random_qp(8, 0, 1);
  const QpResult r = solve_qp(qp);
  ASSERT_TRUE(r.converged);
  EXPECT_LT((r.x - qp.H.ldlt().solve(-qp.g)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Qp, ActiveBoxAndRowsSatisfyKkt) {
  Qp qp = random_qp(10, 6, 2);
  qp.lb.setConstant(-0.3);
  qp.ub.setConstant(0.2);
  qp.lb[3] = -kInf;
  qp.cl.setConstant(-0.25);
  qp.cu.setConstant(0.25);
  qp.cu[1] = kInf;
  const QpResult r = solve_qp(qp);
  ASSERT_TRUE(r.converged);
  const Eigen::VectorXd Cx = qp.C * r.x;
  int active = 0;
  for (int i = 0; i < 10; ++i) {
    EXPECT_LE(r.x[i], qp.ub[i] + 1e-14);  // the box holds to round-off: no clip involved
    EXPECT_GE(r.x[i], qp.lb[i] - 1e-14);
    active += std::abs(r.x[i] - qp.ub[i]) < 1e-8 || std::abs(r.x[i] - qp.lb[i]) < 1e-8;
  }
  for (int i = 0; i < 6; ++i) EXPECT_LE(std::abs(Cx[i]), 0.25 + 1e-8);
  EXPECT_GT(active, 0);  // the test exercises active bounds
  // Stationarity H x + g + Jᵀ λ = 0 with λ ≥ 0 on upper, ≤ 0 on lower active sides, 0 on inactive ones.
  const Eigen::VectorXd lam = r.multipliers;
  const Eigen::VectorXd stat = qp.H * r.x + qp.g + lam.head(10) + qp.C.transpose() * lam.tail(6);
  EXPECT_LT(stat.cwiseAbs().maxCoeff(), 1e-8);
  for (int i = 0; i < 10; ++i) {
    if (r.x[i] < qp.ub[i] - 1e-6 && r.x[i] > qp.lb[i] + 1e-6) {
      EXPECT_NEAR(lam[i], 0.0, 1e-7);
    }
    if (lam[i] > 1e-7) {
      EXPECT_NEAR(r.x[i], qp.ub[i], 1e-7);
    }
    if (lam[i] < -1e-7) {
      EXPECT_NEAR(r.x[i], qp.lb[i], 1e-7);
    }
  }
}

TEST(Qp, RejectsInconsistentBounds) {
  Qp qp = random_qp(3, 0, 3);
  qp.lb.setConstant(1.0);
  qp.ub.setConstant(0.0);
  EXPECT_THROW(solve_qp(qp), std::invalid_argument);
}

}  // namespace
}  // namespace ntrailer::baselines
