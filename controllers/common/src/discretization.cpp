#include "ntrailer/baselines/discretization.hpp"

#include "ntrailer/baselines/dual.hpp"

#include <type_traits>

namespace ntrailer::baselines {

Vector rk4_step(const FullModel& m, const Vector& x0, const Input& u, double dt, int substeps) {
  const double h = dt / substeps;
  Vector x = x0, k1, k2, k3, k4;
  for (int s = 0; s < substeps; ++s) {
    m.derivative(x, u, k1);
    m.derivative(x + 0.5 * h * k1, u, k2);
    m.derivative(x + 0.5 * h * k2, u, k3);
    m.derivative(x + h * k3, u, k4);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

namespace {
/// One RK4 step of length h of the state and of its sensitivity S = [∂x/∂x_0, ∂x/∂u] (n×(n+2)),
/// over the scalar T (double; Dual for the tangent of both along one direction).
template <class T>
void rk4_substep(const FullModel& m, VectorOf<T>& x, MatrixOf<T>& S, const InputOf<T>& u, double h) {
  VectorOf<T> k[4];
  MatrixOf<T> dk[4], A, B;
  static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0};
  for (int j = 0; j < 4; ++j) {
    const VectorOf<T> xj = j == 0 ? x : VectorOf<T>(x + c[j] * h * k[j - 1]);
    const MatrixOf<T> Sj = j == 0 ? S : MatrixOf<T>(S + c[j] * h * dk[j - 1]);
    m.jacobians<T>(xj, u, k[j], A, B);
    // On dual numbers the coefficient-wise product: Eigen's blocked GEMM instantiated for Dual is
    // most of this file's compile time (7 → 134 s under ASan) for (N+3)×(N+5) blocks it does not
    // speed up. On doubles the product is the one the RTI's numbers were recorded with.
    if constexpr (std::is_same_v<T, double>) dk[j] = A * Sj;
    else dk[j] = A.lazyProduct(Sj);
    dk[j].rightCols(2) += B;  // u enters every stage directly
  }
  x += (h / 6.0) * (k[0] + 2.0 * k[1] + 2.0 * k[2] + k[3]);
  S += (h / 6.0) * (dk[0] + 2.0 * dk[1] + 2.0 * dk[2] + dk[3]);
}
}  // namespace

DiscreteStep rk4_step_sensitivity(const FullModel& m, const Vector& x0, const Input& u, double dt, int substeps) {
  const int n = m.state_size();
  const double h = dt / substeps;
  Vector x = x0;
  Matrix S = Matrix::Zero(n, n + 2);
  S.leftCols(n).setIdentity();
  for (int s = 0; s < substeps; ++s) rk4_substep<double>(m, x, S, u, h);
  return {x, S.leftCols(n), S.rightCols(2)};
}

// Column j of ∇²(λᵀF) = λᵀ ∂S/∂z_j: the sensitivity recursion run on dual numbers seeded with
// z_j's unit tangent (forward over the exact first-order sensitivities), n + 2 passes.
Matrix rk4_step_weighted_hessian(const FullModel& m, const Vector& x0, const Input& u, double dt, int substeps,
                                 const Vector& lambda) {
  const int n = m.state_size();
  const double h = dt / substeps;
  Matrix Hs(n + 2, n + 2);
  for (int j = 0; j < n + 2; ++j) {
    VectorOf<Dual> x = x0.cast<Dual>();
    InputOf<Dual> ud = u.cast<Dual>();
    (j < n ? x[j] : ud[j - n]).derivatives()[0] = 1.0;
    MatrixOf<Dual> S = MatrixOf<Dual>::Zero(n, n + 2);
    S.leftCols(n).setIdentity();
    for (int s = 0; s < substeps; ++s) rk4_substep<Dual>(m, x, S, ud, h);
    for (int c = 0; c < n + 2; ++c) {
      double column = 0.0;
      for (int i = 0; i < n; ++i) column += lambda[i] * S(i, c).derivatives()[0];
      Hs(c, j) = column;
    }
  }
  return 0.5 * (Hs + Hs.transpose());  // symmetric to round-off: its symmetric part
}

}  // namespace ntrailer::baselines
