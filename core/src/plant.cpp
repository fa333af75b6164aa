#include "ntrailer/plant.hpp"

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "ntrailer/rk4_kernel.hpp"

namespace ntrailer {

namespace odeint = boost::numeric::odeint;

Plant::Plant(std::vector<double> lengths) : L_(std::move(lengths)) {
  if (L_.empty()) throw std::invalid_argument("a plant needs N >= 1 trailers");
  for (double l : L_)
    if (!(l > 0.0)) throw std::invalid_argument("trailer lengths must be > 0");
}
Plant::~Plant() = default;

void Plant::derivative(std::span<const double> q, double omega0, double v0, std::span<double> dq) const {
  const int N = trailers();
  double buffer[2 * 65];
  std::vector<double> big;
  double* w = buffer;
  if (N + 1 > 65) {
    big.resize(2 * (N + 1));
    w = big.data();
  }
  double* v = w + N + 1;
  velocities(q, omega0, v0, {w, static_cast<std::size_t>(N + 1)}, {v, static_cast<std::size_t>(N + 1)});
  for (int i = 1; i <= N; ++i) dq[i - 1] = w[i - 1] - w[i];  // (9)
  const double s = std::sin(q[N]), c = std::cos(q[N]);
  dq[N] = w[N];  // (1), i = N
  dq[N + 1] = v[N] * c;
  dq[N + 2] = v[N] * s;
}

// RK4 between two controller samples, u_0 held (zero-order hold), by Boost.Odeint's classic
// runge_kutta4. The generic plant integrates through derivative(); the standard N-trailer has its
// own kernel (below).
void Plant::rk4(std::span<double> q, double omega0, double v0, double dt, int substeps) const {
  std::vector<double> x(q.begin(), q.end());
  auto f = [&](const std::vector<double>& a, std::vector<double>& d, double) { derivative(a, omega0, v0, d); };
  odeint::runge_kutta4<std::vector<double>> stepper;
  for (int s = 0; s < substeps; ++s) stepper.do_step(f, x, s * dt, dt);
  std::copy(x.begin(), x.end(), q.begin());
}

namespace {
constexpr int kMaxTrailers = 64;  // plant.lengths accepts 1–64 (app/config/schema.cpp)
using Kernel = void (*)(double*, const double*, const double&, const double&, double, int);

/// kernel::rk4_standard<N, double> for N = 1 … kMaxTrailers, indexed by N − 1.
constexpr auto kKernels = []<std::size_t... I>(std::index_sequence<I...>) {
  return std::array<Kernel, sizeof...(I)>{&kernel::rk4_standard<static_cast<int>(I) + 1, double>...};
}(std::make_index_sequence<kMaxTrailers>{});
}  // namespace

// The fixed-N kernel of rk4_kernel.hpp (one sincos per angle per substep) for every supported N.
void StandardNTrailer::rk4(std::span<double> q, double omega0, double v0, double dt, int substeps) const {
  const int N = trailers();
  if (N > kMaxTrailers) return Plant::rk4(q, omega0, v0, dt, substeps);
  double invL[kMaxTrailers];
  for (int i = 0; i < N; ++i) invL[i] = 1.0 / lengths()[i];
  kKernels[N - 1](q.data(), invL, omega0, v0, dt, substeps);
}

void StandardNTrailer::velocities(std::span<const double> q, double omega0, double v0,
                                  std::span<double> omega, std::span<double> v) const {
  const auto& L = lengths();
  omega[0] = omega0;
  v[0] = v0;
  for (int i = 1; i <= trailers(); ++i) {  // (2)
    const double s = std::sin(q[i - 1]), c = std::cos(q[i - 1]);  // one sincos (q may alias omega/v)
    omega[i] = v[i - 1] * s / L[i - 1];
    v[i] = v[i - 1] * c;
  }
}

OffAxleNTrailer::OffAxleNTrailer(std::vector<double> lengths, std::vector<double> offsets)
    : Plant(std::move(lengths)), b_(std::move(offsets)) {
  if (static_cast<int>(b_.size()) != trailers())
    throw std::invalid_argument("hitch offsets: one per trailer expected");
}

void OffAxleNTrailer::velocities(std::span<const double> q, double omega0, double v0,
                                 std::span<double> omega, std::span<double> v) const {
  const auto& L = lengths();
  omega[0] = omega0;
  v[0] = v0;
  for (int i = 1; i <= trailers(); ++i) {
    const double s = std::sin(q[i - 1]), c = std::cos(q[i - 1]), b = b_[i - 1];
    omega[i] = (v[i - 1] * s - b * omega[i - 1] * c) / L[i - 1];
    v[i] = v[i - 1] * c + b * omega[i - 1] * s;
  }
}

}  // namespace ntrailer
