// A dual number a + b ε (ε² = 0): a value with one tangent, Eigen's forward-mode AutoDiffScalar
// with a fixed one-element derivative (no heap). Carried through the model's exact Jacobians
// (FullModel::jacobians<Dual>) and the RK4 sensitivities, it gives their derivative along one
// direction: the second derivatives the exact Hessian of the Ipopt path is built from
// (discretization.hpp, rk4_step_weighted_hessian).
#pragma once

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

namespace ntrailer::baselines {

using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

}  // namespace ntrailer::baselines
