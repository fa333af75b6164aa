// Gains for the SCM cascade from a linear design. Linearised about straight backward or forward
// motion (β = 0, ē = 0, speed v), the N-trailer with the cascade is a single-input LTI system:
//   β̇_1 = ω_0 − a_1 β_1,   β̇_i = a_{i−1} β_{i−1} − a_i β_i,   θ̇ = a_N β_N,   ẏ = v θ,   a_i = v / L_i,
// (θ, y: heading and lateral deviation of the last trailer), and the cascade (8), (11) with β̇_d := 0
// and a linear outer law ω_dN = −c_θ θ − c_y y is the state feedback ω_0 = −K x with
//   K_βi = k_i Π_{j<i} m_j,   K_θ = c_θ Π m_j,   K_y = c_y Π m_j,   m_j = 1 + k_j L_j / v
// (linearised (8): β_di = L_i ω_di / v, so ω_d,i−1 = m_i ω_di − k_i β_i). The map is invertible
// whenever no m_j = 0: every state feedback — LQR, pole placement — is realised by exactly one
// choice of k_1..k_N, c_θ, c_y (docs/mathematics.md, "Gains from a linear design").
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace ntrailer {

/// ẋ = A x + B ω_0 with x = [β_1 … β_N, θ, y] (the longitudinal error decouples).
struct StraightLineModel {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
};
StraightLineModel straight_line_model(const std::vector<double>& L, double v);

/// The cascade's parameters: SCM gains k_1..k_N and the outer law's c_θ, c_y.
struct CascadeGains {
  std::vector<double> k;
  double c_theta = 0.0, c_y = 0.0;
};

/// K of the cascade (the forward map above).
Eigen::VectorXd cascade_state_feedback(const CascadeGains& g, const std::vector<double>& L, double v);
/// The cascade that realises K (the inverse map). Throws std::invalid_argument if some m_j = 0.
CascadeGains realize_in_cascade(const Eigen::VectorXd& K, const std::vector<double>& L, double v);

/// The LQR gain K = R⁻¹ Bᵀ P minimising ∫ xᵀQx + r ω_0² dτ (P from the stable invariant subspace of
/// the Hamiltonian matrix). Throws std::runtime_error when the Riccati equation has no stabilising solution.
Eigen::VectorXd lqr_gain(const StraightLineModel& m, const Eigen::MatrixXd& Q, double r);

}  // namespace ntrailer
