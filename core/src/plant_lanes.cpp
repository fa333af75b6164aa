// Compiled with -mavx2 where the compiler targets x86-64 (core/CMakeLists.txt); the callers only
// reach the AVX2 code after available() has checked the CPU.
#include "ntrailer/plant_lanes.hpp"

#include <array>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "ntrailer/lane_scalar.hpp"

namespace ntrailer::lanes {

#ifdef __AVX2__
namespace {
constexpr int kMaxTrailers = 64;  // as the scalar dispatch (plant.cpp)
using Kernel = void (*)(Lane4*, const double*, const Lane4&, const Lane4&, double, int);

constexpr auto kKernels = []<std::size_t... I>(std::index_sequence<I...>) {
  return std::array<Kernel, sizeof...(I)>{&kernel::rk4_standard<static_cast<int>(I) + 1, Lane4>...};
}(std::make_index_sequence<kMaxTrailers>{});

Lane4 load(const double* p) {
  Lane4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
}  // namespace

bool available() { return __builtin_cpu_supports("avx2"); }

void rk4(const StandardNTrailer& plant, std::span<double> q, std::span<const double> omega0,
         std::span<const double> v0, double dt, int substeps) {
  const int N = plant.trailers();
  if (!available()) throw std::logic_error("lanes::rk4 needs AVX2");
  if (N > kMaxTrailers || q.size() != static_cast<std::size_t>((N + 3) * kLaneWidth) ||
      omega0.size() != kLaneWidth || v0.size() != kLaneWidth)
    throw std::invalid_argument("lanes::rk4: (N + 3) x 4 states and 4 inputs expected, N <= 64");
  double invL[kMaxTrailers];
  for (int i = 0; i < N; ++i) invL[i] = 1.0 / plant.lengths()[i];
  Lane4 x[kMaxTrailers + 3];
  for (int j = 0; j < N + 3; ++j) x[j] = load(&q[j * kLaneWidth]);
  kKernels[N - 1](x, invL, load(omega0.data()), load(v0.data()), dt, substeps);
  for (int j = 0; j < N + 3; ++j) std::memcpy(&q[j * kLaneWidth], &x[j], sizeof x[j]);
}
#else
bool available() { return false; }

void rk4(const StandardNTrailer&, std::span<double>, std::span<const double>, std::span<const double>, double, int) {
  throw std::logic_error("lanes::rk4: built without the AVX2 lane kernels");
}
#endif

}  // namespace ntrailer::lanes
