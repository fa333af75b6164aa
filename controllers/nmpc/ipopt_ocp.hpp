// The same optimal-control problem as the real-time iteration (ocp.hpp), solved to convergence by
// Ipopt: the accuracy reference of the NMPC baseline. Variables w = [s_0 … s_H, u_0 … u_{H−1}];
// s_0 fixed to q by its bounds, the shooting gaps F(s_k, u_k) − s_{k+1} = 0 as equality
// constraints with their exact sparse Jacobian (RK4 sensitivities), |β_i(s_k)| ≤ β_max and the input
// bounds as variable bounds; the input-rate bounds −rate·Δ ≤ u_k − u_{k−1} ≤ rate·Δ (k = 1 … H−1)
// as linear inequality constraints (Jacobian entries ±1), the first input's rate against the input
// applied before intersected into u_0's bounds (Ocp::constraint_rows: the RTI's rows); the
// Hessian of the Lagrangian exact (the default): the cost's constant block-diagonal 2 diag(Q, R),
// P + Pᵀ plus Σ_k λ_kᵀ∇²F_k on each stage's (s_k, u_k) (discretization.hpp,
// rk4_step_weighted_hessian: one dense (n+2)×(n+2) lower triangle per stage), or Ipopt's
// limited-memory quasi-Newton update (L-BFGS learns the constraint curvature; many more
// iterations). Only this file (and the nmpc plugin) link Ipopt.
#pragma once

#include <limits>
#include <string>

#include "nmpc/nmpc.hpp"

namespace ntrailer::baselines {

/// The Lagrangian's Hessian: exact (eval_h) or Ipopt's limited-memory BFGS.
enum class IpoptHessian { exact, limited_memory };

struct IpoptOptions {
  double tolerance = 1e-8;  // Ipopt's tol (L-BFGS stalls near 1e-9 on these problems)
  int max_iterations = 1000;
  int print_level = 0;
  IpoptHessian hessian = IpoptHessian::exact;
};

/// Ipopt's multipliers: of the lower and upper variable bounds (w's layout) and of the constraints
/// (the gaps, then the rate rows 2(k − 1) + j when rates are bounded).
struct IpoptMultipliers {
  Vector zl, zu, lambda;
};

struct IpoptSolution {
  Trajectory z;          // the optimum (the guess's reference, grid and terminal weight)
  IpoptMultipliers multipliers;
  double cost = 0.0;
  int iterations = 0;
  bool solved = false;
  std::string status;
};

/// The input applied before the horizon and the time since it was applied: the first input's rate
/// bound (none by default, as at a run's first update).
struct PreviousInput {
  Input u = Input::Zero();
  double dt = std::numeric_limits<double>::infinity();
};

/// Solves the OCP of `ocp` from the initial guess `guess` (its t0, reference and P define the
/// problem) with s_0 = q. With `warm` multipliers the interior-point method starts from them too
/// (Ipopt's warm_start_init_point, bound pushes 1e-6, μ_0 = 1e-4): a primal guess alone is pushed
/// back into the interior and gains little.
IpoptSolution solve_with_ipopt(const Ocp& ocp, const Trajectory& guess, const Vector& q, const IpoptOptions& o = {},
                               const IpoptMultipliers* warm = nullptr, const PreviousInput& previous = {});

/// The multipliers of a solution moved forward by whole stages, the last stage repeated (the dual
/// counterpart of Ocp::shifted).
IpoptMultipliers shifted(const IpoptMultipliers& m, int state_size, int stages, int by);

}  // namespace ntrailer::baselines

namespace ntrailer::baselines {

/// The NMPC update by Ipopt: the shifted horizon solved to convergence, warm-started from the
/// previous solution's multipliers (shifted by the whole stages elapsed). IterationStats:
/// qp_iterations = Ipopt's iterations, qp_converged = solved.
class IpoptHorizonSolver final : public HorizonSolver {
 public:
  explicit IpoptHorizonSolver(IpoptOptions o = {}) : o_(o) {}
  IterationStats solve(const Ocp& ocp, Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                       std::any& memory) const override;

 private:
  IpoptOptions o_;
};

}  // namespace ntrailer::baselines
