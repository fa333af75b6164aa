// Gear changes in the cascade (docs/references.md, "Gear changes (cusps)"): the reference on the
// path clock, σ read per sample and the re-seeding when it switches, the halt at rest, and
// straight-line forward → backward cusps with N = 1 and N = 3 that end on the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config.hpp"
#include "ntrailer/cascade_controller.hpp"
#include "ntrailer/lane_simulation.hpp"
#include "ntrailer/plant_lanes.hpp"
#include "ntrailer/path_clock.hpp"
#include "ntrailer/path_reference.hpp"
#include "ntrailer/simulator.hpp"
#include "series_test_support.hpp"

using namespace ntrailer;

namespace {

/// ω_N = ω_t + (θ_t − θ_N), v_N = v_t: enough to see which σ and reference the controller used. One
/// Atan2c slot (of the heading θ_N itself), so its re-seeding shows.
class EchoTracker final : public Tracker {
 public:
  int memory_size() const override { return 1; }
  TrackerOutput<double> evaluate(const TrackerInput<double>& in, TrackerContext<double>& ctx) const override {
    seen_sigma = in.sigma;
    seen_v = in.ref.v;
    ctx.atan2c(0, std::sin(in.q.theta), std::cos(in.q.theta), in.q.theta);
    return {in.ref.omega + (in.ref.q.theta - in.q.theta), in.ref.v};
  }
  TrackerOutput<Jet> evaluate(const TrackerInput<Jet>& in, TrackerContext<Jet>&) const override {
    return {in.ref.omega, in.ref.v};
  }
  mutable double seen_sigma = 0.0, seen_v = 0.0;  // test-only (one controller at a time)
};

/// Returns 0 and records its resets and the time steps it was given.
class RecordingEstimator final : public BetaDotEstimator {
 public:
  void reset(std::span<double>, double beta_d0, double) const override { resets.push_back(beta_d0); }
  EstimatorOutput estimate(std::span<double>, const EstimatorInput& in) const override {
    steps.push_back(in.h);
    return {0.0, false};
  }
  mutable std::vector<double> resets, steps;
};

struct Rig {
  std::shared_ptr<EchoTracker> tracker = std::make_shared<EchoTracker>();
  std::shared_ptr<RecordingEstimator> estimator = std::make_shared<RecordingEstimator>();
  CascadeController controller;
  explicit Rig(double path_speed)
      : controller(
            [&] {
              ControllerModel m;
              m.modules = {{0.25, 5.0}};
              m.sigma = 1.0;
              m.path_speed = path_speed;
              return m;
            }(),
            tracker, {estimator}) {}
  /// One sample at time t with the reference moving straight along x at v (σ given).
  ControlOutput step(ControllerState& s, double t, double v, double sigma, double theta = 0.0) const {
    ReferenceSample<double> r;
    r.v = v;
    r.dq.x = v;
    const std::vector<double> q = {0.1, theta, 0.0, 0.0};
    return controller.step(s, ControllerInput{t, q, r, nullptr, {}, sigma});
  }
};

/// A run of the paper's robot (N trailers, L_i = 0.25 m, VFO, filtered β̇) on a straight line, 1 m
/// forward, a cusp, and back to x = 0.2 m, started y0 beside the path.
RunSummary straight_cusp(int N, double horizon, double y0 = 0.02,
                         const std::string& estimators = "{plugin: filtered, params: {T_F: 0.05}}") {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("gear_change_" + std::to_string(N) + ".yaml");
  const double gains[] = {50, 20, 5};
  std::ostringstream y;
  y << "horizon: " << horizon << "\nplant: {lengths: [";
  for (int i = 0; i < N; ++i) y << (i ? ", " : "") << 0.25;
  y << "], initial: {near_reference: {y: " << y0 << "}}}\n"
       "reference: {plugin: waypoints, params: {points: [[0, 0], [0.5, 0], [1, 0], [0.6, 0], [0.2, 0]], "
       "cusps: [[2]], speed: 0.15, acceleration: 0.1}}\ncontroller: {gains: [";
  for (int i = 0; i < N; ++i) y << (i ? ", " : "") << gains[3 - N + i];
  y << "], sample_period: 0.001, tracker: {plugin: vfo, params: {k_a: 2, k_p: 1}}, "
       "estimators: " << estimators << "}\n";
  std::ofstream(file) << y.str();
  const Config c = load_config(file, {}, {});
  std::filesystem::remove(file);
  return simulate(instantiate(c).loop());
}

}  // namespace

TEST(PathClock, TheReferenceIsDrivenAtTheCruiseSpeedOnThePathClock) {
  // An S-path from rest: in its ramps (λ < 1) the path-clock sample moves at σ V along the same
  // tangent, its ω' is κ V, and its second derivatives are the unicycle's at constant speed.
  const std::vector<PathPoint> p = {{0, 0}, {1, 0.3}, {2, -0.2}, {3, 0.4}};
  for (bool reverse : {false, true}) {
    const PathReference r({{p, reverse}}, {0.3, 0.2, 0.5, 0.0});
    const double V = r.path_speed();
    EXPECT_DOUBLE_EQ(V, r.cruise(0));
    for (double t : {0.3, 1.1, r.duration() - 0.4}) {
      const ReferenceSample<double> s = r.sample(t);
      const double lambda = path_clock_rate(s, V);
      ASSERT_GT(lambda, 0.0);
      ASSERT_LT(lambda, 1.0) << t;
      const ReferenceSample<double> n = on_path_clock(s, lambda, V);
      EXPECT_NEAR(n.v, reverse ? -V : V, 1e-12);
      EXPECT_NEAR(std::hypot(n.dq.x, n.dq.y), V, 1e-12);
      EXPECT_NEAR(std::atan2(n.dq.y, n.dq.x), std::atan2(s.dq.y, s.dq.x), 1e-12);
      // θ̈' = dω'/dτ' = κ'(s) V²: the curvature's slope from finite differences of ω/ṡ over the path.
      const double dt = 1e-4;
      const auto kappa = [&](double tt) { const ReferenceSample<double> a = r.sample(tt); return a.omega / std::abs(a.v); };
      const double ds = std::abs(s.v) * 2 * dt;
      EXPECT_NEAR(n.ddq.theta, (kappa(t + dt) - kappa(t - dt)) / ds * V * V, 1e-5) << t;
      EXPECT_NEAR(n.ddq.x, -n.v * n.omega * std::sin(s.q.theta), 1e-15);
      EXPECT_NEAR(n.omega, kappa(t) * V, 1e-9);
    }
  }
}

/// The jets of a circle of radius R driven at v(τ) = v0 + a τ (sample_jet's layout, order K).
ReferenceSample<Jet> accelerating_circle(double R, double v0, double a, int K) {
  const Jet s = Jet::variable(0.0, K + 2), arc = v0 * s + 0.5 * a * s * s, phi = arc / R;
  const Jet th = phi + M_PI_2, x = R * cos(phi), y = R * sin(phi);  // backward: the same heading
  ReferenceSample<Jet> r;
  r.q = {th.truncated(K), x.truncated(K), y.truncated(K)};
  const Jet dth = th.differentiated(), dx = x.differentiated(), dy = y.differentiated();
  r.dq = {dth.truncated(K), dx.truncated(K), dy.truncated(K)};
  r.ddq = {dth.differentiated().truncated(K), dx.differentiated().truncated(K), dy.differentiated().truncated(K)};
  r.v = (v0 + a * s).truncated(K);
  r.omega = r.dq.theta;
  return r;
}

TEST(PathClock, TheJetsOfAnAcceleratingCircleAreTheUniformCircleAtV) {
  // On τ' the circle is driven at the constant σ V: θ' = θ_0 + σ V s'/R exactly, x' = R cos(σ V s'/R),
  // y' = R sin(σ V s'/R) in every coefficient, whatever the acceleration; orders 0–2 are the
  // closed form of the double sample's on_path_clock.
  const double R = 1.7, V = 0.9;
  for (double v0 : {0.3, -0.3}) {
    for (int K : {0, 3, 8}) {
      const ReferenceSample<Jet> n = on_path_clock(accelerating_circle(R, v0, 0.4 * v0, K), V);
      const double sv = v0 < 0 ? -V : V;
      const Jet phi = (sv / R) * Jet::variable(0.0, K + 2), x = R * cos(phi), y = R * sin(phi);
      EXPECT_DOUBLE_EQ(n.v[0], sv);
      for (int k = 0; k <= K; ++k) {
        EXPECT_NEAR(n.q.theta[k], k == 0 ? M_PI_2 : k == 1 ? sv / R : 0.0, 1e-12) << K << " " << k;
        EXPECT_NEAR(n.q.x[k], x[k], 1e-12) << K << " " << k;
        EXPECT_NEAR(n.q.y[k], y[k], 1e-12) << K << " " << k;
        EXPECT_NEAR(n.dq.x[k], x.differentiated()[k], 1e-12) << K << " " << k;
        EXPECT_NEAR(n.ddq.y[k], y.differentiated().differentiated()[k], 1e-12) << K << " " << k;
        EXPECT_NEAR(n.omega[k], k == 0 ? sv / R : 0.0, 1e-12) << K << " " << k;
      }
      // The double sample's closed form at the same point.
      const ReferenceSample<Jet> j = accelerating_circle(R, v0, 0.4 * v0, 0);
      ReferenceSample<double> d;
      d.q = {j.q.theta[0], j.q.x[0], j.q.y[0]};
      d.dq = {j.dq.theta[0], j.dq.x[0], j.dq.y[0]};
      d.ddq = {j.ddq.theta[0], j.ddq.x[0], j.ddq.y[0]};
      d.v = j.v[0];
      d.omega = j.omega[0];
      const ReferenceSample<double> c = on_path_clock(d, path_clock_rate(d, V), V);
      EXPECT_NEAR(c.ddq.theta, n.ddq.theta[0], 1e-12);
      EXPECT_NEAR(c.ddq.x, n.ddq.x[0], 1e-12);
      EXPECT_NEAR(c.dq.y, n.dq.y[0], 1e-12);
    }
  }
}

TEST(PathClock, APathsOwnPathClockJetsAreTheReTimedOnes) {
  // PathReference::path_clock_jet (its geometry driven at ṡ = V) against the generic re-timing of
  // its real-time jets (on_path_clock), in a ramp away from the stop where the latter is well
  // conditioned (in the ramp from rest; close to a stop only the path's own jets keep their digits).
  const PathReference r({{{{0, 0}, {1, 0.3}, {2, -0.2}, {3, 0.4}}, false}}, {0.3, 0.2, 0.5, 0.0});
  const double V = r.path_speed();
  for (double t : {0.6, 1.1}) {
    const ReferenceSample<Jet> a = r.path_clock_jet(t, 4), b = on_path_clock(r.sample_jet(t, 4), V);
    test::expect_same_series(a.q.theta, b.q.theta, 4, 1e-9, "theta", t);
    test::expect_same_series(a.q.x, b.q.x, 4, 1e-9, "x", t);
    test::expect_same_series(a.ddq.y, b.ddq.y, 4, 1e-8, "y''", t);
    test::expect_same_series(a.omega, b.omega, 4, 1e-8, "omega", t);
    EXPECT_DOUBLE_EQ(a.v[0], V);
  }
}

TEST(GearChange, TheExactBetaDotPassesTheCuspOnThePathClock) {
  // The Lie-derivative β̇ (analytic) on the path clock's jets (PathReference::path_clock_jet): the
  // same straight cusp as below ends within 1 mm with straight joints. Before, the exact β̇ kept the
  // real clock; with the generic re-timing of the real-time jets (on_path_clock), which loses its
  // digits close to the stop, N = 2 jack-knifed 0.05 s before the cusp.
  for (int N : {1, 2, 3}) {
    const RunSummary r = straight_cusp(N, 18.0, 0.02, "{plugin: analytic}");
    ASSERT_TRUE(r.ok()) << "N = " << N << ": " << r.status;
    EXPECT_EQ(r.completed, true) << N;
    EXPECT_LT(r.e_norm_final, 1e-3) << N;
    for (double b : r.beta_final) EXPECT_LT(std::abs(b), 1e-2) << N;
  }
}

TEST(GearChange, TheExactBetaDotDocksThroughTheCuspFromWaypointsAndFromACsv) {
  // Reverse docking (N = 3) with the Lie-derivative β̇ on the path clock, from its waypoints and
  // from its CSV trace (TraceReference::path_clock_jet).
  for (const char* name : {"reverse-docking", "reverse-docking-csv"}) {
    const Config c = load_config(std::string(NTRAILER_SOURCE_DIR) + "/configs/scenarios/" + name + ".yaml",
                                 {"controller.estimators={plugin: analytic}"}, {});
    const RunSummary r = simulate(instantiate(c).loop());
    ASSERT_TRUE(r.ok()) << name << ": " << r.status;
    EXPECT_EQ(r.completed, true) << name;
    EXPECT_LT(r.e_norm_final, 1e-2) << name;
  }
}

TEST(GearChange, SigmaIsReadPerSampleAndItsSwitchReseedsTheController) {
  const Rig rig(0.0);  // the real clock
  auto s = rig.controller.make_state();
  rig.step(*s, 0.000, 0.2, 1.0);
  rig.step(*s, 0.001, 0.2, 1.0, 0.05);
  EXPECT_EQ(rig.tracker->seen_sigma, 1.0);
  EXPECT_DOUBLE_EQ(rig.controller.tracker_memory(*s)[0].last, 0.05);
  EXPECT_EQ(rig.estimator->resets.size(), 1u);
  // The gear changes: the tracker sees σ = −1 and its Atan2c takes the branch nearest θ_N again (the
  // memory kept from before would return 0.05 for the heading 2π + 0.05; re-seeded it returns the
  // heading itself), and the estimator restarts with a first step of 0.
  const double turned = 2 * M_PI + 0.05;
  rig.step(*s, 0.002, -0.2, -1.0, turned);
  EXPECT_EQ(rig.tracker->seen_sigma, -1.0);
  EXPECT_DOUBLE_EQ(rig.controller.tracker_memory(*s)[0].last, turned);
  ASSERT_EQ(rig.estimator->resets.size(), 2u);
  EXPECT_EQ(rig.estimator->steps.back(), 0.0);
  // Without σ in the input the model's σ is used.
  auto s2 = rig.controller.make_state();
  rig.step(*s2, 0.0, 0.2, 0.0);
  EXPECT_EQ(rig.tracker->seen_sigma, 1.0);
}

TEST(GearChange, OnThePathClockTheCommandScalesWithTheReferenceAndHaltsAtRest) {
  const Rig rig(0.2);  // V = 0.2 m/s
  auto s = rig.controller.make_state();
  const ControlOutput cruise = rig.step(*s, 0.000, 0.2, 1.0);
  const ControlOutput slow = rig.step(*s, 0.001, 0.05, 1.0);  // λ = 1/4
  EXPECT_NEAR(rig.tracker->seen_v, 0.2, 1e-15);                // the tracker sees the cruise speed
  EXPECT_NEAR(slow.v0, cruise.v0 / 4, 1e-12);
  EXPECT_NEAR(rig.estimator->steps.back(), 0.5 * (1.0 + 0.25) * 0.001, 1e-18);  // τ' advanced by ∫λ dτ
  // At rest: u_0 = 0 and the controller's state is left as it was (no tracker call, no estimate).
  const std::size_t estimates = rig.estimator->steps.size();
  const Atan2cMemory before = rig.controller.tracker_memory(*s)[0];
  const ControlOutput rest = rig.step(*s, 0.002, 0.0, 1.0, 0.3);
  EXPECT_EQ(rest.omega0, 0.0);
  EXPECT_EQ(rest.v0, 0.0);
  EXPECT_EQ(rig.estimator->steps.size(), estimates);
  EXPECT_EQ(rig.controller.tracker_memory(*s)[0].last, before.last);
  // Moving again at λ = 1/2: τ' advanced over the last interval only, from λ = 0.
  rig.step(*s, 0.003, 0.1, 1.0);
  EXPECT_NEAR(rig.estimator->steps.back(), 0.5 * 0.5 * 0.001, 1e-18);
}

TEST(GearChange, AStraightForwardBackwardCuspEndsOnTheReference) {
  // 1 m forward, the cusp at 7.9 s, 0.8 m backward, at rest from 15.5 s; the run continues 2.5 s
  // past the end. Started 2 cm beside the path (N = 3: max |β| 2.1 rad in that first transient),
  // each chain passes the cusp, stops at the end within 1 mm of it and with its joints straight
  // within 1e-2 rad. On the real clock the N = 1 run ends turned round (‖ē‖ = 3.1, θ off by
  // nearly π) and the N = 3 run jack-knifes at 7.83 s, at the cusp.
  for (int N : {1, 3}) {
    const RunSummary r = straight_cusp(N, 18.0);
    ASSERT_TRUE(r.ok()) << "N = " << N << ": " << r.status;
    EXPECT_EQ(r.completed, true) << N;
    EXPECT_LT(r.e_norm_final, 1e-3) << N;
    for (double b : r.beta_final) EXPECT_LT(std::abs(b), 1e-2) << N;
    EXPECT_GT(r.jack_knife_margin, 0.5) << N;
  }
}

TEST(GearChange, OffTrackingIsMeasuredWithinADirectionOfTravel) {
  // Started on the straight path, the follower drives exactly in the leader's track both ways:
  // off-tracking 0. Without the restart of the traced paths at the gear change, the tractor, the
  // follower after the cusp, was abreast of the last trailer's forward path there, Σ L_i away
  // (reverse docking reported 0.749995 m = 3 × 0.25 m).
  for (int N : {1, 3}) {
    const RunSummary r = straight_cusp(N, 18.0, 0.0);
    ASSERT_TRUE(r.ok()) << "N = " << N << ": " << r.status;
    ASSERT_TRUE(r.off_tracking_max) << N;
    EXPECT_LT(*r.off_tracking_max, 1e-6) << N;
  }
}

TEST(GearChange, APathThatComesToRestHasNoLaneVersion) {
  // The lanes' cascade keeps the real clock and one σ: such a run is refused there (and runs scalar).
  if (!lanes::available()) GTEST_SKIP() << "no lane kernels";
  const Config c = load_config(std::string(NTRAILER_SOURCE_DIR) + "/configs/scenarios/reverse-docking.yaml", {}, {});
  const RunSetup setup = instantiate(c);
  EXPECT_NE(lane_obstacle(setup.loop()).find("comes to rest"), std::string::npos);
}
