#include "ntrailer/gain_design.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ntrailer {

StraightLineModel straight_line_model(const std::vector<double>& L, double v) {
  const int N = static_cast<int>(L.size()), n = N + 2;
  StraightLineModel m{Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::Zero(n)};
  for (int i = 0; i < N; ++i) {
    m.A(i, i) = -v / L[i];                      // −ω_i = −a_i β_i
    if (i > 0) m.A(i, i - 1) = v / L[i - 1];    // +ω_{i−1}
  }
  m.B(0) = 1.0;                                 // β̇_1 = ω_0 − ω_1
  m.A(N, N - 1) = v / L[N - 1];                 // θ̇ = ω_N
  m.A(N + 1, N) = v;                            // ẏ = v θ
  return m;
}

Eigen::VectorXd cascade_state_feedback(const CascadeGains& g, const std::vector<double>& L, double v) {
  const int N = static_cast<int>(L.size());
  Eigen::VectorXd K(N + 2);
  double P = 1.0;  // Π_{j<i} m_j
  for (int i = 0; i < N; ++i) {
    K[i] = g.k[i] * P;
    P *= 1.0 + g.k[i] * L[i] / v;
  }
  K[N] = g.c_theta * P;
  K[N + 1] = g.c_y * P;
  return K;
}

CascadeGains realize_in_cascade(const Eigen::VectorXd& K, const std::vector<double>& L, double v) {
  const int N = static_cast<int>(L.size());
  CascadeGains g;
  double P = 1.0;
  for (int i = 0; i < N; ++i) {
    if (P == 0.0 || !std::isfinite(P))
      throw std::invalid_argument("realize_in_cascade: m_" + std::to_string(i) + " = 0, K is not realisable");
    g.k.push_back(K[i] / P);
    P *= 1.0 + g.k.back() * L[i] / v;
  }
  if (P == 0.0) throw std::invalid_argument("realize_in_cascade: m_N = 0, K is not realisable");
  g.c_theta = K[N] / P;
  g.c_y = K[N + 1] / P;
  return g;
}

Eigen::VectorXd lqr_gain(const StraightLineModel& m, const Eigen::MatrixXd& Q, double r) {
  const int n = static_cast<int>(m.A.rows());
  Eigen::MatrixXd H(2 * n, 2 * n);  // Hamiltonian of the Riccati equation
  H << m.A, -(m.B * m.B.transpose()) / r, -Q, -m.A.transpose();
  Eigen::ComplexEigenSolver<Eigen::MatrixXd> es(H);
  Eigen::MatrixXcd X(2 * n, n);
  int c = 0;
  for (int j = 0; j < 2 * n; ++j)
    if (es.eigenvalues()[j].real() < 0.0 && c < n) X.col(c++) = es.eigenvectors().col(j);
  if (c != n) throw std::runtime_error("lqr_gain: the Hamiltonian has eigenvalues on the imaginary axis");
  const Eigen::MatrixXcd X1 = X.topRows(n), X2 = X.bottomRows(n);
  const Eigen::MatrixXd P = (X2 * X1.inverse()).real();
  const Eigen::MatrixXd Ps = (P + P.transpose()) / 2;
  return (m.B.transpose() * Ps / r).transpose();
}

}  // namespace ntrailer
