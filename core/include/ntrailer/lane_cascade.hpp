// The cascade of Fig. 3 (cascade_controller.hpp) on kLaneWidth runs at once, in the lanes of Lane4:
// the LTPT (the tracker's lane law), then SCM_N … SCM_1 with scm.hpp's laws on Lane4, each module's
// β̇ from its estimator's lane step. The same operations in the same order as
// CascadeController::step for each lane; sin/cos/atan2 are libmvec's (within a few ulp of libm's),
// so a lane follows its scalar run to rounding, not bit for bit. Runs in lanes share the model,
// the tracker and the estimators (their parameters) and the sample clock; each lane has its own
// configuration, Atan2c branches and estimator states.
// What has no lane version: a tracker or estimator plugin that does not provide one, a tracker with
// continuous states, the exact β̇ (Lie derivative on jets) — obstacle() names it.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "ntrailer/lane_estimator.hpp"
#include "ntrailer/lane_tracker.hpp"
// after the lane scalar (lane_scalar.hpp: the overloads scm.hpp's templates look up)
#include "ntrailer/cascade_controller.hpp"

namespace ntrailer {

class LaneCascade {
 public:
  /// What one group of lanes keeps between samples (the lanes' ControllerState).
  struct State {
    long samples = 0;                       // k: samples taken
    std::vector<Atan2cLanes> tracker_memory;
    std::vector<Atan2cLanes> chain_memory;  // one Atan2c per SCM_i
    std::vector<Lane4> omega_d, v_d;        // ω_di, v_di, i = 0..N (the last sample's)
    std::vector<Lane4> estimator;           // every module's estimator state, module 1 first
  };

  /// Why `c` cannot run in lanes ("" when it can).
  static std::string obstacle(const CascadeController& c);
  /// Throws std::invalid_argument with obstacle(c) when it is not empty.
  explicit LaneCascade(const CascadeController& c);

  State make_state() const;
  /// One sample at t_k = k h of every lane: q lane-interleaved (entry j of lane l at q[j·kLaneWidth
  /// + l], the measured [β, θ_N, x_N, y_N]), `ref` the reference sample at t_k of every lane.
  /// Returns u_0 = (ω_0, v_0) of every lane.
  void step(State& s, double t, std::span<const double> q, const ReferenceSample<double>& ref, Lane4& omega0,
            Lane4& v0) const;

 private:
  const CascadeController& c_;
  const LaneTracker* tracker_;
  std::vector<const LaneEstimator*> estimators_;  // module 1 … N
  std::vector<int> offset_;                        // module i's estimator state from offset_[i − 1]; last = size
};

}  // namespace ntrailer
