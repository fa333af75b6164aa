#include "ntrailer/baselines/riccati.hpp"

#include <stdexcept>

namespace ntrailer::baselines {

RiccatiResult riccati_recursion(const std::vector<Matrix>& A, const std::vector<Matrix>& B, const Matrix& Q,
                                const Matrix& R, const Matrix& P_terminal) {
  if (A.empty() || A.size() != B.size()) throw std::invalid_argument("riccati_recursion: H >= 1 stages of (A, B)");
  Matrix P = P_terminal, K;
  for (int k = static_cast<int>(A.size()) - 1; k >= 0; --k) {
    const Matrix PB = P * B[k];
    const Eigen::LLT<Matrix> S(R + B[k].transpose() * PB);
    if (S.info() != Eigen::Success) throw std::runtime_error("riccati_recursion: R + B'PB not positive definite");
    K = S.solve(PB.transpose() * A[k]);
    const Matrix next = Q + A[k].transpose() * P * (A[k] - B[k] * K);
    P = 0.5 * (next + next.transpose());
  }
  return {K, P};
}

Matrix TrackingWeights::Q(int N) const {
  Vector d(N + 3);
  d.head(N).setConstant(beta);
  d.tail(3) << theta, position, position;
  return d.asDiagonal();
}

Matrix TrackingWeights::R() const { return Eigen::Vector2d(omega0, v0).asDiagonal(); }

}  // namespace ntrailer::baselines
