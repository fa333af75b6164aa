#include "ntrailer/baselines/full_model.hpp"

#include "ntrailer/baselines/dual.hpp"

#include <cmath>
#include <stdexcept>

namespace ntrailer::baselines {

namespace {
/// (1) for the last trailer: θ̇_N = ω_N, ẋ_N = v_N cos θ_N, ẏ_N = v_N sin θ_N.
inline void posture_rates(const Vector& x, int N, double w, double v, Vector& dx) {
  dx[N] = w;
  dx[N + 1] = v * std::cos(x[N]);
  dx[N + 2] = v * std::sin(x[N]);
}
}  // namespace

FullModel::FullModel(std::vector<double> lengths, std::vector<double> offsets)
    : L_(std::move(lengths)), b_(std::move(offsets)) {
  if (L_.empty()) throw std::invalid_argument("FullModel: N >= 1 trailers needed");
  for (double l : L_)
    if (!(l > 0.0)) throw std::invalid_argument("FullModel: trailer lengths must be > 0");
  if (!b_.empty() && b_.size() != L_.size()) throw std::invalid_argument("FullModel: one hitch offset per trailer");
  for (double b : b_)
    if (!std::isfinite(b)) throw std::invalid_argument("FullModel: hitch offsets must be finite");
}

void FullModel::derivative(const Vector& x, const Input& u, Vector& dx) const {
  if (off_axle()) return derivative_off_axle(x, u, dx);
  const int N = trailers();
  dx.resize(N + 3);
  double w_prev = u[0], v_prev = u[1];
  for (int i = 1; i <= N; ++i) {  // (2), (9)
    const double w = v_prev * std::sin(x[i - 1]) / L_[i - 1];
    v_prev *= std::cos(x[i - 1]);
    dx[i - 1] = w_prev - w;
    w_prev = w;
  }
  posture_rates(x, N, w_prev, v_prev, dx);
}

void FullModel::derivative(const Vector& x, const Input& u, Vector& dx, Matrix& A, Matrix& B) const {
  jacobians<double>(x, u, dx, A, B);
}

template <class T>
void FullModel::jacobians(const VectorOf<T>& x, const InputOf<T>& u, VectorOf<T>& dx, MatrixOf<T>& A,
                          MatrixOf<T>& B) const {
  if (off_axle()) return jacobians_off_axle<T>(x, u, dx, A, B);
  jacobians_standard<T>(x, u, dx, A, B);
}

// Forward pass along (2) with the gradients of v_{i−1} with respect to z = (β_1..β_N, v_0):
//   ∂v_i = cos β_i ∂v_{i−1} − v_{i−1} sin β_i e_{β_i},   ∂ω_i = (sin β_i ∂v_{i−1} + v_{i−1} cos β_i e_{β_i}) / L_i.
// ω_0 enters only β̇_1 (∂β̇_1/∂ω_0 = 1).
template <class T>
void FullModel::jacobians_standard(const VectorOf<T>& x, const InputOf<T>& u, VectorOf<T>& dx, MatrixOf<T>& A,
                                   MatrixOf<T>& B) const {
  using std::cos, std::sin;
  const int N = trailers(), n = N + 3;
  dx.resize(n);
  A.setZero(n, n);
  B.setZero(n, 2);
  VectorOf<T> dv = VectorOf<T>::Zero(N + 1), dw_prev = VectorOf<T>::Zero(N + 1), dw(N + 1);
  dv[N] = 1.0;  // ∂v_0/∂v_0 (index N of z is v_0)
  T w_prev = u[0], v_prev = u[1];
  for (int i = 1; i <= N; ++i) {
    const T s = sin(x[i - 1]), c = cos(x[i - 1]);
    const double invL = 1.0 / L_[i - 1];
    const T w = v_prev * s * invL;
    dw = (s * invL) * dv;
    dw[i - 1] += v_prev * c * invL;
    // β̇_i = ω_{i−1} − ω_i
    dx[i - 1] = w_prev - w;
    A.row(i - 1).head(N) = (dw_prev - dw).head(N).transpose();
    B(i - 1, 1) = dw_prev[N] - dw[N];
    dv[i - 1] = 0.0;  // (dv holds ∂v_{i−1}; v_{i−1} does not depend on β_i)
    dv *= c;
    dv[i - 1] = -v_prev * s;
    v_prev *= c;
    w_prev = w;
    dw_prev = dw;
  }
  B(0, 0) = 1.0;
  const T st = sin(x[N]), ct = cos(x[N]);
  dx[N] = w_prev;
  dx[N + 1] = v_prev * ct;
  dx[N + 2] = v_prev * st;
  A.row(N).head(N) = dw_prev.head(N).transpose();
  B(N, 1) = dw_prev[N];
  A.row(N + 1).head(N) = ct * dv.head(N).transpose();
  A.row(N + 2).head(N) = st * dv.head(N).transpose();
  A(N + 1, N) = -v_prev * st;
  A(N + 2, N) = v_prev * ct;
  B(N + 1, 1) = ct * dv[N];
  B(N + 2, 1) = st * dv[N];
}

void FullModel::derivative_off_axle(const Vector& x, const Input& u, Vector& dx) const {
  const int N = trailers();
  dx.resize(N + 3);
  double w_prev = u[0], v_prev = u[1];
  for (int i = 1; i <= N; ++i) {  // the off-axle chain, (9)
    const double s = std::sin(x[i - 1]), c = std::cos(x[i - 1]), b = b_[i - 1];
    const double w = (v_prev * s - b * w_prev * c) / L_[i - 1];
    v_prev = v_prev * c + b * w_prev * s;
    dx[i - 1] = w_prev - w;
    w_prev = w;
  }
  posture_rates(x, N, w_prev, v_prev, dx);
}

// The off-axle chain with the gradients of ω_{i−1} and v_{i−1} with respect to z = (β_1..β_N, ω_0, v_0):
//   ∂ω_i = (sin β_i ∂v_{i−1} − b_i cos β_i ∂ω_{i−1} + v_i e_{β_i}) / L_i,
//   ∂v_i = cos β_i ∂v_{i−1} + b_i sin β_i ∂ω_{i−1} − L_i ω_i e_{β_i}
// (v_{i−1} cos β_i + b_i ω_{i−1} sin β_i = v_i and −v_{i−1} sin β_i + b_i ω_{i−1} cos β_i = −L_i ω_i).
// With b_i ≠ 0, ω_0 reaches every joint and the posture, not only β̇_1.
template <class T>
void FullModel::jacobians_off_axle(const VectorOf<T>& x, const InputOf<T>& u, VectorOf<T>& dx, MatrixOf<T>& A,
                                   MatrixOf<T>& B) const {
  using std::cos, std::sin;
  const int N = trailers(), n = N + 3;
  dx.resize(n);
  A.setZero(n, n);
  B.setZero(n, 2);
  VectorOf<T> dw_prev = VectorOf<T>::Zero(N + 2), dv = VectorOf<T>::Zero(N + 2), dw(N + 2);
  dw_prev[N] = 1.0;  // ∂ω_0/∂ω_0
  dv[N + 1] = 1.0;   // ∂v_0/∂v_0
  T w_prev = u[0], v_prev = u[1];
  for (int i = 1; i <= N; ++i) {
    const T s = sin(x[i - 1]), c = cos(x[i - 1]);
    const double b = b_[i - 1], L = L_[i - 1];
    const T w = (v_prev * s - b * w_prev * c) / L, v = v_prev * c + b * w_prev * s;
    dw = (s * dv - (b * c) * dw_prev) / L;
    dw[i - 1] += v / L;
    dv = c * dv + (b * s) * dw_prev;
    dv[i - 1] -= L * w;
    dx[i - 1] = w_prev - w;  // β̇_i = ω_{i−1} − ω_i
    A.row(i - 1).head(N) = (dw_prev - dw).head(N).transpose();
    B.row(i - 1) = (dw_prev - dw).tail(2).transpose();
    w_prev = w;
    v_prev = v;
    dw_prev = dw;
  }
  const T st = sin(x[N]), ct = cos(x[N]);
  dx[N] = w_prev;
  dx[N + 1] = v_prev * ct;
  dx[N + 2] = v_prev * st;
  A.row(N).head(N) = dw_prev.head(N).transpose();
  B.row(N) = dw_prev.tail(2).transpose();
  A.row(N + 1).head(N) = ct * dv.head(N).transpose();
  A.row(N + 2).head(N) = st * dv.head(N).transpose();
  A(N + 1, N) = -v_prev * st;
  A(N + 2, N) = v_prev * ct;
  B.row(N + 1) = ct * dv.tail(2).transpose();
  B.row(N + 2) = st * dv.tail(2).transpose();
}

template void FullModel::jacobians<double>(const Vector&, const Input&, Vector&, Matrix&, Matrix&) const;
template void FullModel::jacobians<Dual>(const VectorOf<Dual>&, const InputOf<Dual>&, VectorOf<Dual>&,
                                         MatrixOf<Dual>&, MatrixOf<Dual>&) const;

}  // namespace ntrailer::baselines
