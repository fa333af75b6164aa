// The closed loop: the cascade controller sampled at period h with zero-order hold, the plant
// integrated between samples with Boost.Odeint (RK4 with substeps, or adaptive Dormand–Prince).
// A run ends at the horizon or early with a stated reason (jack-knife, divergence, non-finite
// values, a plugin's exception).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ntrailer/cascade_controller.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/reference.hpp"
#include "ntrailer/termination.hpp"

namespace ntrailer {

enum class Integrator { Rk4, Dopri5 };

struct SimulationOptions {
  double horizon = 60.0;
  double sample_period = 1e-3;   // controller period h
  int substeps = 4;              // RK4 steps per sample (dopri5: initial step h/substeps)
  Integrator integrator = Integrator::Rk4;
  double abs_tol = 1e-10, rel_tol = 1e-10;  // dopri5 only
  double jackknife_limit = 2.8;  // |β_i| beyond this ends the run [rad]
  double divergence_limit = 100.0;  // ‖ē‖ beyond this ends the run [m, rad]
  double log_period = 0.01;      // logging period (a multiple of the sample period)
};

/// Additive, normally distributed measurement noise on the feedback signals (Fig. 7).
struct MeasurementNoise {
  double var_beta = 0.0, var_theta = 0.0, var_x = 0.0, var_y = 0.0;
  std::uint64_t seed = 0;
  bool enabled() const { return var_beta > 0 || var_theta > 0 || var_x > 0 || var_y > 0; }
};

/// One logged sample (true state, not the noisy measurement).
struct LogRecord {
  double t;
  std::span<const double> q;            // β_1..β_N, θ_N, x_N, y_N
  Posture<double> ref;                  // q̄_t
  std::span<const double> beta_t;       // β_t1..β_tN (flatness)
  Posture<double> e;                    // ē = q̄_t − q̄ (5)
  double omega0, v0;
  std::span<const double> beta_d;       // β_d1..β_dN
};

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
  double wall_s = 0.0;
  bool ok() const { return termination == Termination::Ok; }
};

struct ClosedLoop {
  const Plant& plant;
  const UnicycleReference& reference;
  const CascadeController& controller;
  std::vector<double> q0;
  SimulationOptions options;
  MeasurementNoise noise;
};

using LogSink = std::function<void(const LogRecord&)>;

RunSummary simulate(const ClosedLoop& loop, const LogSink& log = {});

}  // namespace ntrailer
