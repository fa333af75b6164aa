// The standard N-trailer's RK4 kernel (rk4_kernel.hpp): for every N up to 64 it is the classic RK4
// of the plant's own derivative() (Plant::rk4, Boost.Odeint on a vector) to rounding, both with the
// stage angles rotated from one sincos per substep (small increments) and with the sin/cos fallback
// (an increment beyond kernel::kSmallAngle); the small-angle series is sin/cos to rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ntrailer/plant.hpp"
#include "ntrailer/rk4_kernel.hpp"

using namespace ntrailer;

namespace {

// Largest |a − b| over the state, relative to max(1, |b|) entry by entry.
double kernel_vs_odeint(int N, double omega0, double v0, double dt, int substeps, std::mt19937_64& g) {
  std::uniform_real_distribution<double> len(0.3, 1.5), ang(-0.6, 0.6), pos(-2.0, 2.0);
  std::vector<double> L(N);
  for (double& l : L) l = len(g);
  const StandardNTrailer p(L);
  std::vector<double> q(N + 3);
  for (int i = 0; i <= N; ++i) q[i] = ang(g);
  q[N + 1] = pos(g);
  q[N + 2] = pos(g);
  std::vector<double> a = q, b = q;
  p.rk4(a, omega0, v0, dt, substeps);
  p.Plant::rk4(b, omega0, v0, dt, substeps);
  double worst = 0.0;
  for (int i = 0; i < N + 3; ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(b[i])));
  return worst;
}

}  // namespace

TEST(Rk4Kernel, EveryNMatchesTheClassicRk4OfTheDerivative) {
  std::mt19937_64 g(7);
  for (int N = 1; N <= 64; ++N) {
    // Sim1's step (h = 0.01, 4 substeps): increments far inside the series' range.
    EXPECT_LT(kernel_vs_odeint(N, 0.8, 1.0, 0.0025, 4, g), 1e-14) << "N = " << N;
    // A long step with a fast input: stages with increments beyond kSmallAngle use sin/cos.
    EXPECT_LT(kernel_vs_odeint(N, 6.0, -3.0, 0.2, 2, g), 1e-13) << "N = " << N;
  }
}

TEST(Rk4Kernel, SmallAngleSeriesIsSinCosToRounding) {
  for (int k = -1000; k <= 1000; ++k) {
    const double d = kernel::kSmallAngle * k / 1000.0;
    double s, c;
    kernel::small_sin_cos(d, s, c);
    EXPECT_LE(std::abs(s - std::sin(d)), 2.3e-16 * std::abs(d)) << d;
    EXPECT_LE(std::abs(c - std::cos(d)), 2.3e-16) << d;
  }
}
