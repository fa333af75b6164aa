#include "ntrailer/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>


namespace ntrailer {
namespace {

/// ‖β_t − β‖ at the end (NaN after a non-finite end); β_t held at rest (resting_chain.hpp).
double e_beta_norm(const ClosedLoop& loop, RestingChain& chain, const LoopState& s) {
  if (!std::isfinite(s.error_norm())) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<double>& beta = chain.beta(s.reference_time());
  double sum = 0.0;
  for (int i = 0; i < loop.plant.trailers(); ++i) sum += (beta[i] - s.continuous()[i]) * (beta[i] - s.continuous()[i]);
  return std::sqrt(sum);
}

}  // namespace

RunRecorder::RunRecorder(const ClosedLoop& loop, const LogSink& log, double h, long steps, bool in_lanes,
                         LogBetaT by)
    : loop_(loop),
      wall0_(std::chrono::steady_clock::now()),
      metrics_(r_, loop.plant.trailers(), h, 0.75 * loop.options.horizon, &inputs_),  // feeds inputs_
      jack_knife_(loop.plant.trailers(), loop.options.jackknife_limit),
      divergence_(loop.options.divergence_limit),
      wall_(loop.options.wall_time_limit),
      every_(std::max(1L, std::lround(loop.options.log_period / h))),  // the log's and the metrics' decimation
      beta_t_(loop.reference, loop.plant.lengths()),
      logger_(log, loop.controller, beta_t_, every_, steps, loop.actuator.has_value(), loop.governor.has_value(), by),
      segments_(loop.plant, every_),
      path_(segments_, !(log && by == LogBetaT::BySink)),  // BySink: the sink measures the off-tracking
      step_times_(in_lanes ? 0 : steps + 1) {
  observers_ = {&step_times_, &finite_, &metrics_,  // every step timed
                &segments_,   &path_,   &jack_knife_, &divergence_};
  if (in_lanes) observers_.erase(observers_.begin());
  const bool by_sink = log && by == LogBetaT::BySink;  // the sink measures the off-tracking and the swept path
  if (by_sink) std::erase(observers_, &segments_);    // none reads them
  if (loop.options.wall_time_limit > 0.0) observers_.push_back(&wall_);
  if (log) observers_.push_back(&logger_);
  if (loop.footprint && !by_sink) observers_.push_back(&swept_.emplace(segments_, *loop.footprint));
  for (LoopObserver* o : observers_)
    if (o != &finite_ && o != &jack_knife_ && o != &divergence_) unguarded_.push_back(o);
}

RunSummary RunRecorder::finish(const LoopState& s, const std::optional<LoopStop>& stop) {
  const SimulationOptions& o = loop_.options;
  const int N = loop_.plant.trailers();
  if (stop) {
    r_.status = stop->status;
    r_.termination = stop->termination;
    r_.detail = stop->detail;
  }
  r_.t_end = s.t();
  r_.e_norm_final = s.error_norm();
  r_.e_norm_wrapped_final = wrapped_error_norm(s.error());
  r_.e_theta_turns_final = heading_turns(s.error().theta);
  r_.beta_final.assign(s.continuous().begin(), s.continuous().begin() + N);
  r_.e_beta_norm_final = e_beta_norm(loop_, beta_t_, s);
  r_.steps = s.k();
  metrics_.finish(r_.e_norm_final);
  inputs_.finish(r_);
  path_.finish(r_, o.jackknife_limit, s.error());
  if (loop_.governor) {  // the time the governor's clock lost; completed only where the clock reached the
    // end of the path (or t_end for a path that ends later): as far along the path as a run without it
    r_.time_lost = s.t() - s.reference_time();
    if (s.reference_time() < std::min(loop_.reference.duration(), s.t())) r_.completed = false;
  }
  if (swept_) swept_->finish(r_);
  if (step_times_.count() > 0) {
    const ComputeTime c = step_times_.result();
    r_.controller_step_median_s = c.median_s;
    r_.controller_step_max_s = c.max_s;
  }
  if (loop_.notices) r_.notices = loop_.notices->texts();
  r_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  return r_;
}

RunSummary simulate(const ClosedLoop& loop, const LogSink& log, LogBetaT by) {
  const SimulationOptions& o = loop.options;
  const int N = loop.plant.trailers();
  if (static_cast<int>(loop.q0.size()) != N + 3) throw std::invalid_argument("simulate: q0 must have N+3 entries");
  if (loop.controller.trailers() != N) throw std::invalid_argument("simulate: controller and plant differ in N");
  if (o.sample_period != loop.controller.sample_period())
    throw std::invalid_argument("simulate: the options' sample period is not the controller's");

  const NTrailerDynamics plant(loop.plant);
  const SampledLoop sampled(plant, loop.reference, loop.controller,
                            LoopOptions{o.integrator, o.substeps, o.abs_tol, o.rel_tol, true, loop.noise, loop.actuator,
                                        loop.governor});
  const double h = sampled.period();
  const long steps = std::lround(o.horizon / h);
  RunRecorder recorder(loop, log, h, steps, false, by);
  LoopState s = sampled.make_state(loop.q0);
  const std::optional<LoopStop> stop = sampled.run(s, steps, recorder.observers());
  return recorder.finish(s, stop);
}

}  // namespace ntrailer
