// The paper's simulations (Section 4) from the configs under configs/paper/, as a user runs them.
#include <gtest/gtest.h>

#include <cmath>

#include "config.hpp"
#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/loop_observers.hpp"

using namespace ntrailer;

namespace {
RunSummary run(const std::string& name, const std::vector<std::string>& sets = {}) {
  const Config c = load_config(std::string(NTRAILER_SOURCE_DIR) + "/configs/paper/" + name + ".yaml", sets, {});
  const RunSetup s = instantiate(c);
  return simulate(s.loop());
}
}  // namespace

TEST(Paper, Sim2ConvergesAsymptoticallyToTheSteadyStateOfSection4) {
  const RunSummary s = run("sim2");
  ASSERT_EQ(s.status, "ok");
  EXPECT_DOUBLE_EQ(s.t_end, 60.0);
  EXPECT_LT(s.e_norm_final, 1e-8);
  // |β_is| = π/2 − arctan(r_i/L_i), r_i² = r_t² + L_N² + … + L_{i+1}², r_t = 4/3 m, β_is < 0.
  double r2 = std::pow(0.2 / 0.15, 2);
  for (int i = 3; i >= 1; --i) {
    EXPECT_NEAR(s.beta_final[i - 1], -(M_PI / 2 - std::atan(std::sqrt(r2) / 0.25)), 1e-6) << "beta_" << i;
    r2 += 0.25 * 0.25;
  }
  EXPECT_LT(s.e_beta_norm_final, 1e-6);
  EXPECT_GT(s.max_abs_beta, 1.5);   // the demanding transient (≈ 2.04 rad) ...
  EXPECT_LT(s.max_abs_beta, 2.8);   // ... passes the default jack-knife limit
}

TEST(Paper, Sim1ConvergesPracticallyButNotAsymptotically) {
  const RunSummary s = run("sim1");
  ASSERT_EQ(s.status, "ok");
  ASSERT_TRUE(s.e_norm_tail_max);
  EXPECT_LT(*s.e_norm_tail_max, 1e-4);
  EXPECT_GT(*s.e_norm_tail_max, 1e-7);
  EXPECT_LT(s.e_beta_norm_final, 1e-2);
}

TEST(Paper, Fig6LeftSimplifiedImplementationHasALargerEnvelope) {
  const RunSummary full = run("sim1"), simplified = run("sim1-simplified");
  ASSERT_EQ(simplified.status, "ok");
  ASSERT_TRUE(full.e_norm_tail_max && simplified.e_norm_tail_max);
  EXPECT_GT(*simplified.e_norm_tail_max, 10.0 * *full.e_norm_tail_max);
  EXPECT_LT(*simplified.e_norm_tail_max, 1e-2);  // still stable (practical convergence)
}

TEST(Paper, ARunOneTurnOffConvergesInTheWrappedErrorAndCountsTheTurn) {
  // Sim2 started at θ_N(0) = π + 2π: the vehicle tracks the circle at θ_t + 2π, so the unwrapped
  // ‖ē‖ stays at 2π with status ok; the wrapped error converges and e_θ holds −1 whole turn.
  const RunSummary off = run("sim2", {"plant.initial.theta=3*pi"}), on = run("sim2");
  ASSERT_TRUE(off.ok());
  ASSERT_TRUE(off.e_norm_tail_max && off.e_norm_wrapped_tail_max && off.e_theta_turns_final);
  EXPECT_NEAR(*off.e_norm_tail_max, 2 * M_PI, 1e-6);
  EXPECT_LT(*off.e_norm_wrapped_tail_max, 1e-8);
  EXPECT_LT(off.e_norm_wrapped_final, 1e-8);
  EXPECT_EQ(*off.e_theta_turns_final, -1);
  // On the reference's branch the wrapped and the unwrapped error are the same numbers.
  ASSERT_TRUE(on.e_theta_turns_final && on.e_norm_wrapped_tail_max);
  EXPECT_EQ(*on.e_theta_turns_final, 0);
  EXPECT_EQ(on.e_norm_wrapped_final, on.e_norm_final);
  EXPECT_EQ(*on.e_norm_wrapped_tail_max, *on.e_norm_tail_max);
}

TEST(Paper, HeadingTurnsCountWholeTurnsOfTheHeadingError) {
  EXPECT_EQ(*heading_turns(0.0), 0);
  EXPECT_EQ(*heading_turns(M_PI), 0);            // wrap is onto (−π, π]
  EXPECT_EQ(*heading_turns(-M_PI), -1);
  EXPECT_EQ(*heading_turns(2 * M_PI + 0.1), 1);
  EXPECT_EQ(*heading_turns(-4 * M_PI - 0.1), -2);
  EXPECT_EQ(*heading_turns(40 * M_PI + 0.1), 20);
  EXPECT_FALSE(heading_turns(NAN));
  EXPECT_NEAR(wrapped_error_norm({2 * M_PI + 0.3, 0.4, 0.0}), 0.5, 1e-14);
}

TEST(Paper, AdaptiveIntegratorAgreesWithFixedStep) {
  const RunSummary a = run("sim2", {"horizon=20"}), b = run("sim2", {"horizon=20", "simulation.integrator=dopri5"});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NEAR(a.e_norm_final, b.e_norm_final, 1e-3 * a.e_norm_final + 1e-10);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.beta_final[i], b.beta_final[i], 1e-8);
}

TEST(Paper, JackKnifeEndsTheRunWithAStatedReason) {
  // Without folding avoidance and with a tight limit the Sim2 transient is refused.
  const RunSummary s = run("sim2", {"simulation.jackknife_limit=1.0"});
  EXPECT_EQ(s.status.rfind("jack-knife: |beta_", 0), 0u) << s.status;
  EXPECT_LT(s.t_end, 60.0);
  EXPECT_FALSE(s.e_norm_tail_max);
}

TEST(Paper, RunsAreBitReproducibleAndIndependentAcrossThreads) {
  const Config c = load_config(std::string(NTRAILER_SOURCE_DIR) + "/configs/paper/sim1.yaml", {"horizon=5"}, {});
  const RunSetup s = instantiate(c);
  RunSummary a, b;
  std::thread ta([&] { a = simulate(s.loop()); }), tb([&] { b = simulate(s.loop()); });
  ta.join();
  tb.join();
  const RunSummary c1 = simulate(s.loop());
  EXPECT_EQ(a.e_norm_final, c1.e_norm_final);
  EXPECT_EQ(b.e_norm_final, c1.e_norm_final);
  EXPECT_EQ(a.beta_final, c1.beta_final);
}
