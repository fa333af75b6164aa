// A small sampled loop for the baselines' tests and benchmarks: core's plant (RK4 substeps, inputs
// held between samples of period h) driven by any whole-vehicle law `step(t, q) -> (ω_0, v_0)`,
// with the metrics of the run summary (docs/mathematics.md §10) and the compute time of every
// controller call. It ends at the horizon or at the jack-knife limit.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <vector>

#include "ntrailer/baselines/full_reference.hpp"
#include "ntrailer/compute_time.hpp"
#include "ntrailer/plant.hpp"

namespace ntrailer::baselines {

struct LoopOptions {
  double horizon = 60.0;
  double sample_period = 1e-3;
  int substeps = 4;
  double jackknife_limit = 2.8;
};

struct LoopMetrics {
  bool jackknifed = false;
  double t_end = 0.0;
  double e_norm_final = 0.0;
  double e_norm_tail_max = 0.0;           // ‖ē‖ over [3/4 horizon, horizon]
  std::optional<double> settle_time_1e2;  // first τ after which ‖ē‖ < 1e-2 until the end
  double max_abs_beta = 0.0, max_abs_omega0 = 0.0, max_abs_v0 = 0.0;
  std::vector<double> beta_final;
  double e_beta_norm_final = 0.0;         // ‖β_t − β‖ at the end
  ComputeTime compute;                    // of the step calls
};

template <class Step>
LoopMetrics run_local_loop(const Plant& plant, const FullReference& ref, std::vector<double> q, const LoopOptions& o,
                           Step&& step) {
  const int N = plant.trailers();
  const long steps = std::lround(o.horizon / o.sample_period);
  LoopMetrics m;
  std::vector<double> seconds;
  seconds.reserve(steps + 1);
  double last_above = -1.0;
  for (long k = 0; k <= steps; ++k) {
    const double t = k * o.sample_period;
    const ReferencePoint r = ref.at(t);
    const double e = std::hypot(r.q[N] - q[N], r.q[N + 1] - q[N + 1], r.q[N + 2] - q[N + 2]);
    m.t_end = t;
    m.e_norm_final = e;
    if (t >= 0.75 * o.horizon - 1e-12) m.e_norm_tail_max = std::max(m.e_norm_tail_max, e);
    if (e >= 1e-2) last_above = t;
    double eb = 0.0;
    for (int i = 0; i < N; ++i) {
      m.max_abs_beta = std::max(m.max_abs_beta, std::abs(q[i]));
      m.jackknifed = m.jackknifed || std::abs(q[i]) > o.jackknife_limit;
      eb += (r.q[i] - q[i]) * (r.q[i] - q[i]);
    }
    m.e_beta_norm_final = std::sqrt(eb);
    if (m.jackknifed || k == steps) break;
    const Vector qv = Eigen::Map<const Vector>(q.data(), N + 3);
    const auto t0 = std::chrono::steady_clock::now();
    const Input u = step(t, qv);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    m.max_abs_omega0 = std::max(m.max_abs_omega0, std::abs(u[0]));
    m.max_abs_v0 = std::max(m.max_abs_v0, std::abs(u[1]));
    plant.rk4(q, u[0], u[1], o.sample_period / o.substeps, o.substeps);
  }
  if (!m.jackknifed && m.e_norm_final < 1e-2) m.settle_time_1e2 = last_above < 0 ? 0.0 : last_above + o.sample_period;
  m.beta_final.assign(q.begin(), q.begin() + N);
  m.compute = ComputeTime::of(std::move(seconds));
  return m;
}

}  // namespace ntrailer::baselines
