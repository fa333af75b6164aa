// The stage-wise QP (Riccati recursion inside the interior-point method) against the dense form of
// the same problem, condensed here by hand: the same solution and iteration count, every iterate
// on the dynamics, the input box held to round-off; and with rows coupling states and inputs.
#include <gtest/gtest.h>

#include <limits>

#include "nmpc/qp.hpp"
#include "nmpc/stage_qp.hpp"

namespace ntrailer::baselines {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// H stages, n states, 2 inputs: random contracting dynamics, |u| ≤ 0.3, x_0 bounded in [−0.2, 0.2]
/// (the first state), and with `rows` the row x_k[1] + u_k[0] ∈ [−0.25, 0.25] at every stage (at
/// stage 0 with the given x_0).
StageQp random_stage_qp(int H, int n, bool rows, unsigned seed) {
  std::srand(seed);
  StageQp qp;
  qp.x0 = 0.1 * VectorXd::Random(n);
  for (int k = 0; k < H; ++k) {
    QpStage s;
    s.A = 0.9 * MatrixXd::Identity(n, n) + 0.05 * MatrixXd::Random(n, n);
    s.B = MatrixXd::Random(n, 2);
    s.c = 0.02 * VectorXd::Random(n);
    s.R = 0.1 * MatrixXd::Identity(2, 2);
    s.r = 0.1 * VectorXd::Random(2);
    const MatrixXd W = MatrixXd::Random(n, n);
    s.Q = W * W.transpose();
    s.q = VectorXd::Random(n);
    s.lbu = VectorXd::Constant(2, -0.3);
    s.ubu = VectorXd::Constant(2, 0.3);
    s.lbx = VectorXd::Constant(n, -kInf);
    s.ubx = VectorXd::Constant(n, kInf);
    s.lbx[0] = -0.2;
    s.ubx[0] = 0.2;
    const int ng = rows ? 1 : 0;
    s.Cg = MatrixXd::Zero(ng, n);
    s.Dg = MatrixXd::Zero(ng, 2);
    s.lg = VectorXd::Constant(ng, -0.25);
    s.ug = VectorXd::Constant(ng, 0.25);
    if (ng) {
      s.Cg(0, 1) = 1.0;
      s.Dg(0, 0) = 1.0;
    }
    qp.stages.push_back(s);
  }
  return qp;
}

/// The same problem in δU alone: x = G U + g, rows [x_k bounds; general rows] as C U.
struct Dense {
  Qp qp;
  MatrixXd G;  // x_1 … x_H
  VectorXd g;
};

Dense condense(const StageQp& sq) {
  const int H = static_cast<int>(sq.stages.size()), n = static_cast<int>(sq.x0.size());
  Dense d;
  d.G = MatrixXd::Zero(n * H, 2 * H);
  d.g = VectorXd(n * H);
  MatrixXd Gk = MatrixXd::Zero(n, 2 * H);
  VectorXd gk = sq.x0;
  for (int k = 0; k < H; ++k) {
    const QpStage& s = sq.stages[k];
    Gk = s.A * Gk;
    Gk.middleCols(2 * k, 2) += s.B;
    gk = s.A * gk + s.c;
    d.G.middleRows(n * k, n) = Gk;
    d.g.segment(n * k, n) = gk;
  }
  Qp& qp = d.qp;
  qp.H = MatrixXd::Zero(2 * H, 2 * H);
  qp.g = VectorXd::Zero(2 * H);
  std::vector<VectorXd> cl, cu;
  std::vector<MatrixXd> C;
  for (int k = 0; k < H; ++k) {
    const QpStage& s = sq.stages[k];
    const auto Gx = d.G.middleRows(n * k, n);
    const VectorXd gx = d.g.segment(n * k, n);
    qp.H.block(2 * k, 2 * k, 2, 2) += s.R;
    qp.g.segment(2 * k, 2) += s.r;
    qp.H += Gx.transpose() * s.Q * Gx;
    qp.g += Gx.transpose() * (s.Q * gx + s.q);
    C.push_back(Gx);
    cl.push_back(s.lbx - gx);
    cu.push_back(s.ubx - gx);
    if (s.lg.size() > 0) {  // Cg x_k + Dg u_k, x_k = row block k − 1 (x_0 given)
      MatrixXd row = k > 0 ? MatrixXd(s.Cg * d.G.middleRows(n * (k - 1), n)) : MatrixXd::Zero(1, 2 * H);
      row.middleCols(2 * k, 2) += s.Dg;
      C.push_back(row);
      const VectorXd off = s.Cg * (k > 0 ? VectorXd(d.g.segment(n * (k - 1), n)) : sq.x0);
      cl.push_back(s.lg - off);
      cu.push_back(s.ug - off);
    }
  }
  int m = 0;
  for (const MatrixXd& c : C) m += static_cast<int>(c.rows());
  qp.C.resize(m, 2 * H);
  qp.cl.resize(m);
  qp.cu.resize(m);
  for (std::size_t i = 0, r = 0; i < C.size(); r += C[i].rows(), ++i) {
    qp.C.middleRows(r, C[i].rows()) = C[i];
    qp.cl.segment(r, C[i].rows()) = cl[i];
    qp.cu.segment(r, C[i].rows()) = cu[i];
  }
  qp.lb.resize(2 * H);
  qp.ub.resize(2 * H);
  for (int k = 0; k < H; ++k) {
    qp.lb.segment(2 * k, 2) = sq.stages[k].lbu;
    qp.ub.segment(2 * k, 2) = sq.stages[k].ubu;
  }
  return d;
}

void expect_same_solution(const StageQp& sq) {
  const int H = static_cast<int>(sq.stages.size()), n = static_cast<int>(sq.x0.size());
  const Dense d = condense(sq);
  const QpResult dense = solve_qp(d.qp);
  const QpResult stage = solve_stage_qp(sq);
  ASSERT_TRUE(dense.converged);
  ASSERT_TRUE(stage.converged);
  EXPECT_EQ(stage.iterations, dense.iterations);
  const VectorXd U = stage.x.head(2 * H), X = stage.x.tail(n * H);
  EXPECT_LT((U - dense.x).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((X - (d.G * U + d.g)).cwiseAbs().maxCoeff(), 1e-10);  // on the dynamics
  int active = 0;
  for (int k = 0; k < H; ++k)
    for (int j = 0; j < 2; ++j) {
      const double u = U[2 * k + j];
      EXPECT_LE(u, 0.3 + 1e-15);  // the box holds to round-off: no clip involved
      EXPECT_GE(u, -0.3 - 1e-15);
      active += std::abs(std::abs(u) - 0.3) < 1e-8;
    }
  for (int k = 0; k < H; ++k) EXPECT_LE(std::abs(X[n * k]), 0.2 + 1e-8);
  EXPECT_GT(active, 0);  // the test exercises active bounds
  // The objectives differ by the constant of the states at zero input.
  const VectorXd w0 = (VectorXd(n * H + 2 * H) << VectorXd::Zero(2 * H), d.g).finished();
  double c0 = 0.0;
  for (int k = 0; k < H; ++k) {
    const QpStage& s = sq.stages[k];
    const VectorXd x = w0.segment(2 * H + n * k, n);
    c0 += 0.5 * x.dot(s.Q * x) + s.q.dot(x);
  }
  EXPECT_NEAR(stage.objective - c0, dense.objective, 1e-8 * (1 + std::abs(dense.objective)));
}

TEST(StageQp, MatchesTheCondensedFormWithBoundsOnInputsAndStates) {
  for (unsigned seed : {1u, 2u, 3u}) expect_same_solution(random_stage_qp(12, 4, false, seed));
}

TEST(StageQp, MatchesTheCondensedFormWithStageRows) {
  for (unsigned seed : {4u, 5u}) expect_same_solution(random_stage_qp(15, 5, true, seed));
}

TEST(StageQp, RejectsInconsistentSizesAndSides) {
  StageQp qp = random_stage_qp(3, 3, false, 6);
  qp.stages[1].q.resize(2);
  EXPECT_THROW(solve_stage_qp(qp), std::invalid_argument);
  qp = random_stage_qp(3, 3, false, 6);
  qp.stages[2].lbu[0] = 1.0;
  EXPECT_THROW(solve_stage_qp(qp), std::invalid_argument);
}

}  // namespace
}  // namespace ntrailer::baselines
