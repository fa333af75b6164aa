// β_t at rest (resting_chain.hpp): after the end of a path the flatness chain is 0/0 (NaN for
// N ≥ 2); the run's β_t holds the last moving values instead, and no NaN reaches the log.
#include <gtest/gtest.h>

#include <cmath>

#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/path_reference.hpp"
#include "ntrailer/resting_chain.hpp"

using namespace ntrailer;

namespace {

/// An S path of the robot's scale, from its cruise speed to rest at its end.
PathReference s_path() {
  return PathReference({{{{0, 0}, {1, 0.3}, {2, -0.2}, {3.5, 0.4}, {4, 1.5}, {5, 2}}, false}}, {0.3, 0.2, 0.5});
}

}  // namespace

TEST(RestingChain, TheChainIsNaNAtRestForTwoOrMoreTrailers) {
  const PathReference r = s_path();
  const std::vector<double> L{0.25, 0.25, 0.25};
  const FeasibleConfiguration f = feasible_configuration(r, L, r.duration() + 1.0);
  EXPECT_EQ(f.beta[2], 0.0);  // atan2(0, 0)
  EXPECT_TRUE(std::isnan(f.beta[1]) && std::isnan(f.beta[0]));  // its derivative is 0/0
}

TEST(RestingChain, HoldsTheLastMovingValuesAtRest) {
  const PathReference r = s_path();
  const std::vector<double> L{0.25, 0.25, 0.25};
  RestingChain chain(r, L);
  const double T = r.duration();
  std::vector<double> last;
  for (double t = 0.0; t < T; t += 0.01) {  // moving: the chain itself
    last = chain.beta(t);
    ASSERT_EQ(last, feasible_configuration(r, L, t).beta) << "t = " << t;
  }
  for (double t : {T, T + 0.01, T + 5.0}) {  // at rest: held, finite
    const std::vector<double>& b = chain.beta(t);
    ASSERT_EQ(b.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(std::isfinite(b[i])) << "beta_t" << i + 1 << " at t = " << t;
      EXPECT_EQ(b[i], last[i]) << "beta_t" << i + 1 << " at t = " << t;
    }
  }
  // The held values (the last sample, < 10 ms before the stop) are near the limit: the chain 1 ms
  // before the stop is within 1e-5 of them (β_t1 moves 4e-6 over those last milliseconds).
  const std::vector<double> near = feasible_configuration(r, L, T - 1e-3).beta;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(last[i], near[i], 1e-5) << "beta_t" << i + 1;
}

TEST(RestingChain, BeforeAnyMotionNothingIsHeld) {
  const PathReference r({{{{0, 0}, {1, 0.3}, {2, 0.0}}, false}}, {0.3, 0.2, 0.5, 0.0});  // from rest
  RestingChain chain(r, {0.25, 0.25});
  EXPECT_TRUE(std::isnan(chain.beta(0.0)[0]));  // the chain's own value: no moving value yet
  EXPECT_TRUE(std::isfinite(chain.beta(0.5)[0]));
}

// A run whose log computes β_t on the output thread only passes its logged times to the chain: the
// held values at rest are bit for bit those of a chain asked at every one of those times.
TEST(RestingChain, PassedTimesHoldWhatAskedTimesHold) {
  const PathReference r = s_path();
  const std::vector<double> L{0.25, 0.25, 0.25};
  RestingChain asked(r, L), passed(r, L);
  const double T = r.duration();
  for (double t = 0.0; t < T + 0.5; t += 0.01) {
    asked.beta(t);
    passed.pass(t);
  }
  ASSERT_TRUE(std::isfinite(asked.beta(T + 1.0)[0]));
  EXPECT_EQ(passed.beta(T + 1.0), asked.beta(T + 1.0));
}
