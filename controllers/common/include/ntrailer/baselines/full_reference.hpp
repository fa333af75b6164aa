// The feasible full reference (Section 2, A1) for a whole-vehicle controller: the configuration
//   q_t(τ) = [β_t1 … β_tN, θ_tN, x_tN, y_tN]
// and the tractor inputs u_t(τ) = (ω_t0, v_t0) that generate it, both by flatness from the
// last-trailer reference (core's feasible_configuration: β_ti = atan2(σ L_i ω_ti, σ v_ti), …).
// q_t and u_t satisfy q̇_t = f(q_t, u_t) exactly, so (q_t, u_t) is a trajectory of the model the
// controllers linearise along.
// A reference of finite duration T (Reference::duration: a path driven to its end) comes to rest
// at T, where v_t = 0 leaves β̇_t at 0/0; beyond it the full reference stays at rest: the last
// configuration at which the flat map is finite (just before T) with u_t = 0.
// Near rest — a path's end, a cusp (a gear change: σ switches, each segment's β_t is its own
// geometry's) — the flat map's jets divide by v_t → 0 and lose every digit (1e5 rad/s of model
// residual 0.1 ms after reverse docking's cusp). For a reference that comes to rest
// (Reference::path_speed V > 0), where |v_tN| < 0.1 V the configuration is held from the window's
// edge τ_e (the vehicle moves ≤ 0.1 V · window there) and u_t is u_t(τ_e) scaled by v_tN(τ)/v_tN(τ_e)
// (a driftless chain's inputs scale with its speed); the posture q̄_t stays exact.
// With hitch offsets (the off-axle model) q_t is not flat in the last trailer's posture: β_t is
// then the off-axle chain integrated along the reference (off_axle_reference.hpp); the posture
// part q̄_t is the same.
#pragma once

#include <memory>

#include "ntrailer/baselines/full_model.hpp"
#include "ntrailer/baselines/off_axle_reference.hpp"
#include "ntrailer/reference.hpp"

namespace ntrailer::baselines {

struct ReferencePoint {
  Vector q;  // q_t(τ)
  Input u;   // (ω_t0, v_t0)
};

class FullReference {
 public:
  /// `lengths`: the controller's model lengths L_i. The reference must outlive this object.
  /// `offsets`: the model's hitch offsets b_i (empty or all 0: the standard flat map; else the
  /// off-axle chain's β_t over [0, span], see OffAxleChainReference).
  FullReference(const Reference& reference, std::vector<double> lengths, std::vector<double> offsets = {},
                double span = 0.0);
  /// The same reference valid over [0, horizon] (Reference::extended), owned: a controller that
  /// previews beyond a run's horizon queries its own copy, the run's reference stays as it is.
  static FullReference extended(const Reference& reference, std::vector<double> lengths, double horizon,
                                std::vector<double> offsets = {});

  ReferencePoint at(double t) const;
  const Reference& last_trailer() const { return *ref_; }
  /// When the reference is at rest (∞ for one defined for all τ).
  double rest_time() const { return rest_time_; }
  /// The off-axle chain's β_t (its gear segments, jumps), null for the standard flat map.
  const OffAxleChainReference* chain() const { return chain_.get(); }

 private:
  ReferencePoint flat(double t) const;
  bool held_near_rest() const { return V_ > 0.0 && !chain_; }
  double speed(double t) const;  // v_tN
  /// The time where |v_tN| first reaches 0.1 V from t, searching later (+1) or earlier (−1); NaN if none.
  double rest_edge(double t, int direction) const;
  ReferencePoint near_rest(double t, int direction) const;
  ReferencePoint continued(double t, double te) const;  // from the edge τ_e to t
  double travelled(double a, double b) const;  // ∫_a^b v_tN dτ
  static constexpr double kNearRest = 0.1;

  std::shared_ptr<const Reference> own_;
  const Reference* ref_;
  std::vector<double> L_;
  std::shared_ptr<const OffAxleChainReference> chain_;  // null: the standard flat map
  double V_;  // Reference::path_speed (0: never at rest)
  double rest_time_;
  ReferencePoint rest_;
};

}  // namespace ntrailer::baselines
