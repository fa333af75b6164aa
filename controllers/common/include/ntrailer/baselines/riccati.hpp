// The discrete Riccati recursion of the finite-horizon LQ problem
//   min Σ_{k<H} (δx_kᵀ Q δx_k + δu_kᵀ R δu_k) + δx_Hᵀ P_H δx_H,   δx_{k+1} = A_k δx_k + B_k δu_k:
//   K_k = (R + B_kᵀ P_{k+1} B_k)⁻¹ B_kᵀ P_{k+1} A_k,   P_k = Q + A_kᵀ P_{k+1} (A_k − B_k K_k),
// run backward from P_H; the first gain K_0 is the receding-horizon feedback δu_0 = −K_0 δx_0.
#pragma once

#include <vector>

#include "ntrailer/baselines/full_model.hpp"

namespace ntrailer::baselines {

struct RiccatiResult {
  Matrix K0;  // 2×n
  Matrix P0;  // n×n cost-to-go at stage 0
};

/// A[k], B[k] for k = 0..H−1 (H ≥ 1). Throws std::runtime_error if R + BᵀPB is not positive definite.
RiccatiResult riccati_recursion(const std::vector<Matrix>& A, const std::vector<Matrix>& B, const Matrix& Q,
                                const Matrix& R, const Matrix& P_terminal);

/// The weights of the tracking cost shared by tvlqr and nmpc: the posture of the last trailer
/// (θ_N, x_N, y_N), the joint angles β − β_t, and the inputs u − u_t.
struct TrackingWeights {
  double beta = 10.0, theta = 10.0, position = 100.0;  // Q = diag(beta·1_N, theta, position, position)
  double omega0 = 1.0, v0 = 1.0;                       // R = diag(omega0, v0)
  Matrix Q(int trailers) const;
  Matrix R() const;
};

}  // namespace ntrailer::baselines
