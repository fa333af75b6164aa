// The same optimal-control problem as the real-time iteration (ocp.hpp), solved to convergence by
// Ipopt: the accuracy reference of the NMPC baseline. Variables w = [s_0 … s_H, u_0 … u_{H−1}];
// s_0 fixed to q by its bounds, the shooting gaps F(s_k, u_k) − s_{k+1} = 0 as equality
// constraints with their exact sparse Jacobian (RK4 sensitivities), |β_i(s_k)| ≤ β_max and the input
// bounds as variable bounds; the Hessian of the Lagrangian by Ipopt's limited-memory quasi-Newton
// update (the cost is quadratic, the constraint curvature is what L-BFGS learns). Input-rate bounds
// are not part of this path (refused). Only this file (and the nmpc plugin) link Ipopt.
#pragma once

#include <string>

#include "nmpc/ocp.hpp"

namespace ntrailer::baselines {

struct IpoptOptions {
  double tolerance = 1e-8;  // Ipopt's tol (L-BFGS stalls near 1e-9 on these problems)
  int max_iterations = 1000;
  int print_level = 0;
};

struct IpoptSolution {
  Trajectory z;          // the optimum (the guess's reference, grid and terminal weight)
  double cost = 0.0;
  int iterations = 0;
  bool solved = false;
  std::string status;
};

/// Solves the OCP of `ocp` from the initial guess `guess` (its t0, reference and P define the
/// problem) with s_0 = q.
IpoptSolution solve_with_ipopt(const Ocp& ocp, const Trajectory& guess, const Vector& q, const IpoptOptions& o = {});

}  // namespace ntrailer::baselines
