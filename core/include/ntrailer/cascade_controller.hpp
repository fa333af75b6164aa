// The cascaded controller of Fig. 3: the LTPT block followed by SCM_N … SCM_1, run sampled-data.
// The object holds only what is fixed for a run (model, tracker, estimators); everything that
// changes lives in CascadeController::State, so one controller can drive many runs in parallel.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "ntrailer/estimator.hpp"
#include "ntrailer/reference.hpp"
#include "ntrailer/scm.hpp"
#include "ntrailer/tracker.hpp"

namespace ntrailer {

struct ControllerModel {
  std::vector<ScmParameters> modules;  // SCM_1 … SCM_N (index 0 = module 1)
  bool folding_avoidance = true;       // (23) instead of (7)
  double sigma = 1.0;                  // σ = sgn(v_tN)
};

class CascadeController {
 public:
  CascadeController(ControllerModel model, std::shared_ptr<const Tracker> tracker,
                    std::vector<std::shared_ptr<const BetaDotEstimator>> estimators);

  struct State {
    bool started = false;
    double t_prev = 0.0;
    std::vector<double> tracker_x, tracker_xdot;
    std::vector<Atan2cMemory> tracker_memory;
    std::vector<Atan2cMemory> chain_memory;      // one Atan2c per SCM_i
    std::vector<double> estimator_state;         // all modules, concatenated
    // Outputs of the last step (index i = segment i): ω_di, v_di for i = 0..N, β_di for i = 1..N.
    std::vector<double> omega_d, v_d, beta_d, beta_dot_d;
    // Workspace of the Lie derivative (jets along the desired flow), used only when an estimator asks.
    std::vector<Jet> jet_x, jet_xdot, jet_xm;
  };

  int trailers() const { return static_cast<int>(model_.modules.size()); }
  State make_state() const;
  /// Back to the state before the first sample (a new run).
  void reset(State& s) const;

  /// One controller sample at time t from the measured q = [β, θ_N, x_N, y_N]; the inputs
  /// u_0 = (ω_0, v_0) are s.omega_d[0], s.v_d[0]. `ref_jets` (Taylor series of the reference of
  /// order lie_order()) is required when lie_order() > 0.
  void step(State& s, double t, std::span<const double> q, const ReferenceSample<double>& ref,
            const ReferenceSample<Jet>* ref_jets = nullptr) const;

  const ControllerModel& model() const { return model_; }
  /// The Taylor order the Lie derivative needs (0 when no estimator asks for it).
  int lie_order() const { return lie_order_; }
  const Tracker& tracker() const { return *tracker_; }

 private:
  ControllerModel model_;
  std::shared_ptr<const Tracker> tracker_;
  std::vector<std::shared_ptr<const BetaDotEstimator>> estimators_;
  std::vector<int> estimator_offset_;
  int lie_order_ = 0;  // N − j_min + 1 for the lowest module j_min whose estimator needs it
  int lie_lowest_ = 0; // j_min

  struct TrackerFlow {
    Jet omega, v;  // ω_dN, v_dN along the desired flow
  };
  TrackerFlow tracker_flow(State& s, double t, std::span<const double> q, const ReferenceSample<Jet>& rj,
                           const TrackerOutput<double>& phi0) const;
};

}  // namespace ntrailer
