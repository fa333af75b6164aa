// The closed loop run to its horizon: the cascade controller sampled at period h with zero-order
// hold, the plant integrated between samples with Boost.Odeint (RK4 with substeps, or adaptive
// Dormand–Prince) — the SampledLoop — with the observers of a run: metrics, early ends (jack-knife,
// divergence, non-finite values, a plugin's exception, the wall-clock limit) and the log.
#pragma once

#include <chrono>
#include <optional>
#include <span>
#include <vector>

#include "ntrailer/cascade_controller.hpp"
#include "ntrailer/footprint.hpp"
#include "ntrailer/loop_observers.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/reference.hpp"
#include "ntrailer/resting_chain.hpp"
#include "ntrailer/run_notices.hpp"
#include "ntrailer/run_summary.hpp"
#include "ntrailer/sampled_loop.hpp"
#include "ntrailer/scenario_metrics.hpp"
#include "ntrailer/swept_path.hpp"
#include "ntrailer/termination.hpp"

namespace ntrailer {

struct SimulationOptions {
  double horizon = 60.0;
  /// Controller period h: must be the controller's own (Controller::sample_period()); kept here
  /// for the config layer and the linearisation's checks.
  double sample_period = 1e-3;
  int substeps = 4;              // RK4 steps per sample (dopri5: initial step h/substeps)
  Integrator integrator = Integrator::Rk4;
  double abs_tol = 1e-10, rel_tol = 1e-10;  // dopri5 only
  double jackknife_limit = 2.8;  // |β_i| beyond this ends the run [rad]
  double divergence_limit = 100.0;  // ‖ē‖ beyond this ends the run [m, rad]
  double log_period = 0.01;      // logging period (a multiple of the sample period)
  double wall_time_limit = 0.0;  // wall-clock seconds beyond which the run ends (0 = none)
};

struct ClosedLoop {
  const Plant& plant;
  const Reference& reference;
  const Controller& controller;
  std::vector<double> q0;
  SimulationOptions options;
  MeasurementNoise noise;
  std::optional<ActuatorLimits> actuator = {};  // plant.actuator; none: the command is applied
  std::optional<Footprint> footprint = {};      // plant.footprint; none: no swept path
  /// plant.actuator.governor: the time-scaling governor on the reference clock (needs `actuator`);
  /// none: the reference runs on t.
  std::optional<GovernorParameters> governor = {};
  /// The run's notice channel (run_notices.hpp): its texts become RunSummary::notices; null: none.
  const RunNotices* notices = nullptr;
};

/// The observers of one run of `loop` (early ends, metrics, step times, the log) and the summary
/// they make: simulate() hands observers() to SampledLoop::run; runs in lanes call them per lane.
/// Keeps references to `loop` and into itself (neither copied nor moved).
class RunRecorder {
 public:
  /// `in_lanes`: one lane of simulate_lanes, which times the steps of all its lanes once (no
  /// StepTimes here: the caller writes controller_step_*) and checks the guards on all lanes at once.
  /// `by`: who computes the log's β_t (LogBetaT).
  RunRecorder(const ClosedLoop& loop, const LogSink& log, double h, long steps, bool in_lanes = false,
              LogBetaT by = LogBetaT::InRecord);
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;
  std::span<LoopObserver* const> observers() const { return observers_; }
  /// observers() without the guards that end a run on the sample's own values (NonFiniteGuard,
  /// JackKnifeGuard, DivergenceGuard): what a sample needs when none of them would end it.
  std::span<LoopObserver* const> unguarded() const { return unguarded_; }
  /// The summary of the run that ended at s (`stop`: why it ended early; none: at the horizon).
  RunSummary finish(const LoopState& s, const std::optional<LoopStop>& stop);

 private:
  const ClosedLoop& loop_;
  std::chrono::steady_clock::time_point wall0_;
  RunSummary r_;
  NonFiniteGuard finite_;
  RunMetrics metrics_;
  JackKnifeGuard jack_knife_;
  DivergenceGuard divergence_;
  WallClockLimit wall_;
  long every_;
  RestingChain beta_t_;  // β_t of the log and of e_beta_norm_final, held at rest
  SampleLog logger_;
  InputMetrics inputs_;
  SampledSegments segments_;  // the postures PathMetrics and SweptPath read
  PathMetrics path_;
  StepTimes step_times_;
  std::optional<SweptSampler> swept_;  // none: no footprint, or the sink measures it (LogBetaT::BySink)
  std::vector<LoopObserver*> observers_, unguarded_;
};

/// Throws std::invalid_argument when the parts do not fit (q0's size, N, the sample period).
/// `by`: LogBetaT::BySink leaves the rows' β_t to the sink (LogRecord::tau), e.g. an output thread.
RunSummary simulate(const ClosedLoop& loop, const LogSink& log = {}, LogBetaT by = LogBetaT::InRecord);

}  // namespace ntrailer
