// The sampled loop and the controller interface: one loop under simulate(), deep copies of its
// state, the controller's signals in the log (and not computed when nobody logs), the estimator's
// exact flag deciding the chain's propagation, structured plugin failures (also for exceptions
// that are not std::exception) and controller errors with their module.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "config.hpp"
#include "ntrailer/cascade_controller.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/linearization.hpp"
#include "ntrailer/plugin_registry.hpp"
#include "ntrailer/sampled_loop.hpp"
#include "ntrailer/simulator.hpp"
#include "ntrailer/unicycle_reference.hpp"

using namespace ntrailer;

namespace {

const std::string kSim2 = std::string(NTRAILER_SOURCE_DIR) + "/configs/paper/sim2.yaml";

/// A proportional unicycle law with one signal; counts the evaluations that were asked for signals.
/// Throws `42` (not a std::exception) from `throw_after` on, when set.
class CountingTracker final : public Tracker {
 public:
  explicit CountingTracker(double throw_after = -1.0) : throw_after_(throw_after) {}
  std::vector<std::string> signal_names() const override { return {"e_x"}; }
  TrackerOutput<double> evaluate(const TrackerInput<double>& in, TrackerContext<double>& ctx) const override {
    if (throw_after_ >= 0.0 && in.t >= throw_after_) throw 42;
    if (ctx.logging()) ++logged;
    ctx.signal(0, in.ref.q.x - in.q.x);
    return law(in);
  }
  TrackerOutput<Jet> evaluate(const TrackerInput<Jet>& in, TrackerContext<Jet>&) const override { return law(in); }
  mutable int logged = 0;  // test-only counter (one run at a time)

 private:
  template <class T>
  static TrackerOutput<T> law(const TrackerInput<T>& in) {
    return {in.ref.omega + 0.5 * (in.ref.q.theta - in.q.theta), in.ref.v + 0.5 * (in.ref.q.x - in.q.x)};
  }
  double throw_after_;
};

/// Returns the Lie derivative it is given, flagged exact or not; records what module 1 saw.
class FlaggedExact final : public BetaDotEstimator {
 public:
  FlaggedExact(bool exact, std::vector<double>* seen = nullptr) : exact_(exact), seen_(seen) {}
  bool needs_lie_derivative() const override { return true; }
  EstimatorOutput estimate(std::span<double>, const EstimatorInput& in) const override {
    if (seen_) seen_->push_back(in.lie_derivative);
    return {in.lie_derivative, exact_};
  }

 private:
  bool exact_;
  std::vector<double>* seen_;
};

class ThrowingEstimator final : public BetaDotEstimator {
 public:
  EstimatorOutput estimate(std::span<double>, const EstimatorInput& in) const override {
    if (in.t > 0.0105) throw std::runtime_error("estimator gave up");
    return {0.0, false};
  }
};

struct LoopRun {
  std::unique_ptr<StandardNTrailer> plant;
  std::unique_ptr<UnicycleReference> ref;
  std::unique_ptr<CascadeController> controller;
  SimulationOptions options;
  std::vector<double> q0;
  ClosedLoop loop() const { return {*plant, *ref, *controller, q0, options, {}}; }
};

/// Sim2's geometry (N = 3, circle, backward) with a given tracker and estimators, short horizon.
LoopRun make_run(std::shared_ptr<const Tracker> tracker, std::vector<std::shared_ptr<const BetaDotEstimator>> est,
             double horizon = 0.5) {
  LoopRun r;
  r.plant = std::make_unique<StandardNTrailer>(std::vector<double>{0.25, 0.25, 0.25});
  r.ref = std::make_unique<UnicycleReference>(Profile{0.15}, Profile{-0.2}, Posture<double>{M_PI / 2, -1.0, 0.0}, horizon);
  ControllerModel m;
  for (double k : {50.0, 20.0, 5.0}) m.modules.push_back({0.25, k});
  m.sigma = r.ref->sigma();
  m.tracker_name = "counting";
  m.estimator_names = {"first", "second", "third"};
  r.controller = std::make_unique<CascadeController>(m, std::move(tracker), std::move(est));
  r.options.horizon = horizon;
  r.q0 = {0.0, 0.0, 0.0, M_PI - 0.1, 0.02, 0.0};
  return r;
}

std::vector<std::shared_ptr<const BetaDotEstimator>> zeros() {
  class Zero final : public BetaDotEstimator {
    EstimatorOutput estimate(std::span<double>, const EstimatorInput&) const override { return {0.0, false}; }
  };
  auto z = std::make_shared<Zero>();
  return {z, z, z};
}

}  // namespace

TEST(SampledLoop, RunEqualsAdvanceAndCopiesAreDeep) {
  const Config c = load_config(kSim2, {"horizon=0.2"}, {});
  const RunSetup setup = instantiate(c);
  const NTrailerDynamics plant(*setup.plant);
  const SampledLoop loop(plant, *setup.reference, *setup.controller, LoopOptions{});
  LoopState a = loop.make_state(setup.q0);
  for (int k = 0; k < 50; ++k) loop.advance(a);
  const LoopState frozen = a;  // a deep copy: advancing a must not move it
  LoopState b = loop.make_state(setup.q0);
  ASSERT_FALSE(loop.run(b, 100, {}));  // no observers: runs to sample 100 (controlled, not held)
  for (int k = 50; k < 100; ++k) loop.advance(a);
  loop.sample(a);
  loop.control(a);
  EXPECT_EQ(a.k(), 100);
  EXPECT_EQ(b.k(), 100);
  for (std::size_t i = 0; i < a.continuous().size(); ++i) EXPECT_EQ(a.continuous()[i], b.continuous()[i]);
  for (std::size_t i = 0; i < a.discrete().size(); ++i) EXPECT_EQ(a.discrete()[i], b.discrete()[i]);
  EXPECT_EQ(a.input().omega0, b.input().omega0);
  EXPECT_EQ(frozen.k(), 50);
  EXPECT_NE(frozen.continuous()[0], a.continuous()[0]);
  EXPECT_NE(frozen.discrete("estimator")[0], a.discrete("estimator")[0]);  // the filtered estimator's y_{k−1}
}

TEST(SampledLoop, DiscreteStateHasTheControllersNamedParts) {
  const Config c = load_config(kSim2, {}, {});
  const RunSetup setup = instantiate(c);
  const StateLayout& l = setup.controller->discrete_layout();
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0].name, "tracker_x");
  EXPECT_EQ(l[1].name, "tracker_xdot");
  EXPECT_EQ(l[2].name, "estimator");
  EXPECT_EQ(l[2].size, 2u);  // filtered (order 1): y_{k−1}, u_{k−1}; zero: none
  EXPECT_THROW(part(l, "nonexistent"), std::out_of_range);
  // The linearisation's coordinates follow the layout.
  const SampledLinearization lin = linearize_sampled(*setup.plant, *setup.controller, 0.15, -0.2, setup.options);
  ASSERT_EQ(lin.coordinates.size(), 3u + 3u + 2u);
  EXPECT_EQ(lin.coordinates[6], "estimator_0");
  EXPECT_EQ(lin.coordinates[7], "estimator_1");
}

TEST(SampledLoop, SimulateChecksThePeriodIsTheControllers) {
  LoopRun r = make_run(std::make_shared<CountingTracker>(), zeros());
  r.options.sample_period = 2e-3;
  EXPECT_THROW(simulate(r.loop()), std::invalid_argument);
}

TEST(Signals, LoggedWithNamesAndComputedOnlyWhenLogged) {
  auto tracker = std::make_shared<CountingTracker>();
  LoopRun r = make_run(tracker, zeros());
  r.options.log_period = 0.01;
  simulate(r.loop());
  EXPECT_EQ(tracker->logged, 0) << "no log: no evaluation may be asked for signals";
  int records = 0;
  simulate(r.loop(), [&](const LogRecord& rec) {
    ASSERT_EQ(rec.signal_names.size(), rec.signals.size());
    const std::vector<std::string> names(rec.signal_names.begin(), rec.signal_names.end());
    const std::vector<std::string> want{"omega_d_N", "v_d_N", "beta_dot_d_1", "beta_dot_d_2", "beta_dot_d_3",
                                        "tracker.e_x"};
    ASSERT_EQ(names, want);
    EXPECT_DOUBLE_EQ(rec.signals[5], rec.ref.x - rec.q[4]);  // e_x on the (noise-free) measurement
    for (int i = 2; i <= 4; ++i) EXPECT_EQ(rec.signals[i], 0.0);  // the zero estimators' β̇
    ++records;
  });
  EXPECT_EQ(records, 51);  // 0.5 s every 10 ms, both ends
  EXPECT_EQ(tracker->logged, 51) << "signals exactly at the logged samples";
}

TEST(Signals, PluginSignalsOfVfoAndEstimators) {
  const Config c = load_config(kSim2, {"horizon=0.05", "controller.estimators=[{plugin: analytic, params: {limit: 0.5}}, "
                                       "{plugin: levant}, {plugin: filtered, params: {order: 2}}]"},
                               {});
  const RunSetup setup = instantiate(c);
  const std::vector<std::string>& n = setup.controller->signal_names();
  const std::vector<std::string> want{"omega_d_N",          "v_d_N",           "beta_dot_d_1",
                                      "beta_dot_d_2",       "beta_dot_d_3",    "tracker.theta_a",
                                      "tracker.e_a",        "estimator1.lie_derivative", "estimator2.z0",
                                      "estimator2.raw",     "estimator3.difference_quotient",
                                      "estimator3.first_stage"};
  ASSERT_EQ(n, want);
  int checked = 0;
  simulate(setup.loop(), [&](const LogRecord& rec) {
    EXPECT_EQ(rec.signals[6], rec.signals[5] - rec.q[3]);              // e_a = θ_a − θ_N
    EXPECT_EQ(rec.signals[2], std::clamp(rec.signals[7], -0.5, 0.5));  // β̇_d1 = the saturated exact value
    ++checked;
  });
  EXPECT_GT(checked, 3);
}

TEST(ExactFlag, AnalyticSaysExactOnlyWhenNeitherSaturatedNorFiltered) {
  PluginRegistry reg;
  const auto p = reg.load<BetaDotEstimator>("analytic");
  auto make = [&](double limit, double T) {
    return PluginRegistry::make<BetaDotEstimator>(p, resolve_parameters(p->descriptor->parameters,
                                                                {{"limit", limit}, {"T_F", T}}, "analytic"));
  };
  std::vector<double> st(1);
  auto at = [&](const auto& e, double lie, double h) {
    EstimatorInput in{0.1, 0.0, h};
    in.lie_derivative = lie;
    return e->estimate(st, in);
  };
  const auto sat = make(1.0, 0.0);
  sat->reset(st, 0.0, 0.0);
  EXPECT_TRUE(at(sat, 0.9, 0.0).exact);
  EXPECT_TRUE(at(sat, 1.0, 1e-3).exact);  // at the limit: the value itself
  const EstimatorOutput clipped = at(sat, 1.5, 1e-3);
  EXPECT_EQ(clipped.value, 1.0);
  EXPECT_FALSE(clipped.exact);
  const auto low = make(0.0, 0.05);
  low->reset(st, 0.0, 0.0);
  EXPECT_TRUE(at(low, 0.3, 0.0).exact);  // the first sample passes the filter unchanged
  const EstimatorOutput f = at(low, 0.3, 1e-3);
  EXPECT_FALSE(f.exact) << "filtered, even though the value equals the input (a steady input)";
  EXPECT_EQ(f.value, 0.3);
}

TEST(ExactFlag, TheFlagNotTheValueDecidesThePropagation) {
  // Module 2's estimate is the exact value in both runs; only its flag differs. Module 1's Lie
  // derivative follows the chain along the desired flow: with the flag, through module 2's exact
  // feed-forward; without, through the held estimate — a different series.
  std::vector<double> seen_exact, seen_held;
  auto run = [&](bool flag, std::vector<double>* seen) {
    std::vector<std::shared_ptr<const BetaDotEstimator>> est{std::make_shared<FlaggedExact>(true, seen),
                                                             std::make_shared<FlaggedExact>(flag),
                                                             std::make_shared<FlaggedExact>(true)};
    LoopRun r = make_run(std::make_shared<CountingTracker>(), est, 0.02);
    return simulate(r.loop());
  };
  EXPECT_TRUE(run(true, &seen_exact).ok());
  EXPECT_TRUE(run(false, &seen_held).ok());
  ASSERT_EQ(seen_exact.size(), seen_held.size());
  bool differ = false;
  for (std::size_t k = 0; k < seen_exact.size(); ++k) differ = differ || seen_exact[k] != seen_held[k];
  EXPECT_TRUE(differ);
}

TEST(Errors, NonStdExceptionOfATrackerIsAPluginError) {
  LoopRun r = make_run(std::make_shared<CountingTracker>(0.0105), zeros());
  const RunSummary s = simulate(r.loop());
  EXPECT_EQ(s.termination, Termination::PluginError);
  EXPECT_EQ(s.status, "plugin error: threw an exception that is not a std::exception at t = 0.011 s");
  EXPECT_EQ(s.detail.plugin, "counting");
  EXPECT_FALSE(s.detail.module.has_value());
  ASSERT_TRUE(s.detail.time.has_value());
  EXPECT_NEAR(*s.detail.time, 0.011, 1e-15);
}

TEST(Errors, AnEstimatorsFailureNamesItsModule) {
  auto est = zeros();
  est[1] = std::make_shared<ThrowingEstimator>();
  LoopRun r = make_run(std::make_shared<CountingTracker>(), est);
  const RunSummary s = simulate(r.loop());
  EXPECT_EQ(s.termination, Termination::PluginError);
  EXPECT_EQ(s.status, "plugin error: estimator gave up at t = 0.011 s");
  EXPECT_EQ(s.detail.plugin, "second");
  EXPECT_EQ(s.detail.module, 2);
}

TEST(Errors, ControllerErrorCarriesTheModuleNotAKeyPath) {
  class NoJets final : public Tracker {
    bool supports_jets() const override { return false; }
    TrackerOutput<double> evaluate(const TrackerInput<double>&, TrackerContext<double>&) const override { return {}; }
    TrackerOutput<Jet> evaluate(const TrackerInput<Jet>&, TrackerContext<Jet>&) const override { return {}; }
  };
  auto est = zeros();
  est[1] = std::make_shared<FlaggedExact>(true);
  try {
    make_run(std::make_shared<NoJets>(), est);
    FAIL() << "no ControllerError";
  } catch (const ControllerError& e) {
    EXPECT_EQ(e.module(), 2);
    EXPECT_EQ(std::string(e.what()).find("controller.estimators"), std::string::npos) << e.what();
  }
}
