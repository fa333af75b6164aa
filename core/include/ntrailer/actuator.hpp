// The tractor's actuators between the controller and the plant (plant.actuator, docs/scenarios.md).
// The controller commands u_c,k = (ω_c, v_c) at t_k; the plant receives the applied u_0,k, held on
// [t_k, t_{k+1}) like every input of the sampled loop. Per input, in this order:
//   lag        a = u_{0,k−1} + (1 − e^{−h/T}) (u_c,k − u_{0,k−1}): T u̇ + u = u_c discretised exactly for
//              the held u_c,k (its value at t_{k+1}), skipped for T = 0;
//   rate       |a − u_{0,k−1}| ≤ r h (clipped to u_{0,k−1} ± r h);
//   magnitude  |a| ≤ u_max (clipped to ±u_max).
// At the first sample there is no u_{0,−1}: the vehicle moves as commanded (only the magnitude bound
// applies). A bound that is not hit leaves the value untouched (no arithmetic on it), so bounds far
// away give bit-identical runs.
#pragma once

#include <limits>

#include "ntrailer/controller.hpp"

namespace ntrailer {

struct ActuatorLimits {
  static constexpr double none = std::numeric_limits<double>::infinity();
  double omega_max = none, v_max = none;            // |ω_0| [rad/s], |v_0| [m/s]
  double omega_rate_max = none, v_rate_max = none;  // |ω̇_0| [rad/s²], |v̇_0| [m/s²]
  double time_constant = 0.0;                       // T of the first-order lag [s]; 0 = none
};

/// The applied input and whether a bound (magnitude or rate) cut the lagged command.
struct ActuatorOutput {
  ControlOutput applied;
  bool saturated = false;
};

class Actuator {
 public:
  /// `h`: the sample period. Throws std::invalid_argument for a bound ≤ 0 or NaN, or T < 0.
  Actuator(const ActuatorLimits& limits, double h);
  /// `previous`: the input applied at t_{k−1}, none at the first sample.
  ActuatorOutput apply(const ControlOutput& commanded, const ControlOutput* previous) const;
  const ActuatorLimits& limits() const { return l_; }

 private:
  struct Channel {
    double max, rate_step, lag;  // u_max, r h, 1 − e^{−h/T} (0: no lag)
  };
  static double through(const Channel& c, double commanded, const double* previous, bool& saturated);
  ActuatorLimits l_;
  Channel omega_, v_;
};

}  // namespace ntrailer
