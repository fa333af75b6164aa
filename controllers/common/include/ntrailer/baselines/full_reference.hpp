// The feasible full reference (Section 2, A1) for a whole-vehicle controller: the configuration
//   q_t(τ) = [β_t1 … β_tN, θ_tN, x_tN, y_tN]
// and the tractor inputs u_t(τ) = (ω_t0, v_t0) that generate it, both by flatness from the
// last-trailer reference (core's feasible_configuration: β_ti = atan2(σ L_i ω_ti, σ v_ti), …).
// q_t and u_t satisfy q̇_t = f(q_t, u_t) exactly, so (q_t, u_t) is a trajectory of the model the
// controllers linearise along.
#pragma once

#include "ntrailer/baselines/full_model.hpp"
#include "ntrailer/reference.hpp"

namespace ntrailer::baselines {

struct ReferencePoint {
  Vector q;  // q_t(τ)
  Input u;   // (ω_t0, v_t0)
};

class FullReference {
 public:
  /// `lengths`: the controller's model lengths L_i. The reference must outlive this object.
  FullReference(const UnicycleReference& reference, std::vector<double> lengths);

  ReferencePoint at(double t) const;
  const UnicycleReference& last_trailer() const { return *ref_; }

 private:
  const UnicycleReference* ref_;
  std::vector<double> L_;
};

}  // namespace ntrailer::baselines
