// The sampled model: `substeps` classic RK4 steps of length dt/substeps with u held (zero-order
// hold), x⁺ = F(x, u), and its exact sensitivities A_d = ∂F/∂x, B_d = ∂F/∂u obtained by
// differentiating every RK4 stage (the discrete map's own derivative, not a discretised Jacobian):
//   k_1 = f(x),  k_2 = f(x + h/2 k_1),  k_3 = f(x + h/2 k_2),  k_4 = f(x + h k_3)
//   ∂k_j = A(x_j) ∂x_j + B(x_j),  ∂x_j = I + c_j h ∂k_{j−1},  x⁺ = x + h/6 (k_1 + 2k_2 + 2k_3 + k_4).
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

}  // namespace ntrailer::baselines
