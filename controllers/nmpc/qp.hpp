// A dense convex QP with box and two-sided general inequality constraints,
//   min ½ xᵀHx + gᵀx   s.t.   lb ≤ x ≤ ub,   cl ≤ C x ≤ cu      (±∞ bounds allowed),
// solved by Mehrotra's predictor–corrector primal–dual interior-point method. With y = J x,
// J = [I; C], every finite bound side j gets a slack s_j > 0 and a multiplier z_j > 0; each
// iteration solves the reduced Newton system
//   (H + Jᵀ D J) Δx = r,   D = Z_l S_l⁻¹ + Z_u S_u⁻¹
// by one Cholesky factorisation (shared by predictor and corrector). The start is strictly inside
// the box, and because box rows are linear their residual stays zero: every iterate — and hence
// the solution — satisfies lb ≤ x ≤ ub to round-off (no clipping anywhere).
#pragma once

#include <Eigen/Dense>

namespace ntrailer::baselines {

struct Qp {
  Eigen::MatrixXd H;  // n×n, symmetric positive definite
  Eigen::VectorXd g;
  Eigen::VectorXd lb, ub;  // n (±inf allowed)
  Eigen::MatrixXd C;       // m×n (m may be 0)
  Eigen::VectorXd cl, cu;  // m (±inf allowed)
};

struct QpOptions {
  int max_iterations = 60;
  double tolerance = 1e-10;  // on the scaled KKT residuals and the mean complementarity
};

struct QpResult {
  Eigen::VectorXd x;
  int iterations = 0;
  bool converged = false;
  double objective = 0.0;
  Eigen::VectorXd multipliers;  // per row of J = [I; C]: z_u − z_l (> 0: upper bound active)
};

/// Throws std::invalid_argument on inconsistent sizes or lb > ub; std::runtime_error if H + JᵀDJ
/// loses positive definiteness.
QpResult solve_qp(const Qp& qp, const QpOptions& options = {});

}  // namespace ntrailer::baselines
