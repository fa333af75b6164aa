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
  double e_beta_norm_final = 0.0;
  std::vector<double> beta_final;
  double max_abs_beta = 0.0;
  std::optional<double> settle_time_1e2;  // first τ after which ‖ē‖ < 1e-2 until the end
  double e_norm_integral = 0.0;           // ∫‖ē‖ dτ
  double max_abs_omega0 = 0.0, max_abs_v0 = 0.0;
  long steps = 0;
  // Median and maximum wall time of the controller's steps (none before the first step).
  std::optional<double> controller_step_median_s, controller_step_max_s;
  double wall_s = 0.0;
  bool ok() const { return termination == Termination::Ok; }
};

}  // namespace ntrailer
