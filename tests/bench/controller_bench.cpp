// One sample of the cascade controller (LTPT = vfo plugin, β̇ = filtered plugin in every SCM) and
// one evaluation of the plant derivative, at N = 1, 3, 10, 30 trailers (docs/performance.md).
//
// The plugins are loaded exactly as `ntrailer run` loads them: PluginRegistry() with no extra path
// finds build/lib/ntrailer/plugins next to libntrailer_plugins. Every benchmark runs on a ring of
// 1000 states near the Sim1 reference (1 s of it, 1 ms apart), so the Atan2c branches, the filter
// and the trigonometry see realistic, changing arguments; time advances by h = 1 ms per step so
// the filtered estimator really filters (h > 0).
//
// BM_ControllerStepExact: the same step with the exact β̇ (analytic plugin) in every module;
// BM_ControllerStepRatio: the two alternated, their ratio.
//
// Items/s = controller steps (or plant derivatives) per second. Step cost vs N: see
// tests/bench/analyse.py (least-squares fit t(N) = a + b·N over the medians).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "ntrailer/cascade_controller.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/plugin_registry.hpp"
#include "ntrailer/unicycle_reference.hpp"

namespace {

using namespace ntrailer;

constexpr double kH = 1e-3;      // controller period [s]
constexpr int kRing = 1000;      // states in the ring
constexpr double kT0 = 10.0;     // first sample time on the Sim1 reference [s]
constexpr double kL = 0.25;      // every L_i [m]

// The Sim1 reference: ω_t = 0.15(1 + sin 0.3τ), v_t = −0.2, start (π/2, −1, 0).
const UnicycleReference& sim1_reference() {
  static const UnicycleReference ref(Profile{0.15, 0.15, 0.3, 0.0}, Profile{-0.2, 0.0, 0.0, 0.0},
                                     Posture<double>{std::numbers::pi / 2, -1.0, 0.0}, kT0 + 2.0);
  return ref;
}

/// Gains k_1 … k_N: 50 → 5 geometrically (the paper's k_1 = 50 … k_3 = 5 spread over N).
std::vector<double> gains(int N) {
  std::vector<double> k(N, 5.0);
  for (int i = 0; i < N && N > 1; ++i) k[i] = 50.0 * std::pow(5.0 / 50.0, double(i) / (N - 1));
  return k;
}

/// One controller input: the measured q and the reference sample at t.
struct Sample {
  double t;
  std::vector<double> q;
  ReferenceSample<double> ref;
};

/// A state near the reference at t: the joint angles of the quasi-static chain
/// (β_ti = atan2(σLω_ti, σv_ti), v_t,i−1 = σ√(v_ti² + L²ω_ti²), ω_t,i−1 ≈ ω_ti; exact on circles and
/// close to the feasible β_t for the slowly varying Sim1 ω_t), offset by a few mrad, and the
/// last-trailer posture 1 cm / 10 mrad off q̄_t.
std::vector<Sample> ring(int N) {
  const UnicycleReference& r = sim1_reference();
  const double sigma = r.sigma();
  std::vector<Sample> out;
  out.reserve(kRing);
  for (int k = 0; k < kRing; ++k) {
    Sample s;
    s.t = kT0 + k * kH;
    s.ref = r.sample(s.t);
    s.q.assign(N + 3, 0.0);
    double w = s.ref.omega, v = s.ref.v;
    for (int i = N; i >= 1; --i) {
      s.q[i - 1] = std::atan2(sigma * kL * w, sigma * v) + 0.003 * ((i % 2) ? 1.0 : -1.0);
      v = sigma * std::sqrt(v * v + kL * kL * w * w);
    }
    s.q[N] = s.ref.q.theta + 0.01;
    s.q[N + 1] = s.ref.q.x + 0.01;
    s.q[N + 2] = s.ref.q.y - 0.01;
    out.push_back(std::move(s));
  }
  return out;
}

PluginRegistry& registry() {
  static PluginRegistry r;  // finds build/lib/ntrailer/plugins
  return r;
}

/// The vfo tracker and N estimators (default: filtered), loaded as plugins with their default
/// parameters (k_a = 2, k_p = 1; T_F = 0.05 s, ramp-invariant), as in configs/paper/sim1.yaml.
std::unique_ptr<CascadeController> make_controller(int N, const std::string& estimator = "filtered") {
  static const auto vfo = registry().load<Tracker>("vfo");
  const auto filtered = registry().load<BetaDotEstimator>(estimator);
  const ParameterValues vfo_params = resolve_parameters(vfo->descriptor->parameters, {}, "tracker");
  const ParameterValues filt_params = resolve_parameters(filtered->descriptor->parameters, {}, "estimator");
  ControllerModel m;
  const std::vector<double> k = gains(N);
  for (int i = 0; i < N; ++i) m.modules.push_back({kL, k[i]});
  m.folding_avoidance = true;
  m.sigma = sim1_reference().sigma();
  std::vector<std::shared_ptr<const BetaDotEstimator>> est;
  for (int i = 0; i < N; ++i) est.push_back(PluginRegistry::make<BetaDotEstimator>(filtered, filt_params));
  return std::make_unique<CascadeController>(m, PluginRegistry::make<Tracker>(vfo, vfo_params), std::move(est));
}

void BM_ControllerStep(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  std::unique_ptr<CascadeController> ctl;
  try {
    ctl = make_controller(N);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const std::vector<Sample> samples = ring(N);
  const auto cs = ctl->make_state();
  // Warm up: a first step (h = 0, estimator reset) outside the timing.
  ControlOutput u = ctl->step(*cs, {samples[0].t, samples[0].q, samples[0].ref});
  long k = 1;
  for (auto _ : state) {
    const Sample& s = samples[k % kRing];
    u = ctl->step(*cs, {kT0 + k * kH, s.q, s.ref});
    benchmark::DoNotOptimize(std::as_const(u.omega0));  // const: see sim1_bench.cpp
    benchmark::DoNotOptimize(std::as_const(u.v0));
    ++k;
  }
  if (!std::isfinite(u.omega0) || !std::isfinite(u.v0)) state.SkipWithError("non-finite controller output");
  state.SetItemsProcessed(state.iterations());
  state.counters["N"] = N;
}
BENCHMARK(BM_ControllerStep)->ArgName("N")->Arg(1)->Arg(3)->Arg(10)->Arg(30);

// The same step with the exact β̇ (analytic plugin, Lie derivative by jets) in every module: the
// controller pushes jets of order N through the tracker and the chain. The reference jets are
// precomputed (simulate() computes them once per sample: Component/ReferenceSampleJet).
void BM_ControllerStepExact(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  std::unique_ptr<CascadeController> ctl;
  try {
    ctl = make_controller(N, "analytic");
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const std::vector<Sample> samples = ring(N);
  std::vector<ReferenceSample<Jet>> jets;
  jets.reserve(kRing);
  for (const Sample& s : samples) jets.push_back(sim1_reference().sample_jet(s.t, ctl->lie_order()));
  const auto cs = ctl->make_state();
  ControlOutput u = ctl->step(*cs, {samples[0].t, samples[0].q, samples[0].ref, &jets[0]});
  long k = 1;
  for (auto _ : state) {
    const long i = k % kRing;
    u = ctl->step(*cs, {kT0 + k * kH, samples[i].q, samples[i].ref, &jets[i]});
    benchmark::DoNotOptimize(std::as_const(u.omega0));
    ++k;
  }
  if (!std::isfinite(u.omega0) || !std::isfinite(u.v0)) state.SkipWithError("non-finite controller output");
  state.SetItemsProcessed(state.iterations());
  state.counters["N"] = N;
  state.counters["jet_order"] = ctl->lie_order();
}
BENCHMARK(BM_ControllerStepExact)->ArgName("N")->Arg(1)->Arg(3)->Arg(10);

// Exact over filtered at the same N, the ratio to quote: 1000 filtered steps and 1000 exact steps
// alternated in each iteration, each timed by the thread's CPU clock (the machine's speed drifts
// between separate benchmarks). Counters: filtered_ns, exact_ns per step and exact_over_filtered.
double thread_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_ControllerStepRatio(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  std::unique_ptr<CascadeController> filtered, exact;
  try {
    filtered = make_controller(N);
    exact = make_controller(N, "analytic");
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const std::vector<Sample> samples = ring(N);
  std::vector<ReferenceSample<Jet>> jets;
  for (const Sample& s : samples) jets.push_back(sim1_reference().sample_jet(s.t, exact->lie_order()));
  const auto fs = filtered->make_state(), es = exact->make_state();
  ControlOutput uf = filtered->step(*fs, {samples[0].t, samples[0].q, samples[0].ref});
  ControlOutput ue = exact->step(*es, {samples[0].t, samples[0].q, samples[0].ref, &jets[0]});
  double tf = 0.0, te = 0.0;
  long k = 1;
  for (auto _ : state) {
    const double t0 = thread_cpu_seconds();
    for (int j = 0; j < kRing; ++j) {
      const long i = (k + j) % kRing;
      uf = filtered->step(*fs, {kT0 + (k + j) * kH, samples[i].q, samples[i].ref});
      benchmark::DoNotOptimize(std::as_const(uf.omega0));
    }
    const double t1 = thread_cpu_seconds();
    for (int j = 0; j < kRing; ++j) {
      const long i = (k + j) % kRing;
      ue = exact->step(*es, {kT0 + (k + j) * kH, samples[i].q, samples[i].ref, &jets[i]});
      benchmark::DoNotOptimize(std::as_const(ue.omega0));
    }
    const double t2 = thread_cpu_seconds();
    tf += t1 - t0;
    te += t2 - t1;
    k += kRing;
  }
  if (!std::isfinite(ue.omega0) || !std::isfinite(uf.omega0)) state.SkipWithError("non-finite controller output");
  const double steps = static_cast<double>(state.iterations()) * kRing;
  state.counters["filtered_ns"] = 1e9 * tf / steps;
  state.counters["exact_ns"] = 1e9 * te / steps;
  state.counters["exact_over_filtered"] = te / tf;
}
BENCHMARK(BM_ControllerStepRatio)->ArgName("N")->Arg(1)->Arg(3)->Arg(10);

void BM_ReferenceSampleJet(benchmark::State& state) {  // per sample when an estimator needs jets
  const int order = static_cast<int>(state.range(0));
  double t = kT0;
  for (auto _ : state) {
    ReferenceSample<Jet> s = sim1_reference().sample_jet(t, order);
    benchmark::DoNotOptimize(s);
    t += kH;
    if (t > kT0 + 1.0) t = kT0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ReferenceSampleJet)->Name("Component/ReferenceSampleJet")->ArgName("order")->Arg(1)->Arg(3)->Arg(10);

void BM_PlantDerivative(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const StandardNTrailer plant(std::vector<double>(N, kL));
  const Plant& p = plant;  // through the base, as the simulator calls it
  const std::vector<Sample> samples = ring(N);
  std::vector<double> dq(N + 3);
  const double omega0 = 0.2, v0 = -0.3;
  long k = 0;
  for (auto _ : state) {
    p.derivative(samples[k % kRing].q, omega0, v0, dq);
    benchmark::DoNotOptimize(dq.data());
    benchmark::ClobberMemory();
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["N"] = N;
}
BENCHMARK(BM_PlantDerivative)->ArgName("N")->Arg(1)->Arg(3)->Arg(10)->Arg(30);

// One controller period of the plant (h = 1 ms as in Sim1, 4 RK4 substeps, u_0 held): the standard
// N-trailer's kernel (rk4_kernel.hpp), or with generic = 1 the odeint path through derivative().
void BM_PlantRk4(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const bool generic = state.range(1) != 0;
  const StandardNTrailer plant(std::vector<double>(N, kL));
  const std::vector<Sample> samples = ring(N);
  std::vector<double> q(N + 3);
  long k = 0;
  for (auto _ : state) {
    const std::vector<double>& from = samples[k % kRing].q;
    std::copy(from.begin(), from.end(), q.begin());
    if (generic)
      plant.Plant::rk4(q, 0.2, -0.3, kH / 4, 4);
    else
      plant.rk4(q, 0.2, -0.3, kH / 4, 4);
    benchmark::DoNotOptimize(q.data());
    benchmark::ClobberMemory();
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["N"] = N;
}
BENCHMARK(BM_PlantRk4)->ArgNames({"N", "generic"})->ArgsProduct({{1, 2, 3, 5, 8, 10, 16, 24, 32, 48, 64}, {0, 1}});

}  // namespace
