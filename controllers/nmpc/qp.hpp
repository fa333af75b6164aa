// A dense convex QP with box and two-sided general inequality constraints,
//   min ½ xᵀHx + gᵀx   s.t.   lb ≤ x ≤ ub,   cl ≤ C x ≤ cu      (±∞ bounds allowed),
// solved by the interior-point method of interior_point.hpp with J = [I; C]: each iteration
// factorises H + Jᵀ D J by one dense Cholesky. The box rows are the variables themselves, so every
// iterate — and hence the solution — satisfies lb ≤ x ≤ ub to round-off (no clipping anywhere).
#pragma once

#include <Eigen/Dense>

#include "nmpc/interior_point.hpp"

namespace ntrailer::baselines {

struct Qp {
  Eigen::MatrixXd H;  // n×n, symmetric positive definite
  Eigen::VectorXd g;
  Eigen::VectorXd lb, ub;  // n (±inf allowed)
  Eigen::MatrixXd C;       // m×n (m may be 0)
  Eigen::VectorXd cl, cu;  // m (±inf allowed)
};

/// Throws std::invalid_argument on inconsistent sizes or lb > ub; std::runtime_error if H + JᵀDJ
/// loses positive definiteness.
QpResult solve_qp(const Qp& qp, const QpOptions& options = {});

}  // namespace ntrailer::baselines
