// An independent check of a stage-wise QP's solution (stage_qp.hpp), in long double: the original,
// uncondensed QP — inputs and states, the linearised dynamics as equalities — with a given active
// set taken as equalities, its KKT system
//   [H  Eᵀ  Aᵀ] [w]   [−h]
//   [E  0   0 ] [ν] = [ e]      (E w = e: x_{k+1} − A_k x_k − B_k u_k = c_k;  A w = b: the active sides)
//   [A  0   0 ] [λ]   [ b]
// solved by a sparse LU (one step of iterative refinement) in 64-bit-mantissa arithmetic. If every active row's multiplier has the sign
// of its side (λ ≥ 0 on an upper side, ≤ 0 on a lower one) and every other row holds, that w is the
// QP's solution (the KKT conditions of a convex QP are sufficient), to long double round-off times
// the KKT matrix's conditioning — with no interior-point iterate, barrier or condensing involved.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "nmpc/stage_qp.hpp"

namespace ntrailer::baselines::test {

using LongVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

/// A row of the QP in solve_stage_qp's numbering (u boxes, x bounds, then the general rows) at one side.
struct ActiveRow {
  int row = 0;
  int side = 1;  // +1: upper, −1: lower
};

struct ReferenceSolution {
  LongVector w;                        // (u_0 … u_{H−1}, x_1 … x_H)
  LongVector multipliers;              // per active row (same order)
  long double stationarity = 0.0L;     // max |residual| of the KKT system (all three block rows)
  long double worst_sign = 0.0L;       // min over active rows of side · λ (≥ 0: the right sign)
  long double worst_violation = 0.0L;  // max over all rows of the amount outside its sides
  bool optimal() const { return worst_sign >= 0.0L && worst_violation <= 1e-12L; }
};

/// The active set of a solution by its multipliers (z_u − z_l per row): |z| > threshold.
std::vector<ActiveRow> active_rows(const Eigen::VectorXd& multipliers, double threshold);

ReferenceSolution reference_solution(const StageQp& qp, const std::vector<ActiveRow>& active);

/// From a guessed active set (e.g. a solver's), a primal–dual active-set correction until the
/// reference is certified: the most violated row joins, a row whose multiplier has the wrong sign
/// leaves, one change at a time (at most `changes`). `changed`: how many were made.
ReferenceSolution certified_reference(const StageQp& qp, std::vector<ActiveRow> active, int changes, int& changed);

/// The cost of the stage-wise QP at the inputs u (2H, or any prefix of w of that size) with the
/// states simulated from x_0 in long double (so on the dynamics exactly), and the largest amount
/// by which those inputs and states leave their bounds.
struct Evaluation {
  long double cost = 0.0L, violation = 0.0L;
};
Evaluation evaluate(const StageQp& qp, const LongVector& u);

}  // namespace ntrailer::baselines::test
