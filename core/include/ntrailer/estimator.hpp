// The β̇ estimator of one SCM module (Remark 1): from the samples of β_di it returns the
// feed-forward term β̇_di of eq. (11). Chosen per module. Sample-based estimators (filters,
// differentiators) keep their state outside the object; an estimator may instead ask the
// controller for the exact Lie derivative of β_di along the desired flow, and says in its result
// whether the value it returns is that exact derivative (not saturated, not filtered): the
// controller then propagates it exactly along the chain, otherwise it holds the value.
// An estimator may publish named signals (e.g. its value before saturation); they reach the run's
// time series as columns estimator<i>.<name> and cost nothing when nobody logs them.
#pragma once

#include <boost/config.hpp>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace ntrailer {

struct EstimatorInput {
  double beta_d = 0.0;  // β_di(t_k)
  double t = 0.0;       // t_k
  double h = 0.0;       // t_k − t_{k−1} (0 on the first sample after reset)
  /// The exact β̇_di along the desired flow, when needs_lie_derivative(); NaN otherwise.
  double lie_derivative = std::numeric_limits<double>::quiet_NaN();
  /// Where to write the values of signal_names() (index i = name i); empty when not logged.
  std::span<double> signals = {};
};

struct EstimatorOutput {
  double value = 0.0;  // β̇_di estimate
  bool exact = false;  // value is EstimatorInput::lie_derivative itself (not saturated, not filtered)
};

class BOOST_SYMBOL_VISIBLE BetaDotEstimator {
 public:
  virtual ~BetaDotEstimator();
  virtual int state_size() const { return 0; }
  /// Reset the state for a run whose first sample is β_d0 at t0.
  virtual void reset(std::span<double> state, double beta_d0, double t0) const;
  /// β̇_di estimate at this sample; updates the state.
  virtual EstimatorOutput estimate(std::span<double> state, const EstimatorInput& in) const = 0;
  virtual bool needs_lie_derivative() const { return false; }
  /// Names of the signals estimate() writes into EstimatorInput::signals when it is not empty.
  virtual std::vector<std::string> signal_names() const { return {}; }
};

}  // namespace ntrailer
