// A convex QP in the stage-wise (sparse, optimal-control) form: with x_0 given,
//   min Σ_{k<H} ½ u_kᵀR_k u_k + r_kᵀu_k + ½ x_{k+1}ᵀQ_k x_{k+1} + q_kᵀx_{k+1}
//   s.t. x_{k+1} = A_k x_k + B_k u_k + c_k,
//        lbu_k ≤ u_k ≤ ubu_k,   lbx_k ≤ x_{k+1} ≤ ubx_k,   lg_k ≤ Cg_k x_k + Dg_k u_k ≤ ug_k   (±∞ allowed).
// Solved by the interior-point method of interior_point.hpp on the variables (u_0 … u_{H−1},
// x_1 … x_H): the start satisfies the dynamics (states by forward simulation) and every Newton
// direction keeps them, so each iteration's reduced Newton system is the equality-constrained LQ
// problem
//   min Σ ½ [Δx_k; Δu_k]ᵀ [Q̃_k S̃_kᵀ; S̃_k R̃_k] [Δx_k; Δu_k] − rhsᵀ Δ   s.t.  Δx_{k+1} = A_k Δx_k + B_k Δu_k, Δx_0 = 0,
// (Q̃, S̃, R̃: the cost plus the barrier terms Jᵀ D J of the stage's rows), solved by the backward
// Riccati recursion
//   R̄_k = R̃_k + B_kᵀP_{k+1}B_k,  S̄_k = S̃_k + B_kᵀP_{k+1}A_k,  K_k = −R̄_k⁻¹S̄_k,  P_k = Q̃_k + A_kᵀP_{k+1}A_k + S̄_kᵀK_k,
// each stage by one Cholesky of its block [R̄ S̄; S̄ᵀ Q̃ + AᵀPA], whose Schur complement is P_k (so P
// stays positive semidefinite however far the barrier weights spread: the dense form's stability),
// and a forward pass: O(H (n + m)³) per iteration where the condensed form (qp.hpp) costs O(H³).
// Mathematically these are the iterates of the condensed form (same start, same rows, the same
// Newton step on the same feasible set); they differ by round-off, and by the tolerance's primal
// scale (max |side| of the state rows: here on x_k, there on x_k less its value at zero input).
#pragma once

#include <vector>

#include "nmpc/interior_point.hpp"

namespace ntrailer::baselines {

/// Stage k: the input u_k and the state x_{k+1} it leads to.
struct QpStage {
  Eigen::MatrixXd A, B;  // x_{k+1} = A x_k + B u_k + c
  Eigen::VectorXd c;
  Eigen::MatrixXd R;  // ½ u_kᵀ R u_k + rᵀ u_k (R positive definite)
  Eigen::VectorXd r;
  Eigen::MatrixXd Q;  // ½ x_{k+1}ᵀ Q x_{k+1} + qᵀ x_{k+1} (Q positive semidefinite)
  Eigen::VectorXd q;
  Eigen::VectorXd lbu, ubu;  // on u_k
  Eigen::VectorXd lbx, ubx;  // on x_{k+1}
  Eigen::MatrixXd Cg, Dg;    // rows on (x_k, u_k); 0 rows allowed (stage 0: x_0 enters the sides)
  Eigen::VectorXd lg, ug;
};

struct StageQp {
  Eigen::VectorXd x0;
  std::vector<QpStage> stages;
};

/// The solution's x is (u_0 … u_{H−1}, x_1 … x_H); objective: the cost above (x_0's terms omitted).
/// Throws std::invalid_argument on inconsistent sizes or a lower side above its upper side,
/// std::runtime_error if a stage's R̄_k loses positive definiteness.
QpResult solve_stage_qp(const StageQp& qp, const QpOptions& options = {});

}  // namespace ntrailer::baselines
