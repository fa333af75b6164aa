// The full N-trailer model on x = q = [β_1 … β_N, θ_N, x_N, y_N] (Section 2) with inputs
// u = u_0 = (ω_0, v_0), and its exact Jacobians A = ∂f/∂x, B = ∂f/∂u:
//   ω_i = v_{i−1} sin β_i / L_i,  v_i = v_{i−1} cos β_i          (2)   standard (no hitch offsets)
//   ω_i = (v_{i−1} sin β_i − b_i ω_{i−1} cos β_i) / L_i,
//   v_i = v_{i−1} cos β_i + b_i ω_{i−1} sin β_i                  off-axle (b_i given, core's OffAxleNTrailer)
//   β̇_i = ω_{i−1} − ω_i  (9),   θ̇_N = ω_N,  ẋ_N = v_N cos θ_N,  ẏ_N = v_N sin θ_N   (1)
// The Jacobians are hand-derived by carrying ∂v_i/∂(β, v_0) along the chain (2): a forward pass of
// O(N²), the sparsity of the chain (v_i depends on β_1..β_i only) used directly. Chosen over the
// project's Jet (a series in one variable τ, not a gradient) and over Eigen's AutoDiffScalar (a
// dynamic gradient per scalar: heap vectors in the innermost loop, ~N× slower here); checked
// against central differences in controllers/test/test_full_model.cpp. The Jacobian code is written
// over a generic scalar (jacobians<T>): T = double is the code above, T = Dual (a dual number: value
// and one tangent) gives the Jacobians' directional derivative, the second derivatives of f that the
// exact Hessian of the Ipopt path needs (discretization.hpp, rk4_step_weighted_hessian).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace ntrailer::baselines {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using Input = Eigen::Vector2d;  // (ω_0, v_0)
template <class T>
using VectorOf = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <class T>
using MatrixOf = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using InputOf = Eigen::Matrix<T, 2, 1>;

class FullModel {
 public:
  /// `offsets` empty: the standard N-trailer (2); else the off-axle one with b_i = offsets[i−1]
  /// (all b_i = 0 too: the off-axle code, the standard model's numbers to round-off). Implicit from
  /// the lengths alone, so `NmpcController(L, p)` is the standard model.
  FullModel(std::vector<double> lengths, std::vector<double> offsets = {});

  int trailers() const { return static_cast<int>(L_.size()); }
  int state_size() const { return trailers() + 3; }
  const std::vector<double>& lengths() const { return L_; }
  const std::vector<double>& hitch_offsets() const { return b_; }
  bool off_axle() const { return !b_.empty(); }

  /// ẋ = f(x, u).
  void derivative(const Vector& x, const Input& u, Vector& dx) const;
  /// ẋ = f(x, u) and its Jacobians A (n×n), B (n×2).
  void derivative(const Vector& x, const Input& u, Vector& dx, Matrix& A, Matrix& B) const;
  /// The same over the scalar T: double (derivative() above, the same operations) or Dual
  /// (ntrailer/baselines/dual.hpp); instantiated for those two in full_model.cpp.
  template <class T>
  void jacobians(const VectorOf<T>& x, const InputOf<T>& u, VectorOf<T>& dx, MatrixOf<T>& A, MatrixOf<T>& B) const;

 private:
  void derivative_off_axle(const Vector& x, const Input& u, Vector& dx) const;
  template <class T>
  void jacobians_standard(const VectorOf<T>& x, const InputOf<T>& u, VectorOf<T>& dx, MatrixOf<T>& A, MatrixOf<T>& B) const;
  template <class T>
  void jacobians_off_axle(const VectorOf<T>& x, const InputOf<T>& u, VectorOf<T>& dx, MatrixOf<T>& A, MatrixOf<T>& B) const;

  std::vector<double> L_, b_;
};

}  // namespace ntrailer::baselines
