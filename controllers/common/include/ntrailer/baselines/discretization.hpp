// The sampled model: `substeps` classic RK4 steps of length dt/substeps with u held (zero-order
// hold), x⁺ = F(x, u), and its exact sensitivities A_d = ∂F/∂x, B_d = ∂F/∂u obtained by
// differentiating every RK4 stage (the discrete map's own derivative, not a discretised Jacobian):
//   k_1 = f(x),  k_2 = f(x + h/2 k_1),  k_3 = f(x + h/2 k_2),  k_4 = f(x + h k_3)
//   ∂k_j = A(x_j) ∂x_j + B(x_j),  ∂x_j = I + c_j h ∂k_{j−1},  x⁺ = x + h/6 (k_1 + 2k_2 + 2k_3 + k_4).
// Second order (the exact Hessian of the Ipopt path's Lagrangian): for multipliers λ of the n
// components of F, ∇²_z (λᵀF), z = (x, u), column j being λᵀ ∂S/∂z_j with S = ∂F/∂z; the
// recursion above is differentiated along z_j by running it on dual numbers (dual.hpp), n + 2
// passes. Chosen over nested forward mode on f (a Hessian per scalar, (n+2)² per operation) and
// over forward-over-adjoint (cheaper by about n/4 at large N, but a reverse sweep through the
// RK4 stages written and checked by hand): it reuses the checked first-order code as is.
#pragma once

#include "ntrailer/baselines/full_model.hpp"

namespace ntrailer::baselines {

struct DiscreteStep {
  Vector x;   // F(x, u)
  Matrix A;   // ∂F/∂x (n×n)
  Matrix B;   // ∂F/∂u (n×2)
};

/// F(x, u) only.
Vector rk4_step(const FullModel& m, const Vector& x, const Input& u, double dt, int substeps);
/// F(x, u) with its sensitivities.
DiscreteStep rk4_step_sensitivity(const FullModel& m, const Vector& x, const Input& u, double dt, int substeps);
/// ∇²_{(x,u)} λᵀF(x, u), (n+2)×(n+2) symmetric, rows and columns in the order (x, u).
Matrix rk4_step_weighted_hessian(const FullModel& m, const Vector& x, const Input& u, double dt, int substeps,
                                 const Vector& lambda);

}  // namespace ntrailer::baselines
