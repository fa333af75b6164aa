// The whole-vehicle baselines (controllers/, docs/baselines.md): one NMPC real-time iteration at
// N = 1, 3, 5 trailers and H = 20, 40, 80 stages (Δ = 0.1 s; shift, linearisation, the
// interior-point QP in its condensed (third argument 0) or stage-wise Riccati form (1), and the
// terminal LQ recursion — what one 20 ms update costs), the TV-LQR gain
// update and its per-sample law, and Ipopt's converged solve of a short horizon. The closed loop
// runs on the nominal model along the Sim1 reference from 2 cm beside it (typical QP work).
#include <benchmark/benchmark.h>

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

void BM_NmpcRtiStep(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const std::vector<double> L(N, 0.25);
  const UnicycleReference ref = sim1_reference();
  const FullReference full(ref, L);
  NmpcParameters p;
  p.ocp.stages = static_cast<int>(state.range(1));
  p.ocp.qp_form = state.range(2) ? QpForm::riccati : QpForm::condensed;
  p.update_period = p.ocp.stage_dt;
  const NmpcController c(L, p);
  NmpcController::State s = c.make_state();
  Vector q = near(full);
  double t = 0.0;
  c.step(s, t, q, full);  // the first update builds the terminal recursion's cache
  for (auto _ : state) {
    state.PauseTiming();
    q = rk4_step(c.ocp().model(), q, s.held, p.update_period, 4);
    t += p.update_period;
    state.ResumeTiming();
    benchmark::DoNotOptimize(c.step(s, t, q, full));
  }
  state.counters["qp_iterations"] = benchmark::Counter(double(s.qp_iterations) / double(s.updates));
}
BENCHMARK(BM_NmpcRtiStep)->ArgsProduct({{1, 3, 5}, {20, 40, 80}, {0, 1}})->Unit(benchmark::kMicrosecond);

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

void BM_IpoptSolve(benchmark::State& state) {
  const std::vector<double> L(3, 0.25);
  const UnicycleReference ref = sim1_reference();
  const FullReference full(ref, L);
  OcpParameters p;
  p.stages = static_cast<int>(state.range(0));
  const Ocp ocp(L, p);
  StageCache cache;
  Vector q = full.at(5.0).q;
  q[3] += 0.2;
  q[4] += 0.15;
  const Trajectory guess = ocp.initial_guess(5.0, q, full, cache);
  int iterations = 0;
  for (auto _ : state) {
    const IpoptSolution s = solve_with_ipopt(ocp, guess, q);
    iterations = s.iterations;
    benchmark::DoNotOptimize(s.cost);
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_IpoptSolve)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace
