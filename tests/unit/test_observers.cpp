// The observers of a run, each alone and in simulate(): early ends with their structured detail
// (jack-knife, divergence, non-finite, the wall-clock limit) and the metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "config.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/loop_observers.hpp"
#include "ntrailer/scenario_metrics.hpp"
#include "ntrailer/simulator.hpp"

using namespace ntrailer;

namespace {

const std::string kSim2 = std::string(NTRAILER_SOURCE_DIR) + "/configs/paper/sim2.yaml";

/// A loop on Sim2 and its state after `samples` samples (sampled and controlled, not held).
struct Fixture {
  Config config = load_config(kSim2, {"horizon=1"}, {});
  RunSetup setup = instantiate(config);
  NTrailerDynamics plant{*setup.plant};
  SampledLoop loop{plant, *setup.reference, *setup.controller, LoopOptions{}};
  LoopState at(long samples) {
    LoopState s = loop.make_state(setup.q0);
    for (long k = 0; k < samples; ++k) loop.advance(s);
    loop.sample(s);
    loop.control(s);
    return s;
  }
};

}  // namespace

TEST(Observers, JackKnifeNamesTheJointAndTheAngle) {
  Fixture f;
  f.setup.q0[1] = 0.4;  // β_2
  const LoopState s = f.at(0);
  EXPECT_FALSE(JackKnifeGuard(3, 0.5).on_sample(s));
  const auto stop = JackKnifeGuard(3, 0.3).on_sample(s);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->termination, Termination::JackKnife);
  EXPECT_EQ(stop->status, "jack-knife: |beta_2| = 0.4 rad > limit 0.3 at t = 0 s");
  EXPECT_EQ(stop->detail.joint, 2);
  EXPECT_EQ(stop->detail.value, 0.4);
}

TEST(Observers, DivergenceAndNonFinite) {
  Fixture f;
  LoopState s = f.at(3);
  const auto d = DivergenceGuard(0.5).on_sample(s);  // Sim2 starts 1 m off
  ASSERT_TRUE(d);
  EXPECT_EQ(d->termination, Termination::Divergence);
  EXPECT_EQ(d->detail.value, s.error_norm());
  EXPECT_FALSE(DivergenceGuard(100).on_sample(s));
  NonFiniteGuard g;
  EXPECT_FALSE(g.on_sample(s));
  EXPECT_FALSE(g.on_control(s));
  s.continuous()[0] = std::numeric_limits<double>::quiet_NaN();
  const auto n = g.on_sample(s);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->termination, Termination::NonFinite);
  EXPECT_EQ(n->status, "non-finite state at t = 0.003 s");
}

TEST(Observers, MetricsIntegrateAndTrackPeaks) {
  Fixture f;
  RunSummary r;
  InputMetrics inputs;  // fed by m at every control sample
  RunMetrics m(r, 3, 1e-3, 0.0, &inputs);
  double integral = 0.0, peak = 0.0, v_peak = 0.0, omega_sq = 0.0, v_sq = 0.0;
  LoopState s = f.loop.make_state(f.setup.q0);
  for (long k = 0; k <= 20; ++k) {
    f.loop.sample(s);
    m.on_sample(s);
    f.loop.control(s);
    m.on_control(s);
    if (k > 0) integral += 1e-3 * s.error_norm();
    peak = std::max(peak, std::abs(s.input().omega0));
    v_peak = std::max(v_peak, std::abs(s.input().v0));
    omega_sq += s.input().omega0 * s.input().omega0;
    v_sq += s.input().v0 * s.input().v0;
    f.loop.hold(s);
  }
  EXPECT_EQ(r.e_norm_integral, integral);
  EXPECT_EQ(r.max_abs_omega0, peak);
  EXPECT_TRUE(r.e_norm_tail_max.has_value());
  m.finish(0.5);
  EXPECT_FALSE(r.settle_time_1e2.has_value()) << "‖ē‖ ≥ 1e-2 at the end: not settled";
  inputs.finish(r);  // the peaks are RunMetrics'; the RMS over the 21 control samples
  EXPECT_EQ(r.omega0_peak, peak);
  EXPECT_EQ(r.v0_peak, v_peak);
  EXPECT_GT(v_peak, 0.0);
  EXPECT_EQ(r.omega0_rms, std::sqrt(omega_sq / 21.0));
  EXPECT_EQ(r.v0_rms, std::sqrt(v_sq / 21.0));
  EXPECT_EQ(r.saturated_fraction, 0.0);  // no actuator
}

TEST(Observers, WallClockLimitEndsTheRunWithTimeLimit) {
  const Config c = load_config(kSim2, {"simulation.wall_time_limit=1e-9"}, {});
  EXPECT_EQ(c.simulation.wall_time_limit, 1e-9);
  const RunSummary s = simulate(instantiate(c).loop());
  EXPECT_EQ(s.termination, Termination::TimeLimit);
  EXPECT_EQ(s.status.rfind("time limit: wall-clock time ", 0), 0u) << s.status;
  EXPECT_NE(s.status.find("> limit 1e-09 s at t = 1 s"), std::string::npos) << s.status;
  EXPECT_EQ(s.t_end, 1.0);  // checked every 1000 samples
  EXPECT_EQ(s.steps, 1000);
  const RunSummary unlimited = simulate(instantiate(load_config(kSim2, {"horizon=1.5"}, {})).loop());
  EXPECT_TRUE(unlimited.ok());
}

TEST(Observers, WallClockLimitKeyIsValidatedAndResolved) {
  EXPECT_THROW(load_config(kSim2, {"simulation.wall_time_limit=-1"}, {}), InputError);
  const Config c = load_config(kSim2, {"simulation.wall_time_limit=30"}, {});
  EXPECT_NE(to_yaml(c).find("wall_time_limit: 30"), std::string::npos);
}

TEST(Observers, EveryCascadeStepIsTimed) {
  Fixture f;
  StepTimes times(10);
  LoopState s = f.at(0);
  EXPECT_GT(s.step_ticks(), 0u);  // the loop timed the step
  for (int k = 0; k < 5; ++k) times.on_control(s);
  EXPECT_EQ(times.count(), 5u);
  const ComputeTime c = times.result();
  EXPECT_GT(c.median_s, 0.0);
  EXPECT_EQ(c.max_s, c.median_s);  // five equal steps
  EXPECT_DOUBLE_EQ(c.total_s, 5 * c.median_s);
  // simulate() reports them: one per controlled sample (the last sample is controlled, not held).
  const RunSummary r = simulate(f.setup.loop());
  ASSERT_TRUE(r.controller_step_median_s && r.controller_step_max_s);
  EXPECT_GT(*r.controller_step_median_s, 0.0);
  EXPECT_LT(*r.controller_step_median_s, 1e-3);  // a cascade step is microseconds
  EXPECT_GE(*r.controller_step_max_s, *r.controller_step_median_s);
}

TEST(Observers, ComputeTimeIsTheUpperMedianAndTheMaximum) {
  const ComputeTime c = ComputeTime::of({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(c.median_s, 3.0);
  EXPECT_EQ(c.max_s, 4.0);
  EXPECT_EQ(c.total_s, 10.0);
  EXPECT_EQ(ComputeTime::of({}).max_s, 0.0);
}

// StepTimes counts the short steps per tick value and lists the long ones: its median and maximum
// are ComputeTime::of's over every step's seconds to the bit, wherever the median falls.
TEST(Observers, StepTimesSummariseAsComputeTimeOfEverySecond) {
  const double per_tick = 3.7e-10;  // an irregular rate: the products round
  std::uint64_t x = 88172645463325252ull;  // xorshift: short steps, a few long, odd and even counts
  const auto next = [&] { return x ^= x << 13, x ^= x >> 7, x ^= x << 17; };
  for (const double long_share : {0.0, 0.2, 0.7, 1.0})
    for (const int n : {1, 2, 999, 1000}) {
      StepTimes times(n);
      std::vector<double> seconds;
      std::uint64_t sum = 0;
      for (int i = 0; i < n; ++i) {
        const bool is_long = static_cast<double>(next() % 1000) < 1000.0 * long_share;
        const std::uint64_t ticks = is_long ? StepTimes::kBins + next() % 100000 : next() % StepTimes::kBins;
        times.add(ticks);
        sum += ticks;
        seconds.push_back(static_cast<double>(ticks) * per_tick);
      }
      const ComputeTime want = ComputeTime::of(seconds), got = times.result(per_tick);
      EXPECT_EQ(got.median_s, want.median_s) << n << " steps, " << long_share << " long";
      EXPECT_EQ(got.max_s, want.max_s) << n << " steps, " << long_share << " long";
      EXPECT_EQ(got.total_s, static_cast<double>(sum) * per_tick);  // Σ ticks × s per tick: the
      EXPECT_NEAR(got.total_s, want.total_s, 1e-12 * want.total_s);  // sum of the seconds but rounded once
      EXPECT_EQ(times.count(), static_cast<std::size_t>(n));
    }
  StepTimes none(0);  // no counts: every step is listed
  none.add(5);
  none.add(3);
  EXPECT_EQ(none.result(1.0).median_s, 5.0);
  EXPECT_EQ(none.result(1.0).max_s, 5.0);
}
