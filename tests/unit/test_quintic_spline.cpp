// The C⁴ quintic spline (core's quintic_spline, `spline: quintic` of plugin `waypoints`): it
// interpolates, its derivatives 0..4 are continuous at the knots to round-off (the fifth jumps),
// its ends are straight (f'' = f''' = 0) or clamped (f' given, f'' = 0) or take a given jet with
// free knots (an osculating cusp start: test_curved_cusp.cpp); and a quintic waypoint
// path keeps κ' continuous where the cubic's jumps, and gets the circle's β_1 that the cubic cannot.
#include <gtest/gtest.h>

#include <cmath>

#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/path_reference.hpp"
#include "ntrailer/quintic_spline.hpp"

using namespace ntrailer;

namespace {

/// The k-th derivative (0..5) of a piece at w.
double derivative(const QuinticPiece& c, double w, int k) {
  double r = 0.0;
  for (int j = 5; j >= k; --j) {
    double f = 1.0;
    for (int m = 0; m < k; ++m) f *= j - m;
    r = r * w + f * c[j];
  }
  return r;
}

const std::vector<double> kU = {0.0, 0.7, 1.1, 2.6, 3.0, 4.4, 5.1}, kF = {0.0, 0.9, -0.3, 1.2, 2.0, 0.4, 0.1};

}  // namespace

TEST(QuinticSpline, InterpolatesWithDerivativesZeroToFourContinuousAtTheKnots) {
  for (const std::optional<double> slope : {std::optional<double>{}, std::optional<double>{0.8}}) {
    const std::vector<QuinticPiece> p = quintic_spline(kU, kF, slope, slope ? std::optional(-0.5) : std::nullopt);
    ASSERT_EQ(p.size(), kU.size() - 1);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double h = kU[i + 1] - kU[i];
      EXPECT_NEAR(derivative(p[i], 0.0, 0), kF[i], 1e-14) << i;
      EXPECT_NEAR(derivative(p[i], h, 0), kF[i + 1], 1e-13) << i;
      if (i + 1 == p.size()) break;
      for (int k = 1; k <= 4; ++k) {  // left and right of knot i + 1, relative to the derivative's scale
        const double l = derivative(p[i], h, k), r = derivative(p[i + 1], 0.0, k);
        EXPECT_NEAR(l, r, 1e-12 * (1 + std::abs(r)) * std::pow(10.0, k)) << "knot " << i + 1 << ", order " << k;
      }
    }
    // The fifth derivative jumps (the spline is not one polynomial).
    EXPECT_GT(std::abs(derivative(p[0], kU[1] - kU[0], 5) - derivative(p[1], 0.0, 5)), 1e-3);
    // The ends: straight (f'' = f''' = 0), or f' given and f'' = 0.
    const QuinticPiece &a = p.front(), &b = p.back();
    const double hb = kU.back() - kU[kU.size() - 2];
    EXPECT_NEAR(derivative(a, 0.0, 2), 0.0, 1e-12);
    EXPECT_NEAR(derivative(b, hb, 2), 0.0, 1e-11);
    if (slope) {
      EXPECT_NEAR(derivative(a, 0.0, 1), 0.8, 1e-12);
      EXPECT_NEAR(derivative(b, hb, 1), -0.5, 1e-11);
    } else {
      EXPECT_NEAR(derivative(a, 0.0, 3), 0.0, 1e-11);
      EXPECT_NEAR(derivative(b, hb, 3), 0.0, 1e-10);
    }
  }
  EXPECT_THROW(quintic_spline({0.0, 1.0, 1.0}, {0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(quintic_spline({0.0}, {0.0}), std::invalid_argument);
}

TEST(QuinticSpline, AGivenStartJetWithTwoFreeKnots) {
  // f' … f'''' given at the start, the end straight: six conditions, so two knots' values are free
  // (solved for). The start takes the jet, the derivatives 0..4 agree at every knot (free or not),
  // the other knots are interpolated, and the count of conditions is checked.
  const std::vector<double> u = {0.0, 0.3, 0.6, 0.9, 1.7, 2.4}, f = {0.2, 0.0, 0.0, 0.5, -0.4, 0.3};
  const std::vector<bool> free = {false, true, true, false, false, false};
  const QuinticEnd start{{0.7, -1.2, 3.0, -5.0}};
  const std::vector<QuinticPiece> p = quintic_spline(u, f, start, QuinticEnd::straight(), free);
  ASSERT_EQ(p.size(), u.size() - 1);
  for (int k = 1; k <= 4; ++k) EXPECT_NEAR(derivative(p[0], 0.0, k), *start.derivative[k - 1], 1e-11) << k;
  EXPECT_NEAR(derivative(p.back(), u.back() - u[u.size() - 2], 2), 0.0, 1e-10);
  EXPECT_NEAR(derivative(p.back(), u.back() - u[u.size() - 2], 3), 0.0, 1e-9);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double h = u[i + 1] - u[i];
    if (!free[i + 1]) {
      EXPECT_NEAR(derivative(p[i], h, 0), f[i + 1], 1e-12) << i;
    }
    for (int k = 0; k <= 4; ++k)
      EXPECT_NEAR(derivative(p[i], h, k), derivative(p[i + 1], 0.0, k), 1e-10 * std::pow(10.0, k))
          << "knot " << i + 1 << ", derivative " << k;
  }
  EXPECT_NEAR(p[0][0], f[0], 1e-15);
  EXPECT_THROW(quintic_spline(u, f, start, QuinticEnd::straight()), std::invalid_argument);  // six, none free
  EXPECT_THROW(quintic_spline(u, f, QuinticEnd::straight(), QuinticEnd::straight(), free), std::invalid_argument);
}

TEST(QuinticSpline, TwoKnotsAreOneHermitePiece) {
  // A straight end at both knots: f = f0 + (f1 − f0) (10 s³ − 15 s⁴ + 6 s⁵) with f' free: check at the middle.
  const std::vector<QuinticPiece> p = quintic_spline({0.0, 2.0}, {1.0, 3.0});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(derivative(p[0], 1.0, 0), 2.0, 1e-14);  // odd about the middle
  EXPECT_NEAR(derivative(p[0], 2.0, 0), 3.0, 1e-14);
  EXPECT_NEAR(derivative(p[0], 2.0, 2), 0.0, 1e-14);
  EXPECT_NEAR(derivative(p[0], 2.0, 3), 0.0, 1e-13);
}

TEST(QuinticSpline, AQuinticPathKeepsKappaPrimeContinuousAtItsKnots) {
  // The S path of test_path_reference: the slope of κ(s) on either side of each interior waypoint
  // (one-sided differences over 1e-5 m of arc). The cubic's κ' jumps there (by 4.4 /m² at the
  // worst knot); the quintic's is continuous (1.8e-4: the differences' O(κ'' 1e-5)).
  const std::vector<PathPoint> s = {{0, 0}, {1, 0.3}, {2, -0.2}, {3.5, 0.4}, {4, 1.5}, {5, 2}};
  double jump[2] = {0.0, 0.0};
  for (PathSpline spline : {PathSpline::cubic, PathSpline::quintic}) {
    const PathReference r({{s, false}}, {0.3, 0.2, 0.5, 0.0}, spline);
    const double d = 1e-5;
    for (std::size_t k = 1; k + 1 < s.size(); ++k) {
      const double a = r.knot(0, k), k1 = r.curvature(0, a);
      const double left = (k1 - r.curvature(0, a - d)) / d, right = (r.curvature(0, a + d) - k1) / d;
      jump[spline == PathSpline::quintic] = std::max(jump[spline == PathSpline::quintic], std::abs(right - left));
    }
  }
  EXPECT_GT(jump[0], 1.0);
  EXPECT_LT(jump[1], 1e-3);
}

TEST(QuinticSpline, AQuinticWaypointCircleHasTheSteadyCirclesJointAnglesForN3) {
  // As AWaypointCircleHasTheSteadyCirclesJointAngles (test_path_reference): β_1 reads κ'', which
  // the cubic gets only to 2e-3 rad; the quintic's κ'' is continuous and all three are within 1e-6
  // (measured 1.7e-7, 6e-9, 7e-10 rad), κ = 1/R within 1e-7.
  const double R = 2.0;
  const std::vector<double> L = {0.25, 0.25, 0.25};
  std::vector<PathPoint> p;
  for (int i = 0; i < 97; ++i) p.push_back({R * std::cos(1.5 * M_PI * i / 96), R * std::sin(1.5 * M_PI * i / 96)});
  const PathReference r({{p, false}}, {0.2, 0.1, 1.0}, PathSpline::quintic);
  const FeasibleConfiguration f = feasible_configuration(r, L, r.duration() / 2);
  double Ri = R;
  for (int i = 2; i >= 0; --i) {
    EXPECT_NEAR(f.beta[i], std::atan(L[i] / Ri), 1e-6) << i;
    Ri = std::hypot(Ri, L[i]);
  }
  EXPECT_NEAR(r.curvature(0, r.length(0) / 2), 1 / R, 1e-7);
}
