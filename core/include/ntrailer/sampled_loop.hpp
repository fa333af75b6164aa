// The sampled-data loop (Fig. 3 closed around the plant): one controller period advances a
// LoopState from t_k = k h to t_{k+1}:
//   sample   the reference at t_k (forward from the previous sample's cursor, or afresh) and ē;
//            with the time-scaling governor, the reference re-timed by the run's clock τ(t)
//            (time_scaled_reference.hpp) and the clock's new rate decided after the last command;
//   control  the measurement (with the noise of Fig. 7), the reference jets when the controller
//            asks, the controller's step (its time kept: LoopState::step_ticks) → the command,
//            through the actuator (if any) → u_0;
//   hold     the plant over [t_k, t_{k+1}] with u_0 held (RK4 with substeps, or adaptive dopri5).
// simulate(), the linearisation of the sampled loop and the tracker conformance suite all drive
// this one loop. What is computed about a run — metrics, early ends, logging — is not inside it:
// LoopObservers see the state after `sample` and after `control` and may end the run.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ntrailer/actuator.hpp"
#include "ntrailer/controller.hpp"
#include "ntrailer/held_input_plant.hpp"
#include "ntrailer/loop_state.hpp"
#include "ntrailer/reference.hpp"
#include "ntrailer/reference_governor.hpp"
#include "ntrailer/termination.hpp"

namespace ntrailer {

enum class Integrator { Rk4, Dopri5 };

/// Additive, normally distributed measurement noise on the feedback signals (Fig. 7).
struct MeasurementNoise {
  double var_beta = 0.0, var_theta = 0.0, var_x = 0.0, var_y = 0.0;
  std::uint64_t seed = 0;
  bool enabled() const { return var_beta > 0 || var_theta > 0 || var_x > 0 || var_y > 0; }
};

struct LoopOptions {
  Integrator integrator = Integrator::Rk4;
  int substeps = 4;                         // RK4 steps per sample (dopri5: initial step h/substeps)
  double abs_tol = 1e-10, rel_tol = 1e-10;  // dopri5 only
  /// Sample the reference forward from the previous sample (a run); false: every sample afresh
  /// (Reference::sample(t), for maps evaluated from copies of one state).
  bool reference_cursor = true;
  MeasurementNoise noise;
  /// The tractor's actuators between the controller's command and the plant; none: u_0 = command.
  std::optional<ActuatorLimits> actuator;
  /// The time-scaling governor on the reference clock (reference_governor.hpp); needs `actuator`
  /// and reference_cursor. none: the reference is sampled at t itself.
  std::optional<GovernorParameters> governor = {};
};

/// Why a run ends early.
struct LoopStop {
  Termination termination = Termination::Ok;
  TerminationDetail detail;
  std::string status;  // the human-readable line
};

/// The samples at which the loop calls one hook of an observer: k % every == 0 (every = 1: each
/// sample; every <= 0: none), and the run's last sample as well when `last`.
struct Cadence {
  long every = 1;
  bool last = false;
  static constexpr Cadence each() { return {}; }
  static constexpr Cadence never() { return {0, false}; }
  /// Every n-th sample (k % n == 0), and the run's last one too when `and_last`.
  static constexpr Cadence every_nth(long n, bool and_last = false) { return {n, and_last}; }
  bool due(long k, long last_k) const { return (every > 0 && k % every == 0) || (last && k == last_k); }
};

/// What an observer declares to the loop (LoopObserver::hooks()): at which samples it is called
/// after `sample` and after `control`, and whether it reads s.signals() in on_control. The loop
/// calls a hook only at its samples (no call of an empty hook), in the observers' order.
struct LoopHooks {
  Cadence sample = Cadence::each(), control = Cadence::each();
  /// The controller writes s.signals() at the samples of `control` (else they are not written).
  bool signals = false;
};

/// Sees the samples of a run it declares (hooks()); may end it. Observers are called in the order
/// given to run(). A hook must do nothing at the samples its cadence leaves out: a caller that
/// does not schedule (a test, LaneLoop) may call it at every sample.
class LoopObserver {
 public:
  virtual ~LoopObserver();
  /// Read once when a run starts. The default: both hooks at every sample, no signals.
  virtual LoopHooks hooks() const { return {}; }
  /// After `sample` at t_k: the true configuration s.continuous(), s.reference(), s.error().
  virtual std::optional<LoopStop> on_sample(const LoopState&) { return std::nullopt; }
  /// After `control` at t_k: s.input() is u_0 for [t_k, t_{k+1}).
  virtual std::optional<LoopStop> on_control(const LoopState&) { return std::nullopt; }
};

/// The observers due at each sample of a run, per hook, in the observers' order: built from their
/// hooks() once, the lists of the samples where only the every-sample hooks are due kept apart,
/// so that most samples cost one comparison. Samples asked in non-decreasing order.
class LoopSchedule {
 public:
  struct Due {
    std::vector<LoopObserver*> sample, control;
    bool signals = false;  // some observer of `control` reads the signals
  };
  LoopSchedule(std::span<LoopObserver* const> observers, long last);
  /// The observers due at sample k.
  const Due& at(long k) { return k >= from_ && k < next_ ? due_.front().second : at_special(k); }

 private:
  const Due& at_special(long k);
  Due make(unsigned mask) const;

  std::vector<LoopObserver*> observers_;
  std::vector<LoopHooks> hooks_;
  std::vector<long> periods_;  // the distinct every > 1: bit i of a mask; the last sample: bit periods_.size()
  long last_;
  long from_ = 0, next_ = 0;  // [from_, next_): only the every-sample hooks are due
  std::vector<std::pair<unsigned, Due>> due_;  // by mask of what is due; front: mask 0
};

class SampledLoop {
 public:
  /// The objects must outlive the loop. Throws std::invalid_argument when the controller's N does
  /// not fit the plant's state.
  SampledLoop(const HeldInputPlant& plant, const Reference& reference, const Controller& controller,
              LoopOptions options = {});

  /// The state at t_0 = 0 with configuration q0 and the controller before its first sample.
  LoopState make_state(std::vector<double> q0) const;
  double period() const { return h_; }

  void sample(LoopState& s) const;
  /// `sample` with the reference sample at t_k given (runs in lanes share one: lane_simulation.hpp).
  void sample(LoopState& s, const ReferenceSample<double>& ref) const;
  /// The measurement of `control`: the configuration with the noise of Fig. 7 (advances its generator).
  std::span<const double> measure(LoopState& s) const;
  /// Throws PluginFailure (or what the controller throws) when the controller fails.
  void control(LoopState& s, bool signals = false) const;
  void hold(LoopState& s) const;
  /// One period: sample, control, hold.
  void advance(LoopState& s) const;

  /// From s (at t_k) until the sample `last` (controlled, not held) or an observer's stop, each
  /// observer's hooks at the samples it declares (LoopObserver::hooks()). A controller that throws
  /// ends the run with Termination::PluginError.
  std::optional<LoopStop> run(LoopState& s, long last, std::span<LoopObserver* const> observers) const;

  const Controller& controller() const { return controller_; }
  const Reference& reference() const { return reference_; }
  bool governed() const { return governor_.has_value(); }

 private:
  const HeldInputPlant& plant_;
  const Reference& reference_;
  const Controller& controller_;
  LoopOptions o_;
  double h_;
  std::optional<Actuator> actuator_;
  std::optional<ReferenceGovernor> governor_;
  double sd_beta_, sd_theta_, sd_x_, sd_y_;
};

}  // namespace ntrailer
