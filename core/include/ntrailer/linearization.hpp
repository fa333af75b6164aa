// Local stability of the sampled closed loop about its steady motion on a constant-curvature
// reference (a line or a circle: ω_t, v_t constant). In the frame of the reference the motion is
// an equilibrium — β = β_t (flatness), ē = 0, controller states at rest — and the one-sample map of
// the deviations is time-invariant; its Jacobian A (central differences of the real controller and
// plant code) decides local exponential stability: spectral radius ρ(A) < 1. For a time-varying
// reference (Sim1) the same test at frozen (ω_t(τ), v_t(τ)) is the usual frozen-time indicator.
// A map that is not differentiable there (non-Lipschitz differentiators) is detected and has no verdict.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "ntrailer/cascade_controller.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/simulator.hpp"

namespace ntrailer {

struct SampledLinearization {
  double omega_t = 0.0, v_t = 0.0;   // the reference the loop was linearised on
  Eigen::MatrixXd A;                  // δX(t_{k+1}) = A δX(t_k)
  std::vector<std::string> coordinates;  // names of δX: beta_i, theta, x_r, y_r, then controller states
  Eigen::VectorXcd eigenvalues;       // of A, by decreasing modulus
  double spectral_radius = 0.0;       // ρ(A)
  double rate = 0.0;                  // ln ρ / h [1/s]: the slowest decay (< 0) or fastest growth
  /// max |A(δ) − A(δ/10)| / max(1, max |A|): differences at two step sizes disagree when the map is
  /// not differentiable at the steady motion (Levant's differentiator: |e|^(1/2) terms).
  double inconsistency = 0.0;
  bool differentiable() const { return inconsistency < 1e-2; }
  bool stable() const { return differentiable() && spectral_radius < 1.0; }
};

/// Linearises the loop of `controller` on `plant` (nominal: the controller's lengths must be the
/// plant's, no hitch offsets) about steady motion with (ω_t, v_t), sampled with `options`
/// (sample period, RK4 substeps). Throws std::invalid_argument when there is no such motion.
SampledLinearization linearize_sampled(const Plant& plant, const CascadeController& controller, double omega_t,
                                       double v_t, const SimulationOptions& options);

}  // namespace ntrailer
