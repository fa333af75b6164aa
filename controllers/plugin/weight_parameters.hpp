// The tracking-cost weights as plugin parameters, shared by tvlqr and nmpc (TrackingWeights).
#pragma once

#include <vector>

#include "ntrailer/baselines/riccati.hpp"
#include "ntrailer/parameters.hpp"

namespace ntrailer::baselines {

inline std::vector<ParameterSpec> weight_parameters() {
  const TrackingWeights d;
  return {ParameterSpec::real("q_beta", d.beta, "weight of (β_i − β_ti)² in Q").positive(),
          ParameterSpec::real("q_theta", d.theta, "weight of (θ_N − θ_tN)² in Q").positive(),
          ParameterSpec::real("q_position", d.position, "weight of (x_N − x_tN)² and (y_N − y_tN)² in Q").positive(),
          ParameterSpec::real("r_omega", d.omega0, "weight of (ω_0 − ω_t0)² in R").positive(),
          ParameterSpec::real("r_v", d.v0, "weight of (v_0 − v_t0)² in R").positive()};
}

inline TrackingWeights read_weights(const ParameterValues& p) {
  return {p.real("q_beta"), p.real("q_theta"), p.real("q_position"), p.real("r_omega"), p.real("r_v")};
}

}  // namespace ntrailer::baselines
