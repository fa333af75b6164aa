// The tractor's actuator (plant.actuator): each stage of Actuator::apply alone, and in the loop.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "config.hpp"
#include "ntrailer/actuator.hpp"
#include "ntrailer/simulator.hpp"

using namespace ntrailer;

TEST(Actuator, MagnitudeBoundClipsAndFlags) {
  const Actuator a(ActuatorLimits{2.0, 0.5}, 1e-3);
  const ActuatorOutput o = a.apply({-3.0, 0.4}, nullptr);
  EXPECT_EQ(o.applied.omega0, -2.0);
  EXPECT_EQ(o.applied.v0, 0.4);
  EXPECT_TRUE(o.saturated);
  EXPECT_FALSE(a.apply({1.5, -0.5}, nullptr).saturated);  // on the bound is not beyond it
}

TEST(Actuator, RateBoundLimitsTheStepFromThePreviousInput) {
  ActuatorLimits l;
  l.omega_rate_max = 10.0;  // 0.01 rad/s per sample of 1 ms
  const Actuator a(l, 1e-3);
  const ControlOutput previous{1.0, 0.3};
  const ActuatorOutput o = a.apply({2.0, 7.0}, &previous);
  EXPECT_DOUBLE_EQ(o.applied.omega0, 1.01);
  EXPECT_EQ(o.applied.v0, 7.0);  // no bound on v_0
  EXPECT_TRUE(o.saturated);
  EXPECT_EQ(a.apply({2.0, 7.0}, nullptr).applied.omega0, 2.0);  // the first sample: as commanded
}

TEST(Actuator, LagIsTheExactZeroOrderHoldStepOfTheFirstOrderSystem) {
  ActuatorLimits l;
  l.time_constant = 0.05;
  const double h = 0.01;
  const Actuator a(l, h);
  const ControlOutput previous{0.0, 1.0};
  const ActuatorOutput o = a.apply({1.0, 1.0}, &previous);
  EXPECT_NEAR(o.applied.omega0, 1.0 - std::exp(-h / 0.05), 1e-15);
  EXPECT_EQ(o.applied.v0, 1.0);
  EXPECT_FALSE(o.saturated);  // a lag is not a saturation
}

TEST(Actuator, BoundsFarAwayLeaveTheCommandBitIdentical) {
  const Actuator a(ActuatorLimits{1e300, 1e300, 1e300, 1e300, 0.0}, 1e-3);
  const ControlOutput previous{0.1234567890123, -0.3};
  const ControlOutput c{0.1 + 0.2, -7.77e-3};
  const ActuatorOutput o = a.apply(c, &previous);
  EXPECT_EQ(o.applied.omega0, c.omega0);
  EXPECT_EQ(o.applied.v0, c.v0);
  EXPECT_FALSE(o.saturated);
}

TEST(Actuator, RefusesBoundsThatAreNotPositive) {
  EXPECT_THROW(Actuator(ActuatorLimits{0.0}, 1e-3), std::invalid_argument);
  EXPECT_THROW(Actuator(ActuatorLimits{1.0, std::nan("")}, 1e-3), std::invalid_argument);
  ActuatorLimits l;
  l.time_constant = -1.0;
  EXPECT_THROW(Actuator(l, 1e-3), std::invalid_argument);
}

TEST(Actuator, SimulateNeverAppliesBeyondTheBoundsAndCountsTheSaturation) {
  const Config c = load_config(std::string(NTRAILER_SOURCE_DIR) + "/configs/paper/sim2.yaml",
                               {"horizon=2", "plant.actuator={omega_max: 1.5, v_max: 0.5, omega_rate_max: 30}"}, {});
  const RunSetup setup = instantiate(c);
  double prev = std::nan("");
  bool rate_ok = true;
  const RunSummary r = simulate(setup.loop(), [&](const LogRecord& rec) {
    EXPECT_LE(std::abs(rec.omega0), 1.5);
    EXPECT_LE(std::abs(rec.v0), 0.5);
    ASSERT_TRUE(rec.commanded);
    if (!std::isnan(prev)) rate_ok = rate_ok && std::abs(rec.omega0 - prev) <= 30.0 * 0.01 * (1 + 1e-12);
    prev = rec.omega0;
  });
  EXPECT_TRUE(rate_ok);  // logged every 10 samples: at most 10 rate steps apart
  EXPECT_LE(r.omega0_peak, 1.5);
  EXPECT_GT(r.saturated_fraction, 0.0);
  EXPECT_LE(r.saturated_fraction, 1.0);
}
