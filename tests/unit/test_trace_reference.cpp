// The recorded-trace reference (core's TraceReference, plugin `csv`): Sim1's own reference sampled
// every 10 ms is reproduced by the splines (posture, velocity, curvature), its jets are the
// derivatives of its posture, a backward trace faces against its motion, a halting trace is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "ntrailer/trace_reference.hpp"
#include "ntrailer/unicycle_reference.hpp"

using namespace ntrailer;

namespace {

const UnicycleReference kSim1({0.15, 0.15, 0.3, 0.0}, {-0.2, 0.0, 0.0, 0.0}, {M_PI / 2, -1.0, 0.0}, 61.0);

TraceReference sim1_trace(double dt, double horizon) {
  std::vector<double> t, x, y;
  for (long k = 0; k * dt <= horizon + 1e-9; ++k) {
    const Posture<double> p = kSim1.posture(k * dt);
    t.push_back(k * dt);
    x.push_back(p.x);
    y.push_back(p.y);
  }
  return TraceReference(t, x, y, -1.0);
}

}  // namespace

TEST(TraceReference, ReproducesTheSampledUnicycle) {
  const TraceReference r = sim1_trace(0.01, 60.0);
  for (double t : {5.005, 17.3, 33.333, 58.9}) {
    const ReferenceSample<double> a = r.sample(t), b = kSim1.sample(t);
    EXPECT_NEAR(a.q.x, b.q.x, 1e-9) << t;
    EXPECT_NEAR(a.q.y, b.q.y, 1e-9) << t;
    EXPECT_NEAR(std::remainder(a.q.theta - b.q.theta, 2 * M_PI), 0.0, 1e-7) << t;
    EXPECT_NEAR(a.v, b.v, 1e-7) << t;
    EXPECT_NEAR(a.omega, b.omega, 1e-4) << t;
  }
  EXPECT_EQ(r.sigma(3.0), -1.0);
  EXPECT_EQ(r.duration(), 60.0);
}

TEST(TraceReference, JetsAreTheDerivativesOfThePosture) {
  const TraceReference r = sim1_trace(0.05, 20.0);
  const double t = 7.3, h = 1e-4;  // inside one piece
  const ReferenceJets j = r.jets(t, 4);
  const auto x = [&](double s) { return r.posture(s).x; };
  const auto th = [&](double s) { return r.posture(s).theta; };
  EXPECT_NEAR(j.x.derivative(1), (x(t + h) - x(t - h)) / (2 * h), 1e-8);
  EXPECT_NEAR(j.theta.derivative(1), (th(t + h) - th(t - h)) / (2 * h), 1e-7);
  EXPECT_NEAR(j.theta.derivative(2), (th(t + h) - 2 * th(t) + th(t - h)) / (h * h), 1e-3);
  Jet s, c;
  sincos(j.theta, s, c);
  const Jet dx = j.x.differentiated(), vc = j.v * c, dth = j.theta.differentiated();
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(dx[k], vc[k], 1e-10 * (1 + std::abs(vc[k]))) << k;   // ẋ = v cos θ
    EXPECT_NEAR(dth[k], j.omega[k], 1e-10 * (1 + std::abs(dth[k]))) << k;  // θ̇ = ω
  }
}

TEST(TraceReference, AHaltIsRefused) {
  EXPECT_THROW(TraceReference({0, 1, 2}, {0, 1, 0}, {0, 0, 0}, 1.0), std::invalid_argument);  // out and back: v = 0 at t = 1
  EXPECT_THROW(TraceReference({0}, {0}, {0}, 1.0), std::invalid_argument);
  EXPECT_THROW(TraceReference({0, 1, 1}, {0, 1, 2}, {0, 0, 0}, 1.0), std::invalid_argument);  // t repeats
}
