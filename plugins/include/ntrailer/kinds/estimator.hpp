// Plugin kind "estimator" (the β̇ estimator, core/include/ntrailer/estimator.hpp), interface
// "ntrailer.estimator/2". An estimator author writes one class deriving from
// EstimatorPlugin<E> with kName/kVersion/kDescription/kCitation, parameters(), a constructor from
// ParameterValues, state_size()/reset()/estimate() (returning EstimatorOutput{value, exact}),
// optionally signal_names(), and ends the file with NTRAILER_ESTIMATOR(E). Version 2: EstimatorOutput
// and signals.
#pragma once

#include <string>

#include "ntrailer/error.hpp"
#include "ntrailer/estimator.hpp"
#include "ntrailer/lane_estimator.hpp"
#include "ntrailer/plugin_sdk.hpp"

namespace ntrailer {

template <>
struct PluginKindTraits<BetaDotEstimator> {
  static constexpr const char* kKind = "estimator";
  /// Bump the number when BetaDotEstimator's virtual functions change.
  static constexpr const char* kInterface = "ntrailer.estimator/2";
  static InterfaceLayout layout() { return {sizeof(EstimatorInput)}; }
  static void check(const BetaDotEstimator& e, const std::string& name) {
    if (e.state_size() < 0)
      throw PluginError("estimator '" + name + "' declares state_size " + std::to_string(e.state_size()) +
                        ": sizes must be >= 0");
  }
};

template <class Derived>
class EstimatorPlugin : public BetaDotEstimator {};

/// EstimatorPlugin with the lane step (lane_estimator.hpp) from the plugin's start<T>/step<T>.
template <class Derived>
class LaneEstimatorPlugin : public EstimatorPlugin<Derived>, public LaneEstimator {
 public:
  void reset_lanes(std::span<Lane4> state, const Lane4& beta_d0) const final {
    static_cast<const Derived&>(*this).start(state, beta_d0);
  }
  void estimate_lanes(std::span<Lane4> state, const Lane4& beta_d, double h, Lane4& out) const final {
    out = static_cast<const Derived&>(*this).step(state, beta_d, h);
  }
};

}  // namespace ntrailer

#define NTRAILER_ESTIMATOR(Class) NTRAILER_PLUGIN(::ntrailer::BetaDotEstimator, Class)
