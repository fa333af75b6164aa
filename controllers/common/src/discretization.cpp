#include "ntrailer/baselines/discretization.hpp"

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
/// One RK4 step of length h of the state and of its sensitivity S = [∂x/∂x_0, ∂x/∂u] (n×(n+2)).
void rk4_substep(const FullModel& m, Vector& x, Matrix& S, const Input& u, double h) {
  Vector k[4];
  Matrix dk[4], A, B;
  static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0};
  for (int j = 0; j < 4; ++j) {
    const Vector xj = j == 0 ? x : Vector(x + c[j] * h * k[j - 1]);
    const Matrix Sj = j == 0 ? S : Matrix(S + c[j] * h * dk[j - 1]);
    m.derivative(xj, u, k[j], A, B);
    dk[j] = A * Sj;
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
  for (int s = 0; s < substeps; ++s) rk4_substep(m, x, S, u, h);
  return {x, S.leftCols(n), S.rightCols(2)};
}

}  // namespace ntrailer::baselines
