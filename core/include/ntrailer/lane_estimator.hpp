// A β̇ estimator stepped on kLaneWidth runs at once (SIMD lanes, issue 14): reset() and estimate()
// of estimator.hpp on every lane, the state lane-wise (entry j of lane l's state in state[j][l]).
// Only sample-based estimators qualify (the exact Lie derivative runs scalar); no signals. A plugin
// opts in by deriving from LaneEstimatorPlugin<E> (kinds/estimator.hpp) and writing its step once
// over the scalar: template <class T> void start(std::span<T>, const T& beta_d0) const and
// template <class T> T step(std::span<T>, const T& beta_d, double h) const.
#pragma once

#include <boost/config.hpp>
#include <span>

#include "ntrailer/lane_scalar.hpp"

namespace ntrailer {

class BOOST_SYMBOL_VISIBLE LaneEstimator {
 public:
  virtual ~LaneEstimator();
  /// reset() of every lane for a run whose first sample is β_d0 (lane l's in lane l).
  virtual void reset_lanes(std::span<Lane4> state, const Lane4& beta_d0) const = 0;
  /// estimate() of every lane at one sample; h = t_k − t_{k−1} is the same for all lanes.
  virtual void estimate_lanes(std::span<Lane4> state, const Lane4& beta_d, double h, Lane4& out) const = 0;
};

}  // namespace ntrailer
