// The whole-vehicle baselines (controllers/, docs/baselines.md): one NMPC real-time iteration at
// N = 1, 3, 5 trailers and H = 20, 40, 80 stages (Δ = 0.1 s; shift, linearisation, the
// interior-point QP in its condensed (third argument 0) or stage-wise Riccati form (1), and the
// terminal LQ recursion — what one 20 ms update costs), the same at N = 3 with input-rate bounds
// (BM_NmpcRtiStepRates: 3 rad/s², 1 m/s², from the paper's Sim2 start where they are active), the
// TV-LQR gain update and its per-sample law, and Ipopt's converged solve of a short horizon (second
// argument 1: with the rate bounds; third: the Hessian exact 0 or L-BFGS 1), the next stage's solve
// cold or warm, and one stage's exact Hessian block. The closed loop runs on the nominal model along the Sim1
// reference from 2 cm beside it (typical QP work).
#include <benchmark/benchmark.h>

#include <algorithm>

#include "nmpc/ipopt_ocp.hpp"
#include "nmpc/nmpc.hpp"
#include "ntrailer/baselines/discretization.hpp"
#include "tvlqr/tvlqr.hpp"
#include "ntrailer/unicycle_reference.hpp"

namespace {

using namespace ntrailer;
using namespace ntrailer::baselines;

UnicycleReference sim1_reference() {
  return UnicycleReference(Profile{0.15, 0.15, 0.3, 0.0}, Profile{-0.2, 0.0, 0.0, 0.0}, {1.5707963267948966, -1.0, 0.0},
                           400.0);
}

Vector near(const FullReference& ref) {
  Vector q = ref.at(0.0).q;
  q[q.size() - 3] += 0.02;
  q[q.size() - 2] -= 0.02;
  return q;
}

/// The paper's Sim2 reference (the circle backwards, as controllers/test/scenarios.hpp).
UnicycleReference sim2_reference() {
  return UnicycleReference(Profile{0.15, 0.0, 0.0, 0.0}, Profile{-0.2, 0.0, 0.0, 0.0}, {1.5707963267948966, -1.0, 0.0},
                           400.0);
}

/// One RTI update per iteration, the plant moved on by the update period in between. window > 0:
/// the updates 2 … window + 1 from q0, over and over (the run restarted after its first update).
void rti_updates(benchmark::State& state, const std::vector<double>& L, const FullReference& full, const Vector& q0,
                 const NmpcParameters& p, int window = 0) {
  const NmpcController c(L, p);
  NmpcController::State first = c.make_state();
  c.step(first, 0.0, q0, full);  // the first update builds the terminal recursion's cache
  NmpcController::State s = first;
  Vector q = q0;
  double t = 0.0;
  long updates = 0, iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    if (window > 0 && t >= window * p.update_period - 1e-9) s = first, q = q0, t = 0.0;
    q = rk4_step(c.ocp().model(), q, s.held, p.update_period, 4);
    t += p.update_period;
    state.ResumeTiming();
    benchmark::DoNotOptimize(c.step(s, t, q, full));
    ++updates;
    iterations += s.last.qp_iterations;
  }
  state.counters["qp_iterations"] = benchmark::Counter(double(iterations) / double(std::max(1L, updates)));
}

NmpcParameters rti_parameters(int H, bool riccati) {
  NmpcParameters p;
  p.ocp.stages = H;
  p.ocp.qp_form = riccati ? QpForm::riccati : QpForm::condensed;
  p.update_period = p.ocp.stage_dt;
  return p;
}

void BM_NmpcRtiStep(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const std::vector<double> L(N, 0.25);
  const UnicycleReference ref = sim1_reference();
  const FullReference full(ref, L);
  rti_updates(state, L, full, near(full), rti_parameters(static_cast<int>(state.range(1)), state.range(2) != 0));
}
BENCHMARK(BM_NmpcRtiStep)->ArgsProduct({{1, 3, 5}, {20, 40, 80}, {0, 1}})->Unit(benchmark::kMicrosecond);

/// N = 3 from the paper's Sim2 start (β_i = 0, θ_N = π: the rates bind), its first 3 s over and over.
void BM_NmpcRtiStepRates(benchmark::State& state) {
  const std::vector<double> L(3, 0.25);
  const UnicycleReference ref = sim2_reference();
  const FullReference full(ref, L);
  NmpcParameters p = rti_parameters(static_cast<int>(state.range(0)), state.range(1) != 0);
  p.ocp.omega_rate_max = 3.0;
  p.ocp.v_rate_max = 1.0;
  Vector q0 = Vector::Zero(6);
  q0[3] = 3.141592653589793;
  rti_updates(state, L, full, q0, p, 30);
}
BENCHMARK(BM_NmpcRtiStepRates)->ArgsProduct({{20, 40, 80}, {0, 1}})->Unit(benchmark::kMicrosecond);

void BM_TvlqrGainUpdate(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const std::vector<double> L(N, 0.25);
  const UnicycleReference ref = sim1_reference();
  const FullReference full(ref, L);
  const TvlqrParameters p;
  const TvlqrController c(L, p);
  TvlqrController::State s = c.make_state();
  const Vector q = near(full);
  double t = 0.0;
  for (auto _ : state) {  // every call a gain time: one new stage and the Riccati recursion over H
    benchmark::DoNotOptimize(c.step(s, t, q, full));
    t += p.gain_period;
  }
}
BENCHMARK(BM_TvlqrGainUpdate)->Arg(1)->Arg(3)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);

void BM_TvlqrSample(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const std::vector<double> L(N, 0.25);
  const UnicycleReference ref = sim1_reference();
  const FullReference full(ref, L);
  const TvlqrController c(L, {});
  TvlqrController::State s = c.make_state();
  const Vector q = near(full);
  c.step(s, 0.0, q, full);
  double t = 1e-3;
  for (auto _ : state) {  // between gain times: u_t, q_t and u = u_t − K e
    benchmark::DoNotOptimize(c.step(s, t, q, full));
    t = t + 1e-3 >= 0.0999 ? 1e-3 : t + 1e-3;
  }
}
BENCHMARK(BM_TvlqrSample)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);

/// Ipopt's problem at N = 3 from Sim1's reference at t = 5 s, displaced by 0.15 m and 0.2 rad:
/// H stages, with the rate bounds (1 rad/s², 0.5 m/s²) or not.
struct IpoptProblem {
  std::vector<double> L = std::vector<double>(3, 0.25);
  UnicycleReference ref = sim1_reference();
  FullReference full{ref, L};
  OcpParameters p;
  Ocp ocp;
  mutable StageCache cache;
  Vector q;
  IpoptProblem(int stages, bool rates) : p(parameters(stages, rates)), ocp(L, p), q(full.at(5.0).q) {
    q[3] += 0.2;
    q[4] += 0.15;
  }
  static OcpParameters parameters(int stages, bool rates) {
    OcpParameters p;
    p.stages = stages;
    if (rates) p.omega_rate_max = 1.0, p.v_rate_max = 0.5;
    return p;
  }
};

IpoptOptions with_hessian(int64_t limited_memory) {
  IpoptOptions o;
  o.hessian = limited_memory != 0 ? IpoptHessian::limited_memory : IpoptHessian::exact;
  return o;
}

/// Arguments: H, rate bounds (1) or not (0), the Hessian exact (0) or L-BFGS (1); cold from the reference.
void BM_IpoptSolve(benchmark::State& state) {
  const IpoptProblem pr(static_cast<int>(state.range(0)), state.range(1) != 0);
  const Trajectory guess = pr.ocp.initial_guess(5.0, pr.q, pr.full, pr.cache);
  const PreviousInput prev{pr.full.at(4.9).u, 0.1};  // the first input's rate against the reference's
  const IpoptOptions o = with_hessian(state.range(2));
  int iterations = 0;
  for (auto _ : state) {
    const IpoptSolution s = solve_with_ipopt(pr.ocp, guess, pr.q, o, nullptr, prev);
    iterations = s.iterations;
    benchmark::DoNotOptimize(s.cost);
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_IpoptSolve)->ArgsProduct({{10, 20}, {0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);

/// The next stage's problem (t = 5.1 s, the plant moved on under the first optimal input), exact
/// Hessian: cold from the reference (second argument 0) or from the shifted primal–dual solution (1).
void BM_IpoptNextStage(benchmark::State& state) {
  const IpoptProblem pr(static_cast<int>(state.range(0)), false);
  const IpoptSolution first = solve_with_ipopt(pr.ocp, pr.ocp.initial_guess(5.0, pr.q, pr.full, pr.cache), pr.q);
  const Vector q1 = rk4_step(pr.ocp.model(), pr.q, first.z.u.col(0), 0.1, 4);
  const bool warm = state.range(1) != 0;
  const Trajectory guess =
      warm ? pr.ocp.shifted(first.z, 5.1, pr.full, pr.cache) : pr.ocp.initial_guess(5.1, q1, pr.full, pr.cache);
  const IpoptMultipliers duals = shifted(first.multipliers, pr.ocp.state_size(), pr.p.stages, 1);
  int iterations = 0;
  for (auto _ : state) {
    const IpoptSolution s = solve_with_ipopt(pr.ocp, guess, q1, {}, warm ? &duals : nullptr);
    iterations = s.iterations;
    benchmark::DoNotOptimize(s.cost);
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_IpoptNextStage)->ArgsProduct({{10, 20}, {0, 1}})->Unit(benchmark::kMillisecond);

/// One stage's ∇²(λᵀF) (Δ = 0.1 s, 2 substeps) at N trailers: what eval_h costs per stage.
void BM_StageHessian(benchmark::State& state) {
  const FullModel m(std::vector<double>(static_cast<size_t>(state.range(0)), 0.25));
  const int n = m.state_size();
  const Vector x = Vector::Constant(n, 0.2), lambda = Vector::Constant(n, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(rk4_step_weighted_hessian(m, x, Input(0.3, -0.2), 0.1, 2, lambda));
}
BENCHMARK(BM_StageHessian)->Arg(3)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace
