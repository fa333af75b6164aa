// The robust start of the real-time iteration (docs/baselines.md §3, "The robust start"). One
// Gauss–Newton step per update (the RTI, ocp.hpp) converges when the horizon starts close to the
// solution and the solution moves slowly; from a large start its first steps are poor Newton steps
// (Gros, Zanon, Quirynen, Bemporad, Diehl 2020, "From linear to nonlinear MPC: bridging the gap via
// the real-time iteration", Int. J. Control 93(1), §4–5: the RTI's contraction needs a start close
// enough; more SQP iterations per sample where it is not). So while the step is large — max |δu| or
// the shooting gaps above `tolerance` — an update takes up to `iterations` Gauss–Newton steps, each
// optionally globalised by a backtracking line search on the l1 exact-penalty merit function
// (Nocedal & Wright 2006, Numerical Optimization, §18.3; §15.4)
//   φ_μ(z) = J(z) + μ v(z),   v(z) = ‖s_0 − q‖₁ + Σ_k ‖F(s_k, u_k) − s_{k+1}‖₁ + (the QP's linear rows' violation),
// the rows being the input box, the first input's rate against the input applied before, the rates
// between stages and |β_i(s_k)| ≤ β_max. The step z ← z + α d with the first α = 1, ½, ¼, … that meets
// Armijo's condition φ_μ(z + αd) ≤ φ_μ(z) + η α D (N&W (18.28), η = 1e-4), where
//   D = ∇Jᵀd − μ v(z)
// bounds φ_μ's directional derivative along the QP's step (N&W (18.29): d solves the linearised gaps,
// and z + d satisfies the linear rows, so v(z + αd) ≤ (1 − α) v(z) to first order), and μ is raised,
// before the search, to (∇Jᵀd + ½ dᵀ∇²J d) / ((1 − ρ) v(z)) with ρ = ½ (N&W (18.36), σ = 1: ∇²J is the
// Gauss–Newton Hessian), so that D ≤ −ρ μ v(z) − ½ dᵀ∇²J d < 0: d is a descent direction of φ_μ.
// J is quadratic, so ∇Jᵀd = (J(z + d) − J(z − d)) / 2 and ½ dᵀ∇²J d = (J(z + d) + J(z − d)) / 2 − J(z).
// With iterations = 1 and no line search this is the RTI, bit for bit.
#pragma once

#include <vector>

#include "nmpc/nmpc.hpp"

namespace ntrailer::baselines {

struct SqpOptions {
  int iterations = 1;       // Gauss–Newton steps per update at most (1: the real-time iteration)
  double tolerance = 1e-2;  // another step only while the last one's max |δu| or its gaps exceed this
  bool line_search = false; // Armijo backtracking on the l1 merit φ_μ (else the full step)
};

/// One line search: φ_μ before and after the accepted step (the same μ), and its α.
struct MeritStep {
  double before = 0.0, after = 0.0, alpha = 1.0, mu = 0.0;
};

struct SqpReport {
  IterationStats stats;  // QP iterations summed; gap_norm: the first step's; step_norm: max |Δu| of the update;
                         // line_search_failed: no α ≥ 2⁻¹⁰ met Armijo's condition, the update stopped there
  int iterations = 0;    // Gauss–Newton steps taken
  std::vector<MeritStep> merit;     // one per line-searched step
};

/// The violation v(z) of φ_μ (above): the gaps' and the linear rows' l1 norm.
double merit_violation(const Ocp& ocp, const Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev);

/// Up to o.iterations Gauss–Newton steps on z in place (the RTI's arguments).
SqpReport sqp_iterate(const Ocp& ocp, Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                      const QpOptions& qp, const SqpOptions& o);

/// The controller's solver with the robust start (nmpc.hpp): sqp_iterate at every update. A failed
/// line search is in the stats it returns; the controller makes it a run notice (NmpcController).
class SqpHorizonSolver final : public HorizonSolver {
 public:
  SqpHorizonSolver(SqpOptions o, QpOptions qp);
  IterationStats solve(const Ocp& ocp, Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                       std::any& memory) const override;

 private:
  SqpOptions o_;
  QpOptions qp_;
};

}  // namespace ntrailer::baselines
