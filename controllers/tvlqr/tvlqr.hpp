// Time-varying LQR along the feasible full reference (docs/baselines.md, "TV-LQR").
// Every gain period the full model is linearised along (q_t, u_t) over H stages of length Δ
// (RK4 sensitivities of the sampled model, common/discretization.hpp), the Riccati recursion is
// run backward from P_H = p_H·Q, and its first gain K_0 is kept; every sample the feedback
//   u_0 = u_t(τ + h/2) − K_0 (q − q_t(τ))
// is applied and held for the sample period h (the feed-forward at mid-sample: the held input's
// mean matches u_t to O(h²), which removes the O(h) residual a zero-order hold of u_t(τ) leaves) (β − β_t, θ_N − θ_tN, x_N − x_tN, y_N − y_tN: angles are not wrapped — θ is continuous).
// The object is immutable; everything a run changes lives in TvlqrController::State.
#pragma once

#include "ntrailer/baselines/reference_lq.hpp"

namespace ntrailer::baselines {

struct TvlqrParameters {
  TrackingWeights weights;
  int stages = 100;           // H
  double stage_dt = 0.1;      // Δ [s] (HΔ = 10 s of preview)
  int substeps = 1;           // RK4 steps per stage in the linearisation
  double terminal = 1.0;      // P_H = terminal · Q
  double sample_period = 1e-3;  // h: the period the output is held for [s]
  double gain_period = 0.1;   // how often K_0 is recomputed [s] (the receding horizon's shift)
};

class TvlqrController {
 public:
  /// `model`: the model linearised along q_t (the standard N-trailer, or the off-axle chain when it
  /// has hitch offsets; the reference handed to step must then be that model's, FullReference(…, offsets)).
  TvlqrController(FullModel model, TvlqrParameters p);

  struct State {
    double next_gain_time = 0.0;
    Matrix K;                  // the current K_0
    long gain_updates = 0;     // Riccati recursions run so far
    StageCache stages;       // the horizon's linearisation, reused when the next gain time lies on its grid
  };
  State make_state() const { return {}; }
  void reset(State& s) const { s = State{}; }

  /// The tractor inputs at time t for the measured q (N+3 entries).
  Input step(State& s, double t, const Vector& q, const FullReference& ref) const;

  const TvlqrParameters& parameters() const { return p_; }
  const FullModel& model() const { return model_; }

 private:
  FullModel model_;
  TvlqrParameters p_;
  ReferenceLq lq_;
};

}  // namespace ntrailer::baselines
