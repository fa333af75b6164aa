// The lane plant kernel (plant_lanes.hpp): each of the 4 lanes of one call is the scalar kernel's
// period for that lane's state and held input, to rounding (libmvec's sin/cos are within 1 ulp of
// libm's), for every N = 1 … 64, with small stage increments (rotation) and large ones (sin/cos).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "ntrailer/lane_scalar.hpp"
#include "ntrailer/plant_lanes.hpp"

using namespace ntrailer;

namespace {

double lanes_vs_scalar(int N, double dt, double input_scale, std::mt19937_64& g) {
  std::uniform_real_distribution<double> len(0.3, 1.5), ang(-0.6, 0.6), pos(-2.0, 2.0), u(-1.0, 1.0);
  std::vector<double> L(N);
  for (double& l : L) l = len(g);
  const StandardNTrailer p(L);
  const int n = N + 3;
  std::vector<double> q(n * kLaneWidth), w0(kLaneWidth), v0(kLaneWidth);
  std::vector<std::vector<double>> scalar(kLaneWidth, std::vector<double>(n));
  for (int l = 0; l < kLaneWidth; ++l) {
    w0[l] = input_scale * u(g);
    v0[l] = input_scale * u(g);
    for (int j = 0; j < n; ++j) scalar[l][j] = q[j * kLaneWidth + l] = j <= N ? ang(g) : pos(g);
  }
  lanes::rk4(p, q, w0, v0, dt, 3);
  double worst = 0.0;
  for (int l = 0; l < kLaneWidth; ++l) {
    p.rk4(scalar[l], w0[l], v0[l], dt, 3);
    for (int j = 0; j < n; ++j) {
      const double a = q[j * kLaneWidth + l], b = scalar[l][j];
      worst = std::max(worst, std::abs(a - b) / std::max(1.0, std::abs(b)));
    }
  }
  return worst;
}

}  // namespace

TEST(PlantLanes, EveryLaneIsTheScalarKernelToRounding) {
  if (!lanes::available()) GTEST_SKIP() << "no AVX2 lane kernels on this build or CPU";
  std::mt19937_64 g(11);
  for (int N = 1; N <= 64; ++N) {
    EXPECT_LT(lanes_vs_scalar(N, 0.00025, 1.0, g), 1e-14) << "N = " << N;  // Sim1's substep: rotation
    EXPECT_LT(lanes_vs_scalar(N, 0.2, 6.0, g), 1e-13) << "N = " << N;      // sin/cos stages
  }
}

TEST(PlantLanes, WrongShapesAreRejected) {
  if (!lanes::available()) GTEST_SKIP() << "no AVX2 lane kernels on this build or CPU";
  const StandardNTrailer p({0.5, 0.5});
  std::vector<double> q(5 * kLaneWidth - 1), u(kLaneWidth);
  EXPECT_THROW(lanes::rk4(p, q, u, u, 0.01, 1), std::invalid_argument);
}
