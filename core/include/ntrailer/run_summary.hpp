// What a run reports: how it ended (Termination, its detail and the human-readable status) and
// the metrics the observers of the loop gathered.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ntrailer/termination.hpp"

namespace ntrailer {

struct RunSummary {
  std::string status = "ok";  // "ok" or the reason the run ended early (human-readable)
  Termination termination = Termination::Ok;
  TerminationDetail detail;
  double t_end = 0.0;
  double e_norm_final = 0.0;
  std::optional<double> e_norm_tail_max;  // over [3/4 horizon, t_end]; none if the run ended before
  // ‖ē‖ with e_θ wrapped to (−π, π] (a run one whole turn off scores as converged) and the whole
  // turns e_θ − wrap(e_θ) = 2π·turns at t_end: docs/mathematics.md §10.
  double e_norm_wrapped_final = 0.0;
  std::optional<double> e_norm_wrapped_tail_max;  // over [3/4 horizon, t_end], as e_norm_tail_max
  std::optional<long> e_theta_turns_final;  // none when e_θ(t_end) is not finite
  double e_beta_norm_final = 0.0;
  std::vector<double> beta_final;
  double max_abs_beta = 0.0;
  std::optional<double> settle_time_1e2;  // first τ after which ‖ē‖ < 1e-2 until the end
  double e_norm_integral = 0.0;           // ∫‖ē‖ dτ
  double max_abs_omega0 = 0.0, max_abs_v0 = 0.0;
  // The scenario metrics (scenario_metrics.hpp, docs/scenarios.md), over the control samples.
  double omega0_peak = 0.0, omega0_rms = 0.0, v0_peak = 0.0, v0_rms = 0.0;  // u_0 applied
  double saturated_fraction = 0.0;  // share of the samples at which an actuator bound cut the command
  std::optional<double> off_tracking_max;  // none: the follower was never abreast of the leader's path
  double cross_track_max = 0.0, cross_track_rms = 0.0;
  double jack_knife_margin = 0.0;  // jackknife_limit − max |β_i|
  bool completed = false;
  double time_lost = 0.0;  // the governor's delay of the reference clock
  std::optional<double> swept_area, swept_width_max;  // plant.footprint only (swept_path.hpp)
  long steps = 0;
  // Median and maximum wall time of the controller's steps (none before the first step).
  std::optional<double> controller_step_median_s, controller_step_max_s;
  double wall_s = 0.0;
  std::vector<std::string> notices;  // the run's notices (run_notices.hpp), in the order they came
  bool ok() const { return termination == Termination::Ok; }
};

}  // namespace ntrailer
