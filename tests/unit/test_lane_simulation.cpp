// Runs in SIMD lanes (lane_simulation.hpp) against their scalar runs: a small random Monte Carlo of
// Sim1 (random starts, per-lane noise seeds, a lane that jack-knifes, a partial group), every field
// of summary.json compared; and what has no lane version is named.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "config.hpp"
#include "ntrailer/lane_simulation.hpp"
#include "ntrailer/plant_lanes.hpp"
#include "summary_schema.hpp"

using namespace ntrailer;

namespace {

Config sim1(const std::vector<std::string>& sets) {
  return load_config(std::string(NTRAILER_SOURCE_DIR) + "/configs/paper/sim1.yaml", sets, {});
}

/// Random starts around Sim1's (β, θ, x, y), the noise seed differing per run.
std::vector<std::vector<double>> random_starts(int n, std::mt19937_64& g) {
  std::uniform_real_distribution<double> beta(-0.4, 0.4), th(-0.5, 0.5), pos(-0.5, 0.5);
  std::vector<std::vector<double>> q0;
  for (int k = 0; k < n; ++k)
    q0.push_back({beta(g), beta(g), beta(g), std::numbers::pi / 2 + th(g), pos(g), pos(g)});
  return q0;
}

/// The largest difference of the numeric fields (timing fields excluded), relative to
/// max(|scalar|, 0.01): fields below 0.01 (converged error norms, differences of nearly equal
/// angles such as e_beta_norm_final) are compared absolutely, to 1e-11 at the 1e-9 bar. Everything
/// else (strings, integers, presence, the detail object) must agree exactly when `exact_rest`.
double compare(const nlohmann::ordered_json& lane, const nlohmann::ordered_json& scalar, bool exact_rest,
               std::string& worst_field) {
  double worst = 0.0;
  const auto diff = [&](const std::string& key, double a, double b) {
    const double d = std::abs(a - b) / std::max(std::abs(b), 0.01);
    if (d > worst) worst = d, worst_field = key;
  };
  for (const auto& [key, b] : scalar.items()) {
    if (key == "wall_s" || key.rfind("controller_step_", 0) == 0) continue;
    EXPECT_TRUE(lane.contains(key)) << key;
    if (!lane.contains(key)) continue;
    const auto& a = lane[key];
    if (b.is_array()) {
      EXPECT_EQ(a.size(), b.size()) << key;
      for (std::size_t i = 0; i < b.size() && i < a.size(); ++i) diff(key, a[i].get<double>(), b[i].get<double>());
    } else if (b.is_number_float()) {
      EXPECT_TRUE(a.is_number()) << key;
      if (a.is_number()) diff(key, a.get<double>(), b.get<double>());
    } else if (exact_rest) {
      EXPECT_EQ(a, b) << key;  // status, termination, steps, turns, completed, null optionals
    }
  }
  return worst;
}

/// Lanes vs scalar for the runs of `q0` (with `noise`, the seed k + 1 for run k), in groups of
/// kLaneWidth. Runs that reach the horizon agree to 1e-9 (compare()); a run that ends early (here:
/// jack-knifes, the loop amplifying every rounding near the fold) ends the same way at the same
/// sample and joint. Returns the worst difference over the runs that reach the horizon and over
/// those that end early.
std::pair<double, double> lanes_vs_scalar(const Config& c, const std::vector<std::vector<double>>& q0,
                                          MeasurementNoise noise) {
  const RunSetup setup = instantiate(c);
  std::vector<ClosedLoop> loops;
  for (std::size_t k = 0; k < q0.size(); ++k) {
    ClosedLoop loop = setup.loop();
    loop.q0 = q0[k];
    loop.noise = noise;
    loop.noise.seed = k + 1;
    loops.push_back(loop);
  }
  double ok = 0.0, ended = 0.0;
  for (std::size_t first = 0; first < loops.size(); first += kLaneWidth) {
    const std::size_t n = std::min<std::size_t>(kLaneWidth, loops.size() - first);
    const std::vector<RunSummary> lane = simulate_lanes(std::span(loops).subspan(first, n));
    EXPECT_EQ(lane.size(), n);
    for (std::size_t l = 0; l < n && l < lane.size(); ++l) {
      const RunSummary scalar = simulate(loops[first + l]);
      const std::size_t run = first + l;
      EXPECT_EQ(to_string(lane[l].termination), to_string(scalar.termination)) << "run " << run;
      EXPECT_EQ(lane[l].steps, scalar.steps) << "run " << run;
      EXPECT_EQ(lane[l].detail.joint, scalar.detail.joint) << "run " << run;
      std::string field;
      const double d = compare(summary_object(lane[l], c.name), summary_object(scalar, c.name), scalar.ok(), field);
      if (!scalar.ok()) {
        ended = std::max(ended, d);
        continue;
      }
      ok = std::max(ok, d);
      EXPECT_LT(d, 1e-9) << "run " << run << ", " << field;
    }
  }
  return {ok, ended};
}

}  // namespace

TEST(LaneSimulation, RandomSim1StartsMatchTheirScalarRuns) {
  if (!lanes::available()) GTEST_SKIP() << "no AVX2 lane kernels on this build or CPU";
  std::mt19937_64 g(2026);
  std::vector<std::vector<double>> q0 = random_starts(6, g);  // 4 + a partial group of 2
  q0[5] = {2.0, -2.0, 2.0, std::numbers::pi / 2, 0.0, 0.0};  // folded: jack-knifes early, the others go on
  const auto [ok, ended] = lanes_vs_scalar(sim1({"horizon=20"}), q0, {});
  std::printf("lanes vs scalar, Sim1, 20 s: worst difference %.3g (reached the horizon), %.3g (jack-knifed)\n", ok, ended);
}

TEST(LaneSimulation, NoisyRunsKeepTheirOwnSeeds) {
  if (!lanes::available()) GTEST_SKIP() << "no AVX2 lane kernels on this build or CPU";
  std::mt19937_64 g(7);
  MeasurementNoise noise;
  noise.var_beta = noise.var_theta = 1e-6;
  noise.var_x = noise.var_y = 1e-6;
  const auto [ok, ended] = lanes_vs_scalar(sim1({"horizon=5"}), random_starts(4, g), noise);
  std::printf("lanes vs scalar, noisy Sim1, 5 s: worst difference %.3g (reached the horizon), %.3g (ended early)\n", ok, ended);
}

TEST(LaneSimulation, WhatHasNoLaneVersionIsNamed) {
  const auto obstacle = [](const std::vector<std::string>& sets) {
    const Config c = sim1(sets);
    const RunSetup setup = instantiate(c);
    return lane_obstacle(setup.loop());
  };
  if (!lanes::available()) {
    EXPECT_NE(obstacle({}).find("AVX2"), std::string::npos);
    return;
  }
  EXPECT_EQ(obstacle({}), "");
  EXPECT_NE(obstacle({"controller.tracker={plugin: kanayama}"}).find("tracker 'kanayama' has no lane version"),
            std::string::npos);
  EXPECT_NE(obstacle({"controller.estimators={plugin: zero}"}).find("estimator 'zero' of module 1"), std::string::npos);
  EXPECT_NE(obstacle({"simulation.integrator=dopri5"}).find("rk4"), std::string::npos);
  const Config c = sim1({"controller.tracker={plugin: kanayama}"});
  const RunSetup setup = instantiate(c);
  const ClosedLoop loop = setup.loop();
  EXPECT_THROW(simulate_lanes(std::span(&loop, 1)), std::invalid_argument);
}
