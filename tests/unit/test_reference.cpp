// The reference generator: closed forms, exact derivatives, and the feasible configuration by
// flatness, including the steady-state joint angles on a circle (end of Section 4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/unicycle_reference.hpp"

using namespace ntrailer;

namespace {
const Profile kSim1Omega{0.15, 0.15, 0.3, 0.0};
const Profile kSim2Omega{0.15, 0.0, 0.0, 0.0};
const Profile kV{-0.2, 0.0, 0.0, 0.0};
const Posture<double> kStart{M_PI / 2, -1.0, 0.0};
}  // namespace

TEST(Reference, CircleHasItsClosedForm) {
  UnicycleReference r(kSim2Omega, kV, kStart, 60);
  for (double t : {0.0, 0.3, 7.77, 59.9, 75.0 /* beyond the horizon */}) {
    const double th = kStart.theta + 0.15 * t, R = -0.2 / 0.15;
    const Posture<double> p = r.posture(t);
    EXPECT_NEAR(p.theta, th, 1e-14);
    EXPECT_NEAR(p.x, kStart.x + R * (std::sin(th) - std::sin(kStart.theta)), 1e-12) << t;
    EXPECT_NEAR(p.y, kStart.y - R * (std::cos(th) - std::cos(kStart.theta)), 1e-12) << t;
  }
  EXPECT_EQ(r.sigma(), -1.0);
}

TEST(Reference, ForwardSamplingWithACursorAgreesToRoundOff) {
  UnicycleReference r(kSim1Omega, kV, kStart, 60);
  ReferenceCursor cursor;
  double worst = 0.0;
  for (long k = 0; k <= 60000; ++k) {  // the simulator's samples, 1 ms apart
    const double t = k * 1e-3;
    const ReferenceSample<double> a = r.sample(t, cursor), b = r.sample(t);
    worst = std::max({worst, std::abs(a.q.x - b.q.x), std::abs(a.q.y - b.q.y)});
    ASSERT_EQ(a.q.theta, b.q.theta);
    ASSERT_EQ(a.dq.x, b.dq.x);
  }
  EXPECT_LT(worst, 1e-14);  // |x|, |y| up to a few metres: a few ulp, not a quadrature error
  ReferenceCursor back;     // going back in time falls back to the checkpoint
  r.sample(10.0, back);
  EXPECT_EQ(r.sample(5.0, back).q.x, r.sample(5.0).q.x);
}

TEST(Reference, JetsAreTheDerivativesOfThePosture) {
  UnicycleReference r(kSim1Omega, kV, kStart, 60);
  const double t = 12.345, h = 1e-3;
  const ReferenceJets j = r.jets(t, 6);
  // Compare derivatives 1..3 with central differences of the posture.
  auto x = [&](double s) { return r.posture(s).x; };
  auto y = [&](double s) { return r.posture(s).y; };
  EXPECT_NEAR(j.x.derivative(1), (x(t + h) - x(t - h)) / (2 * h), 1e-8);
  EXPECT_NEAR(j.y.derivative(1), (y(t + h) - y(t - h)) / (2 * h), 1e-8);
  EXPECT_NEAR(j.x.derivative(2), (x(t + h) - 2 * x(t) + x(t - h)) / (h * h), 1e-5);
  EXPECT_NEAR(j.y.derivative(3), (y(t + 2 * h) - 2 * y(t + h) + 2 * y(t - h) - y(t - 2 * h)) / (2 * h * h * h), 1e-3);
  // Taylor series predicts the posture 0.1 s ahead to its truncation order.
  const double s = 0.1;
  double px = 0, py = 0, pk = 1;
  for (int k = 0; k <= 6; ++k, pk *= s) { px += j.x[k] * pk; py += j.y[k] * pk; }
  EXPECT_NEAR(px, x(t + s), 1e-10);
  EXPECT_NEAR(py, y(t + s), 1e-10);
  // ẋ = v cos θ exactly
  EXPECT_NEAR(j.x.derivative(1), -0.2 * std::cos(j.theta[0]), 1e-15);
  EXPECT_NEAR(j.theta.derivative(1), kSim1Omega(t), 1e-15);
}

TEST(Reference, PositionQuadratureConvergesToRoundOff) {
  // Against an independent fine composite Simpson integration.
  UnicycleReference r(kSim1Omega, kV, kStart, 60);
  const double T = 37.3;
  const int n = 200000;
  double sx = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = T * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sx += w * -0.2 * std::cos(kStart.theta + kSim1Omega.integral(t));
  }
  sx *= T / n / 3;
  EXPECT_NEAR(r.posture(T).x, kStart.x + sx, 1e-12);
}

TEST(Flatness, CircleGivesTheClosedFormOfSection4) {
  // |β_is| = π/2 − arctan(r_i / L_i), r_i² = r_t² + L_N² + … + L_{i+1}², r_t = |v/ω|.
  const std::vector<double> L{0.25, 0.25, 0.25};
  UnicycleReference r(kSim2Omega, kV, kStart, 60);
  const FeasibleConfiguration f = feasible_configuration(r, L, 10.0);
  double r2 = std::pow(0.2 / 0.15, 2);
  for (int i = 3; i >= 1; --i) {
    const double bs = M_PI / 2 - std::atan(std::sqrt(r2) / L[i - 1]);
    EXPECT_NEAR(std::abs(f.beta[i - 1]), bs, 1e-12) << i;
    EXPECT_LT(f.beta[i - 1], 0.0);  // backward on a left-turning circle
    r2 += L[i - 1] * L[i - 1];
  }
  // The notes' figures: β_s = [−0.1792905, −0.1822438, −0.1853479], v_0 = −0.21028, ω_0 = 0.15
  EXPECT_NEAR(f.beta[0], -0.1792905, 5e-8);
  EXPECT_NEAR(f.beta[1], -0.1822438, 5e-8);
  EXPECT_NEAR(f.beta[2], -0.1853479, 5e-8);
  EXPECT_NEAR(f.v[0], -0.21028, 5e-6);
  EXPECT_NEAR(f.omega[0], 0.15, 1e-12);
}

TEST(Flatness, FeasibleConfigurationSatisfiesTheKinematics) {
  // Along Sim1's reference: ω_ti = v_t,i−1 sin β_ti / L_i, v_ti = v_t,i−1 cos β_ti (2) and
  // β̇_ti = ω_t,i−1 − ω_ti (9), the latter by central differences.
  const std::vector<double> L{0.25, 0.3, 0.2};
  UnicycleReference r(kSim1Omega, kV, kStart, 60);
  const double t = 21.0, h = 1e-4;
  const auto f = feasible_configuration(r, L, t), a = feasible_configuration(r, L, t - h),
             b = feasible_configuration(r, L, t + h);
  for (int i = 1; i <= 3; ++i) {
    EXPECT_NEAR(f.omega[i], f.v[i - 1] * std::sin(f.beta[i - 1]) / L[i - 1], 1e-13);
    EXPECT_NEAR(f.v[i], f.v[i - 1] * std::cos(f.beta[i - 1]), 1e-13);
    EXPECT_NEAR((b.beta[i - 1] - a.beta[i - 1]) / (2 * h), f.omega[i - 1] - f.omega[i], 1e-8);
  }
}
