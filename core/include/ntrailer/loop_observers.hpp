// The observers simulate() puts on the sampled loop: the early ends (non-finite values, jack-knife,
// divergence, the wall-clock limit), the run's metrics, the controller's step times and the
// time-series log. Each is small and
// keeps its own per-run values; the order in which they are given to SampledLoop::run is the order
// in which a sample's checks happen (the first stop wins).
#pragma once

#include <chrono>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "ntrailer/compute_time.hpp"
#include "ntrailer/input_metrics.hpp"
#include "ntrailer/posture.hpp"
#include "ntrailer/resting_chain.hpp"
#include "ntrailer/run_summary.hpp"
#include "ntrailer/sampled_loop.hpp"
#include "ntrailer/step_times.hpp"

namespace ntrailer {

/// A NaN or ±inf in the configuration or ē (after sample), or in u_0 (after control).
class NonFiniteGuard final : public LoopObserver {
 public:
  std::optional<LoopStop> on_sample(const LoopState& s) override;
  std::optional<LoopStop> on_control(const LoopState& s) override;
};

/// Some |β_i| beyond `limit` [rad] (the first joint i found).
class JackKnifeGuard final : public LoopObserver {
 public:
  JackKnifeGuard(int trailers, double limit) : N_(trailers), limit_(limit) {}
  LoopHooks hooks() const override { return {.sample = Cadence::each(), .control = Cadence::never()}; }
  std::optional<LoopStop> on_sample(const LoopState& s) override;

 private:
  int N_;
  double limit_;
};

/// ‖ē‖ beyond `limit`.
class DivergenceGuard final : public LoopObserver {
 public:
  explicit DivergenceGuard(double limit) : limit_(limit) {}
  LoopHooks hooks() const override { return {.sample = Cadence::each(), .control = Cadence::never()}; }
  std::optional<LoopStop> on_sample(const LoopState& s) override;

 private:
  double limit_;
};

/// The run's wall-clock time beyond `seconds`, read every `every` samples (the clock is not free).
class WallClockLimit final : public LoopObserver {
 public:
  explicit WallClockLimit(double seconds, long every = 1000);
  LoopHooks hooks() const override { return {.sample = Cadence::every_nth(every_), .control = Cadence::never()}; }
  std::optional<LoopStop> on_sample(const LoopState& s) override;

 private:
  double seconds_;
  long every_;
  std::chrono::steady_clock::time_point start_;
};

/// ‖ē‖ of (5) with e_θ wrapped to (−π, π]: the distance on SE(2) a run one whole turn off lacks.
double wrapped_error_norm(const Posture<double>& e);
/// The whole turns in e_θ: (e_θ − wrap(e_θ)) / 2π, e.g. −1 for a vehicle tracking at θ_t + 2π;
/// none when e_θ is not finite.
std::optional<long> heading_turns(double e_theta);

/// Peaks, integral, tail maximum and settling of ‖ē‖, peaks of β and u_0, written into `out`
/// (finish() adds the settling time once the run has ended). `inputs` (if any) is fed u_0 at every
/// control sample here: the input RMS and saturation of the scenario metrics, without a hook of
/// their own (input_metrics.hpp).
class RunMetrics final : public LoopObserver {
 public:
  RunMetrics(RunSummary& out, int trailers, double h, double tail_from, InputMetrics* inputs = nullptr)
      : r_(out), N_(trailers), h_(h), tail_from_(tail_from), inputs_(inputs) {}
  std::optional<LoopStop> on_sample(const LoopState& s) override;
  std::optional<LoopStop> on_control(const LoopState& s) override;
  /// settle_time_1e2: the first sample time after which ‖ē‖ < 1e-2 to the end (an ok run only).
  void finish(double e_norm_final);

 private:
  RunSummary& r_;
  int N_;
  double h_, tail_from_;
  double last_above_ = -1.0;  // last sample time with ‖ē‖ ≥ 1e-2
  InputMetrics* inputs_;
};

/// One logged sample (true state, not the noisy measurement). The spans point into the loop's
/// state: valid during the sink's call only (an output stage on another thread copies the values).
struct LogRecord {
  double t;
  std::span<const double> q;            // β_1..β_N, θ_N, x_N, y_N
  Posture<double> ref;                  // q̄_t
  std::span<const double> beta_t;       // β_t1..β_tN (flatness); empty with LogBetaT::BySink
  Posture<double> e;                    // ē = q̄_t − q̄ (5)
  double omega0, v0;                    // u_0 applied
  std::span<const double> beta_d;       // β_d1..β_dN
  /// The controller's signals (Controller::signal_names(), e.g. tracker.theta_a), in that order.
  std::span<const std::string> signal_names = {};
  std::span<const double> signals = {};
  /// The controller's command when an actuator stands between it and the plant (else none).
  std::optional<ControlOutput> commanded = {};
  /// The reference clock with the time-scaling governor (else none): τ_k and s_k = dτ/dt.
  struct Clock {
    double tau, s;
  };
  std::optional<Clock> clock = {};
  /// τ_k, the reference time of the sample (= t without the governor): where the sink evaluates
  /// β_t itself (LogBetaT::BySink).
  double tau = 0.0;
  /// One of the every-th samples, where the scenario metrics measure (false: the last sample,
  /// logged besides them): the rows the sink measures the off-tracking of (LogBetaT::BySink).
  bool sampled = true;
};

using LogSink = std::function<void(const LogRecord&)>;

/// Who computes a logged row's β_t: SampleLog (LogRecord::beta_t), or the sink from LogRecord::tau
/// with a RestingChain of its own (e.g. on an output thread; the run's own chain is then only
/// passed the logged times, so e_beta_norm_final is the same either way). BySink leaves the
/// off-tracking to the sink too (OffTracking fed Plant::segments of the rows' q and their v_0 where
/// LogRecord::sampled): the summary of simulate() then has no off_tracking_max, the sink's is the run's;
/// and so the swept path with a footprint (SweptPath fed those segments and the rows' q̄_t): no
/// swept_area, swept_width_max in simulate()'s summary.
enum class LogBetaT { InRecord, BySink };

/// Every `every`-th sample and the last one to `sink`, with the controller's signals.
class SampleLog final : public LoopObserver {
 public:
  /// `beta_t`: β_t1..β_tN of the reference at τ (flatness; τ = t without the governor), asked at
  /// every logged τ, which it only passes (RestingChain::pass) with LogBetaT::BySink. `commanded`:
  /// log the command too; `clock`: log the reference clock τ, s (the time-scaling governor).
  SampleLog(LogSink sink, const Controller& controller, RestingChain& beta_t, long every, long last,
            bool commanded = false, bool clock = false, LogBetaT by = LogBetaT::InRecord)
      : sink_(std::move(sink)), controller_(controller), beta_t_(beta_t), every_(every), last_(last),
        commanded_(commanded), clock_(clock), by_(by) {}
  /// on_control at every `every`-th sample and the last one, with the controller's signals.
  LoopHooks hooks() const override { return {.sample = Cadence::never(), .control = rows(), .signals = true}; }
  std::optional<LoopStop> on_control(const LoopState& s) override;

 private:
  Cadence rows() const { return Cadence::every_nth(every_, true); }
  bool logged(long k) const { return rows().due(k, last_); }
  LogSink sink_;
  const Controller& controller_;
  RestingChain& beta_t_;
  long every_, last_;
  bool commanded_, clock_;
  LogBetaT by_;
  std::vector<double> nan_beta_d_;
};

}  // namespace ntrailer
