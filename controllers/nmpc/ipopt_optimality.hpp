// The optimality conditions at a solution of the Ipopt path (docs/baselines.md §5: is the plan the
// converged solve holds on Sim2's β bound a local minimum?). First order: the KKT residual
// ∇J + ∇gᵀλ − z_L + z_U with Ipopt's multipliers. Second order: the Hessian of the Lagrangian
// (the exact one of eval_h) reduced to the null space of the active constraints — the gaps, the
// fixed s_0, the variable bounds and rate rows within `active_tolerance` of a side — by an
// orthonormal basis Z (QR of the active rows' transpose): Zᵀ∇²L Z positive definite is the
// sufficient condition for a strict local minimum (with strict complementarity); a negative
// eigenvalue makes the point a saddle of the problem, not a minimum.
#pragma once

#include "nmpc/ipopt_ocp.hpp"

namespace ntrailer::baselines {

struct OptimalityCheck {
  double stationarity = 0.0;      // max |∇J + ∇gᵀλ − z_L + z_U|
  double feasibility = 0.0;       // max |g − side| over the equalities and violated rows
  int active_bounds = 0;          // variable bounds counted active (s_0's fixed values not included)
  int active_rows = 0;            // rate rows counted active
  int null_space = 0;             // dimension of the active constraints' null space
  Vector reduced_eigenvalues;     // of Zᵀ∇²L Z, ascending
};

OptimalityCheck optimality_check(const Ocp& ocp, const IpoptSolution& s, const Vector& q,
                                 const PreviousInput& previous = {}, double active_tolerance = 1e-6);

}  // namespace ntrailer::baselines
