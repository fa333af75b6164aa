// The recorded-trace reference (core's TraceReference, plugin `csv`): Sim1's own reference sampled
// every 10 ms is reproduced by the splines (posture, velocity, curvature), its jets are the
// derivatives of its posture, a backward trace faces against its motion, a halting trace is refused;
// gear changes: reverse docking's own waypoint reference, sampled, is reproduced with its cusp (the
// segments, σ, v_t → 0, θ continuous), and the traces whose gears cannot be read are refused at their row.
#include <gtest/gtest.h>

#include <cmath>

#include "ntrailer/path_reference.hpp"
#include "ntrailer/trace_gears.hpp"
#include "ntrailer/path_clock.hpp"
#include "ntrailer/trace_reference.hpp"
#include "ntrailer/unicycle_reference.hpp"
#include "series_test_support.hpp"

using namespace ntrailer;

namespace {

const UnicycleReference kSim1({0.15, 0.15, 0.3, 0.0}, {-0.2, 0.0, 0.0, 0.0}, {M_PI / 2, -1.0, 0.0}, 61.0);

/// configs/scenarios/reverse-docking.yaml's path: forward along y = 0, a cusp at (2.25, 0), backward
/// into the bay.
PathReference docking() {
  const std::vector<PathPoint> fwd = {{-1.5, 0}, {-0.75, 0}, {0, 0}, {0.75, 0}, {1.5, 0}, {2.25, 0}};
  const std::vector<PathPoint> back = {{2.25, 0}, {1.5, 0}, {0.8, -0.05}, {0.3, -0.35}, {0.05, -0.8}, {0, -1.3}};
  return PathReference({{fwd, false}, {back, true}}, {0.15, 0.1, 0.1, -1.0});
}

/// The first instant where σ is −1 (bisection to 1e-12 s).
double cusp_time(const Reference& r) {
  double a = 0.0, b = r.duration();
  while (b - a > 1e-12) (r.sigma((a + b) / 2) < 0 ? b : a) = (a + b) / 2;
  return b;
}

/// `ref` sampled every dt over [0, horizon] (with θ, or without).
TraceSamples sampled(const Reference& ref, double dt, double horizon, bool theta) {
  TraceSamples s;
  for (long k = 0; k * dt <= horizon + 1e-9; ++k) {
    const Posture<double> p = ref.posture(k * dt);
    s.t.push_back(k * dt);
    s.x.push_back(p.x);
    s.y.push_back(p.y);
    if (theta) s.theta.push_back(p.theta);
  }
  return s;
}

/// The row of the TraceInputError that trace_segments throws (−1: none).
long refused_at(const TraceSamples& s, bool reverse = false) {
  try {
    trace_segments(s, reverse);
  } catch (const TraceInputError& e) {
    return static_cast<long>(e.row);
  }
  return -1;
}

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
  EXPECT_THROW(TraceReference({0, 1, 2}, {0, 1, 0}, {0, 0, 0}, 1.0), std::invalid_argument);  // out and back in one gear: v = 0 at t = 1
  EXPECT_THROW(TraceReference({0}, {0}, {0}, 1.0), std::invalid_argument);
  EXPECT_THROW(TraceReference({0, 1, 1}, {0, 1, 2}, {0, 0, 0}, 1.0), std::invalid_argument);  // t repeats
}

TEST(TraceReference, ReverseDockingsSampledReferenceIsReproducedWithItsCusp) {
  // The waypoint reference of reverse docking (cusp at 26.2 s, at rest from 49.0 s), sampled every
  // 50 ms to 50 s (the rows after 49.0 s repeat the final position: its final stop), with and without
  // theta: two segments, forward then backward, the cusp within one sample period of the path's, the
  // posture within 2e-5 m and 2e-4 rad of the path's, v_t → 0 at the cusp and θ continuous there.
  const PathReference path = docking();
  const double tc = cusp_time(path), dt = 0.05;
  for (bool theta : {true, false}) {
    const std::vector<TraceSegment> segs = trace_segments(sampled(path, dt, 50.0, theta), false);
    ASSERT_EQ(segs.size(), 2u) << theta;
    EXPECT_EQ(segs[0].sigma, 1.0);
    EXPECT_EQ(segs[1].sigma, -1.0);
    EXPECT_TRUE(segs[0].end_at_rest && segs[1].start_at_rest && segs[1].end_at_rest && !segs[0].start_at_rest);
    const TraceReference trace(segs);
    const double tc_trace = cusp_time(trace);
    EXPECT_LE(std::abs(tc_trace - tc), dt) << theta << ": cusp at " << tc_trace << ", path's at " << tc;
    EXPECT_NEAR(trace.duration(), path.duration(), dt) << theta;
    EXPECT_GT(trace.path_speed(), 0.9 * path.path_speed());
    EXPECT_LT(trace.path_speed(), 1.01 * path.path_speed());
    double worst_p = 0.0, worst_th = 0.0;
    for (double t = 0.013; t < 50.0; t += 0.0371) {
      const Posture<double> a = trace.posture(t), b = path.posture(t);
      worst_p = std::max(worst_p, std::hypot(a.x - b.x, a.y - b.y));
      worst_th = std::max(worst_th, std::abs(std::remainder(a.theta - b.theta, 2 * M_PI)));
      EXPECT_EQ(trace.sigma(t), path.sigma(t) ) << t;
    }
    EXPECT_LT(worst_p, 2e-5) << theta;
    EXPECT_LT(worst_th, 2e-4) << theta;
    const ReferenceSample<double> before = trace.sample(tc_trace - 1e-6), at = trace.sample(tc_trace);
    EXPECT_LT(std::abs(at.v), 1e-12);  // at rest (to round-off)
    EXPECT_LT(std::abs(at.omega), 1e-12);
    EXPECT_LT(std::abs(before.v), 1e-6);
    // In the sample interval before the cusp the time law may turn back, by less than 1e-3 V.
    for (double t = tc_trace - dt; t < tc_trace; t += dt / 97) EXPECT_GT(trace.sample(t).v, -1e-3 * trace.path_speed()) << t;
    EXPECT_NEAR(before.q.theta, at.q.theta, 1e-6) << theta;
    EXPECT_LT(trace.sample(tc_trace + 0.5).v, 0.0);
    EXPECT_EQ(trace.sample(49.5).v, 0.0);  // after the final stop
  }
}

TEST(TraceReference, JetsThroughACuspAreTheDerivativesOfThePosture) {
  // Either side of the cusp (inside a piece): the jets against central differences of the posture,
  // and the unicycle relations ẋ = v cos θ, θ̇ = ω to order 4.
  const PathReference path = docking();
  const TraceReference r(trace_segments(sampled(path, 0.05, 50.0, true), false));
  const double tc = cusp_time(r), h = 1e-5;
  for (double t : {tc - 0.0213, tc + 0.0213, tc + 7.0123}) {
    const ReferenceJets j = r.jets(t, 4);
    const auto x = [&](double s) { return r.posture(s).x; };
    const auto th = [&](double s) { return r.posture(s).theta; };
    EXPECT_NEAR(j.x.derivative(1), (x(t + h) - x(t - h)) / (2 * h), 1e-9) << t;
    EXPECT_NEAR(j.theta.derivative(1), (th(t + h) - th(t - h)) / (2 * h), 1e-7) << t;
    Jet s, c;
    sincos(j.theta, s, c);
    const Jet dx = j.x.differentiated(), vc = j.v * c, dth = j.theta.differentiated();
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(dx[k], vc[k], 1e-10 * (1 + std::abs(vc[k]))) << t << " " << k;
      EXPECT_NEAR(dth[k], j.omega[k], 1e-10 * (1 + std::abs(dth[k]))) << t << " " << k;
    }
  }
}

TEST(TraceReference, ItsPathClockJetsAreTheReTimedOnesAndRegularAtTheCusp) {
  // TraceReference::path_clock_jet (r(w) driven at V) against the generic re-timing of its
  // real-time jets (on_path_clock) inside a piece away from the stops; and at the cusp, where the
  // time law is at rest, still the path driven at σ V with the tangent of the cusp.
  const PathReference path = docking();
  const TraceReference r(trace_segments(sampled(path, 0.05, 50.0, true), false));
  const double tc = cusp_time(r), V = r.path_speed();
  for (double t : {tc - 3.0213, tc + 7.0123}) {
    const ReferenceSample<Jet> a = r.path_clock_jet(t, 4), b = on_path_clock(r.sample_jet(t, 4), V);
    test::expect_same_series(a.q.theta, b.q.theta, 4, 1e-8, "theta", t);
    test::expect_same_series(a.q.y, b.q.y, 4, 1e-8, "y", t);
    test::expect_same_series(a.dq.x, b.dq.x, 4, 1e-8, "x'", t);
    test::expect_same_series(a.omega, b.omega, 4, 1e-7, "omega", t);
  }
  const ReferenceSample<Jet> c = r.path_clock_jet(tc + 1e-7, 4);
  EXPECT_DOUBLE_EQ(c.v[0], -V);
  EXPECT_NEAR(std::hypot(c.dq.x[0], c.dq.y[0]), V, 1e-12);
  EXPECT_NEAR(c.q.theta[0], r.posture(tc).theta, 1e-6);
  for (int k = 0; k <= 4; ++k) EXPECT_TRUE(std::isfinite(c.ddq.theta[k])) << k;
}

TEST(TraceGears, TheGearsOfATraceAreRead) {
  // Without theta: forward out, a turn back at row 2 (the farthest sample), back in; `reverse`
  // starts backward. With theta: the heading decides (here facing +x, so the way out is backward).
  const TraceSamples out_back{{0, 1, 2, 3, 4}, {0, 1, 2, 1, 0}, {0, 0.01, 0, -0.01, 0}, {}};
  std::vector<TraceSegment> s = trace_segments(out_back, false);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].t, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(s[1].t, (std::vector<double>{2, 3, 4}));
  EXPECT_EQ(s[0].sigma, 1.0);
  EXPECT_EQ(s[1].sigma, -1.0);
  ASSERT_TRUE(s[0].end_tangent && s[1].start_tangent);
  EXPECT_NEAR((*s[0].end_tangent)[0], 1.0, 1e-3);  // along the motion before the cusp, against it after
  EXPECT_EQ((*s[1].start_tangent)[0], -(*s[0].end_tangent)[0]);
  EXPECT_FALSE(s[1].end_at_rest);
  EXPECT_EQ(trace_segments(out_back, true)[0].sigma, -1.0);
  TraceSamples with_theta = out_back;
  with_theta.theta = {M_PI, M_PI, M_PI, M_PI, M_PI};
  s = trace_segments(with_theta, false);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].sigma, -1.0);
  EXPECT_EQ(s[1].sigma, 1.0);
  // Rows that repeat the last position are the final stop.
  s = trace_segments({{0, 1, 2, 3, 4}, {0, 1, 2, 2, 2}, {0, 0, 0, 0, 0}, {}}, false);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].t.size(), 3u);
  EXPECT_TRUE(s[0].end_at_rest);
}

TEST(TraceGears, TracesWhoseGearsCannotBeReadAreRefusedAtTheirRow) {
  EXPECT_EQ(refused_at({{0, 1, 2, 3}, {0, 1, 1, 1}, {0, 0, 1, 2}, {}}), 1);        // a 90° turn without theta
  EXPECT_EQ(refused_at({{0, 1, 2, 3}, {0, 1, 1, 2}, {0, 0, 0, 0}, {}}), 2);        // a halt inside
  EXPECT_EQ(refused_at({{0, 1, 2}, {0, 1, 2}, {0, 0, 0}, {M_PI / 2, M_PI / 2, M_PI / 2}}), 1);  // across theta
  EXPECT_EQ(refused_at({{0, 1, 2, 3}, {0, 1, 0.5, 0}, {0, 0, 0, 0}, {}}), 1);      // a cusp one step after the start
  EXPECT_EQ(refused_at({{0, 1, 2, 3, 4, 5}, {0, 1, 2, 1, 2, 3}, {0, 0, 0, 0, 0, 0}, {}}), 3);  // two cusps one step apart
  EXPECT_EQ(refused_at({{0, 1, 2, 3}, {0, 1, 2, 1}, {0, 0, 0, 0}, {}}), 2);        // a cusp one step before the end
  EXPECT_EQ(refused_at({{0, 1, 2, 3, 4}, {0, 1, 2, 1, 0}, {0, 0, 0, 0, 0}, {}}), -1);  // a cusp with 2 steps each side
  // The time law turning back without a gear change: nearly at rest at row 2, then fast again.
  const std::vector<double> t = {0, 1, 2, 3, 4}, x = {0, 1, 1.0000001, 3, 4}, y(5, 0.0);
  try {
    TraceReference r(t, x, y, 1.0);
    ADD_FAILURE() << "accepted a time law that turns back";
  } catch (const TraceInputError& e) {
    EXPECT_TRUE(e.row == 2 || e.row == 3) << e.row << ": " << e.what();
  }
}
