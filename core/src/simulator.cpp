#include "ntrailer/simulator.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/scenario_metrics.hpp"
#include "ntrailer/swept_path.hpp"

namespace ntrailer {
namespace {

/// ‖β_t − β‖ at the end (NaN after a non-finite end).
double e_beta_norm(const ClosedLoop& loop, const LoopState& s) {
  if (!std::isfinite(s.error_norm())) return std::numeric_limits<double>::quiet_NaN();
  const FeasibleConfiguration f = feasible_configuration(loop.reference, loop.plant.lengths(), s.t());
  double sum = 0.0;
  for (int i = 0; i < loop.plant.trailers(); ++i) sum += (f.beta[i] - s.continuous()[i]) * (f.beta[i] - s.continuous()[i]);
  return std::sqrt(sum);
}

}  // namespace

RunSummary simulate(const ClosedLoop& loop, const LogSink& log) {
  const auto wall0 = std::chrono::steady_clock::now();
  const SimulationOptions& o = loop.options;
  const int N = loop.plant.trailers();
  if (static_cast<int>(loop.q0.size()) != N + 3) throw std::invalid_argument("simulate: q0 must have N+3 entries");
  if (loop.controller.trailers() != N) throw std::invalid_argument("simulate: controller and plant differ in N");
  if (o.sample_period != loop.controller.sample_period())
    throw std::invalid_argument("simulate: the options' sample period is not the controller's");

  const NTrailerDynamics plant(loop.plant);
  const SampledLoop sampled(plant, loop.reference, loop.controller,
                            LoopOptions{o.integrator, o.substeps, o.abs_tol, o.rel_tol, true, loop.noise, loop.actuator});
  const double h = sampled.period();
  const long steps = std::lround(o.horizon / h);

  RunSummary r;
  NonFiniteGuard finite;
  RunMetrics metrics(r, N, h, 0.75 * o.horizon);
  JackKnifeGuard jack_knife(N, o.jackknife_limit);
  DivergenceGuard divergence(o.divergence_limit);
  WallClockLimit wall(o.wall_time_limit);
  const long every = std::max(1L, std::lround(o.log_period / h));  // the log's and the metrics' decimation
  const auto beta_t = [&](double t) { return feasible_configuration(loop.reference, loop.plant.lengths(), t).beta; };
  SampleLog logger(log, loop.controller, beta_t, every, steps,
                   loop.actuator.has_value());
  InputMetrics inputs;
  PathMetrics path(loop.plant, every);
  StepTimes step_times(steps + 1);
  std::vector<LoopObserver*> observers{&step_times, &finite,     &metrics,    &inputs,  // every step timed
                                       &path,        &jack_knife, &divergence};
  if (o.wall_time_limit > 0.0) observers.push_back(&wall);
  if (log) observers.push_back(&logger);
  std::optional<SweptPath> swept;
  if (loop.footprint) observers.push_back(&swept.emplace(loop.plant, *loop.footprint, every));

  LoopState s = sampled.make_state(loop.q0);
  if (const auto stop = sampled.run(s, steps, observers)) {
    r.status = stop->status;
    r.termination = stop->termination;
    r.detail = stop->detail;
  }
  r.t_end = s.t();
  r.e_norm_final = s.error_norm();
  r.e_norm_wrapped_final = wrapped_error_norm(s.error());
  r.e_theta_turns_final = heading_turns(s.error().theta);
  r.beta_final.assign(s.continuous().begin(), s.continuous().begin() + N);
  r.e_beta_norm_final = e_beta_norm(loop, s);
  r.steps = s.k();
  metrics.finish(r.e_norm_final);
  inputs.finish(r);
  path.finish(r, o.jackknife_limit, s.error());
  if (swept) swept->finish(r);
  if (step_times.count() > 0) {
    const ComputeTime c = step_times.result();
    r.controller_step_median_s = c.median_s;
    r.controller_step_max_s = c.max_s;
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace ntrailer
