// The paper's references (Section 4) and starts for the baselines' tests.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "ntrailer/baselines/local_loop.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/unicycle_reference.hpp"

namespace ntrailer::baselines::test {

constexpr double kPi = std::numbers::pi;

/// Sim1: ω_t = 0.15 (1 + sin 0.3τ), v_t = −0.2; Sim2: ω_t = 0.15, v_t = −0.2; q̄_t(0) = (π/2, −1, 0).
inline UnicycleReference sim_reference(bool sim1, double horizon) {
  const Profile omega = sim1 ? Profile{0.15, 0.15, 0.3, 0.0} : Profile{0.15, 0.0, 0.0, 0.0};
  return UnicycleReference(omega, Profile{-0.2, 0.0, 0.0, 0.0}, {kPi / 2, -1.0, 0.0}, horizon);
}

/// q(0) = [0 … 0, θ_0, 0, 0]: Sim1 θ_0 = π/2, Sim2 θ_0 = π.
inline std::vector<double> sim_start(bool sim1, int N) {
  std::vector<double> q(N + 3, 0.0);
  q[N] = sim1 ? kPi / 2 : kPi;
  return q;
}

/// The feasible configuration q_t(0) displaced by 0.02 rad in θ_N and −0.02 m in x_N (as
/// configs/scale/n10.yaml's near_reference start).
inline std::vector<double> near_start(const Eigen::VectorXd& q_t0) {
  std::vector<double> q(q_t0.data(), q_t0.data() + q_t0.size());
  const int N = static_cast<int>(q.size()) - 3;
  q[N] += 0.02;
  q[N + 1] -= 0.02;
  return q;
}

/// The closed-form steady β of Section 4 on a circle: |β_is| = π/2 − arctan(r_i/L_i),
/// r_i² = r_t² + L_N² + … + L_{i+1}², sgn β_is = sgn(σ ω_t).
inline std::vector<double> circle_steady_beta(const std::vector<double>& L, double omega_t, double v_t) {
  const int N = static_cast<int>(L.size());
  const double sign = (v_t < 0) == (omega_t > 0) ? -1.0 : 1.0;
  std::vector<double> beta(N);
  double r2 = (v_t / omega_t) * (v_t / omega_t);
  for (int i = N; i >= 1; --i) {
    beta[i - 1] = sign * (kPi / 2 - std::atan(std::sqrt(r2) / L[i - 1]));
    r2 += L[i - 1] * L[i - 1];
  }
  return beta;
}

/// Runs the law `Law` (TvlqrController, NmpcController) built on `model` with parameters p on
/// `plant` along Sim1's or Sim2's reference (q_t for the model: off-axle when it has hitch offsets)
/// from q0 (empty: 2 cm beside the reference) in the local loop; `after` then sees the law's state.
template <class Law, class Params, class After>
LoopMetrics run_law_on(const Plant& plant, const FullModel& model, bool sim1, double horizon, const Params& p,
                       std::vector<double> q0, After&& after) {
  const UnicycleReference ref = sim_reference(sim1, horizon + 20.0);
  const FullReference full(ref, model.lengths(), model.hitch_offsets(), horizon + 20.0);
  const Law c(model, p);
  typename Law::State s = c.make_state();
  LoopOptions o;
  o.horizon = horizon;
  if (q0.empty()) q0 = near_start(full.at(0.0).q);
  const LoopMetrics m = run_local_loop(plant, full, q0, o, [&](double t, const Vector& q) { return c.step(s, t, q, full); });
  after(s);
  return m;
}

/// The same on the paper's vehicle (N × 0.25 m, core's StandardNTrailer) with the standard model.
template <class Law, class Params, class After>
LoopMetrics run_law(bool sim1, int N, double horizon, const Params& p, std::vector<double> q0, After&& after) {
  const std::vector<double> L(N, 0.25);
  return run_law_on<Law>(StandardNTrailer(L), FullModel(L), sim1, horizon, p, std::move(q0), after);
}

/// Sim2 on Fig. 7's off-axle plant (3 × 0.25 m, b_i = 0.01 m) from q0 for 60 s with `Law` built on
/// the standard model ([0]) and on the off-axle model ([1]); prints both, neither may jack-knife.
template <class Law, class Params>
std::array<LoopMetrics, 2> sim2_on_the_off_axle_plant(const char* name, const Params& p, const std::vector<double>& q0) {
  const std::vector<double> L(3, 0.25), b(3, 0.01);
  const OffAxleNTrailer plant(L, b);
  std::array<LoopMetrics, 2> m;
  for (int off_axle : {0, 1}) {
    const FullModel model = off_axle ? FullModel(L, b) : FullModel(L);
    m[off_axle] = run_law_on<Law>(plant, model, false, 60.0, p, q0, [](const typename Law::State&) {});
    std::printf("[%s sim2, off-axle plant, %s model] tail %.3g settle %.3g max|beta| %.4f e_beta %.3g\n", name,
                off_axle ? "off-axle" : "standard", m[off_axle].e_norm_tail_max,
                m[off_axle].settle_time_1e2.value_or(-1), m[off_axle].max_abs_beta, m[off_axle].e_beta_norm_final);
    EXPECT_FALSE(m[off_axle].jackknifed);
  }
  return m;
}

}  // namespace ntrailer::baselines::test
