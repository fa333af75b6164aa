// A whole 60-s Sim1 run (configs/paper/sim1.yaml) through the framework, versus the same equations
// written as one plain loop (plain_sim1.hpp; docs/performance.md).
//
//   Sim1/Framework/CsvLog  load_config + instantiate + simulate with a sink that formats the CSV row
//                          of RunOutput::record into a string every log period (10 ms): what
//                          `ntrailer run` does, minus the disk.
//   Sim1/Plain/CsvLog      the plain loop, producing the same rows (same columns, same format).
//   Sim1/Framework/NoLog   simulate() alone (setup outside the timing), no sink.
//   Sim1/Plain/NoLog       the plain loop without logging.
//   Sim1/Ratio/{CsvLog,NoLog}  framework and plain runs alternated in one benchmark (thread CPU
//                          time): counter framework_over_plain, robust against changing load.
//   Sim1/Setup             load_config + instantiate alone.
//   Component/*            per-sample / per-row pieces of simulate() and of the logging sink
//                          (reference sample, feasible β_t, CSV row with std::to_chars or "%.17g").
//
// The plain loop (plain_sim1.hpp): the same equations hand-inlined for N = 3, with its parameters
// read here from the same config.
//
// Before the first Sim1 benchmark both are run once and compared; the program aborts with a
// message if the plain loop does not reproduce the framework (final ‖ē‖ within 3 %, tail max
// ‖ē‖ over 45–60 s within 3 % of each other and both in [1.5e-5, 4e-5], the ~2.5e-5 of
// shared/notes/mathematics.md, same number of CSV rows).
//
// Doubles are only handed to DoNotOptimize as const lvalues (std::as_const): with GCC 12 and Google
// Benchmark 1.7.1 the non-const overload's "+m,r" constraint made a RunSummary::e_norm_final read
// back as garbage after the loop.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "config.hpp"
#include "csv.hpp"
#include "run_output.hpp"
#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/simulator.hpp"
#include "plain_sim1.hpp"
#include "ntrailer/unicycle_reference.hpp"

#ifndef NTRAILER_SIM1_CONFIG
#error "NTRAILER_SIM1_CONFIG must name configs/paper/sim1.yaml"
#endif

namespace {

using namespace ntrailer;
using namespace ntrailer::plain;

// --------------------------------------------------------------------------------------------
// CSV rows: the columns and number format of RunOutput::record (app/results/run_output.cpp), into
// a string. Used by both sinks, so both pay the same formatting cost: the shortest round trip of
// the CSV writer (app/results/csv.hpp).

void append_number(std::string& out, double x) { append_shortest(out, x); }

void append_row(std::string& out, double t, std::span<const double> q, const Posture<double>& ref,
                std::span<const double> beta_t, const Posture<double>& e, double omega0, double v0,
                std::span<const double> beta_d) {
  append_number(out, t);
  for (double x : q) out += ',', append_number(out, x);
  for (double x : {ref.theta, ref.x, ref.y}) out += ',', append_number(out, x);
  for (double x : beta_t) out += ',', append_number(out, x);
  const double en = std::sqrt(e.theta * e.theta + e.x * e.x + e.y * e.y);
  for (double x : {e.theta, e.x, e.y, en, omega0, v0}) out += ',', append_number(out, x);
  for (double x : beta_d) out += ',', append_number(out, x);
  out += '\n';
}

std::string csv_header(int N) {
  CsvWriter header;  // the columns of timeseries.csv, from the one place that declares them
  header.row(timeseries_columns(N));
  return header.str();
}

constexpr std::size_t kCsvReserve = 4u << 20;  // ~6000 rows × ~500 characters

// --------------------------------------------------------------------------------------------
// The framework run.

Outcome framework_run(bool with_log, std::string* csv) {
  const Config cfg = load_config(NTRAILER_SIM1_CONFIG, {}, {});
  const RunSetup setup = instantiate(cfg);
  Outcome o;
  RunSummary s;
  if (with_log) {
    csv->clear();
    *csv += csv_header(cfg.trailers());
    s = simulate(setup.loop(), [&](const LogRecord& r) {
      append_row(*csv, r.t, r.q, r.ref, r.beta_t, r.e, r.omega0, r.v0, r.beta_d);
      ++o.rows;
    });
  } else {
    s = simulate(setup.loop());
  }
  o.status = s.status;
  o.e_norm_final = s.e_norm_final;
  o.e_norm_tail_max = s.e_norm_tail_max.value_or(-1.0);
  o.e_beta_norm_final = s.e_beta_norm_final;
  o.max_abs_beta = s.max_abs_beta;
  o.steps = s.steps;
  return o;
}

// --------------------------------------------------------------------------------------------
// The plain loop.

/// Reads the parameters of the plain loop from the same config (once, outside the timing) and
/// checks that the config is one the plain loop implements.
PlainParams plain_params() {
  const Config c = load_config(NTRAILER_SIM1_CONFIG, {}, {});
  auto require = [](bool ok, const char* what) {
    if (!ok) {
      std::fprintf(stderr, "sim1_bench: the plain loop does not implement this config: %s\n", what);
      std::abort();
    }
  };
  require(c.trailers() == N, "N == 3");
  require(c.plant_model == "standard", "standard plant");
  require(c.tracker.plugin->descriptor->name == "vfo", "vfo tracker");
  require(c.folding_avoidance, "folding avoidance (23)");
  require(c.v_t.a == 0.0 && c.v_t.c != 0.0, "constant v_t");
  require(c.simulation.integrator == Integrator::Rk4, "rk4");
  require(!c.noise.enabled(), "no noise");
  PlainParams p{};
  for (int i = 0; i < N; ++i) {
    require(c.estimators[i].plugin->descriptor->name == "filtered", "filtered estimators");
    require(c.estimators[i].params.text("discretisation") == "exact", "ramp-invariant filter");
    p.L[i] = c.model_lengths[i];
    require(c.model_lengths[i] == c.lengths[i], "controller lengths = plant lengths");
    p.k[i] = c.gains[i];
  }
  p.TF = c.estimators[0].params.real("T_F");
  for (int i = 1; i < N; ++i) require(c.estimators[i].params.real("T_F") == p.TF, "one T_F");
  p.ka = c.tracker.params.real("k_a");
  p.kp = c.tracker.params.real("k_p");
  p.w_c = c.omega_t.c;
  p.w_a = c.omega_t.a;
  p.w_b = c.omega_t.b;
  p.w_phi = c.omega_t.phi;
  p.v = c.v_t.c;
  p.th0 = c.ref_start.theta;
  p.x0 = c.ref_start.x;
  p.y0 = c.ref_start.y;
  for (int i = 0; i < N + 3; ++i) p.q0[i] = c.q0[i];
  p.h = c.simulation.sample_period;
  p.substeps = c.simulation.substeps;
  p.horizon = c.simulation.horizon;
  p.log_period = c.simulation.log_period;
  p.jackknife = c.simulation.jackknife_limit;
  p.divergence = c.simulation.divergence_limit;
  return p;
}

/// The plain loop with the rows of RunOutput::record formatted into `csv`, or without rows.
Outcome plain_run(const PlainParams& p, std::string* csv) {
  if (!csv) return plain_loop(p, NoRows{});
  csv->clear();
  *csv += csv_header(N);
  return plain_loop(p, [csv](double t, std::span<const double> q, const Posture<double>& ref,
                             std::span<const double> beta_t, const Posture<double>& e, double w0, double v0,
                             std::span<const double> beta_d) { append_row(*csv, t, q, ref, beta_t, e, w0, v0, beta_d); });
}


// --------------------------------------------------------------------------------------------
// The check that the plain loop reproduces the framework (once, before the first Sim1 benchmark).

const PlainParams& params() {
  static const PlainParams p = plain_params();
  return p;
}

void verify_once() {
  static const bool done = [] {
    std::string a, b;
    a.reserve(kCsvReserve);
    b.reserve(kCsvReserve);
    const Outcome fw = framework_run(true, &a);
    const Outcome pl = plain_run(params(), &b);
    auto rel = [](double x, double y) { return std::abs(x - y) / std::max(std::abs(x), std::abs(y)); };
    std::fprintf(stderr,
                 "sim1_bench check: framework |e|(60) = %.6e, tail max %.6e, |e_beta|(60) = %.3e, max|beta| = %.4f, "
                 "%ld rows, status %s\n"
                 "                  plain     |e|(60) = %.6e, tail max %.6e, |e_beta|(60) = %.3e, max|beta| = %.4f, "
                 "%ld rows, status %s\n"
                 "                  relative difference: |e|(60) %.2e, tail max %.2e\n",
                 fw.e_norm_final, fw.e_norm_tail_max, fw.e_beta_norm_final, fw.max_abs_beta, fw.rows,
                 fw.status.c_str(), pl.e_norm_final, pl.e_norm_tail_max, pl.e_beta_norm_final, pl.max_abs_beta,
                 pl.rows, pl.status.c_str(), rel(fw.e_norm_final, pl.e_norm_final),
                 rel(fw.e_norm_tail_max, pl.e_norm_tail_max));
    const char* why = nullptr;
    if (fw.status != "ok" || pl.status != "ok") why = "a run ended early";
    else if (rel(fw.e_norm_final, pl.e_norm_final) > 0.03) why = "final |e| differs by more than 3 %";
    else if (rel(fw.e_norm_tail_max, pl.e_norm_tail_max) > 0.03) why = "tail max |e| differs by more than 3 %";
    else if (!(fw.e_norm_tail_max > 1.5e-5 && fw.e_norm_tail_max < 4e-5)) why = "framework tail max |e| not ~2.5e-5";
    else if (!(pl.e_norm_tail_max > 1.5e-5 && pl.e_norm_tail_max < 4e-5)) why = "plain tail max |e| not ~2.5e-5";
    else if (fw.rows != pl.rows) why = "different number of CSV rows";
    if (why) {
      std::fprintf(stderr, "sim1_bench: the plain loop does not reproduce the framework: %s\n", why);
      std::abort();
    }
    return true;
  }();
  (void)done;
}

// --------------------------------------------------------------------------------------------
// Benchmarks.

/// A whole run with the CSV rows formatted into a string, framework or plain.
template <class Run>
void sim1_with_rows(benchmark::State& state, Run run) {
  verify_once();
  std::string csv;
  csv.reserve(kCsvReserve);
  Outcome o;
  for (auto _ : state) {
    o = run(&csv);
    benchmark::DoNotOptimize(csv.data());
  }
  state.counters["e_final"] = o.e_norm_final;
  state.counters["rows"] = static_cast<double>(o.rows);
  state.counters["csv_bytes"] = static_cast<double>(csv.size());
  state.SetItemsProcessed(state.iterations() * o.steps);  // items = controller samples
}

void BM_Sim1_Framework_CsvLog(benchmark::State& state) {
  sim1_with_rows(state, [](std::string* csv) { return framework_run(true, csv); });
}

void BM_Sim1_Plain_CsvLog(benchmark::State& state) {
  sim1_with_rows(state, [](std::string* csv) { return plain_run(params(), csv); });
}

void BM_Sim1_Framework_NoLog(benchmark::State& state) {
  verify_once();
  const Config cfg = load_config(NTRAILER_SIM1_CONFIG, {}, {});
  const RunSetup setup = instantiate(cfg);
  RunSummary s;
  for (auto _ : state) {
    s = simulate(setup.loop());
    benchmark::DoNotOptimize(std::as_const(s.e_norm_final));
  }
  state.counters["e_final"] = s.e_norm_final;
  state.SetItemsProcessed(state.iterations() * s.steps);
}

void BM_Sim1_Plain_NoLog(benchmark::State& state) {
  verify_once();
  const PlainParams& p = params();
  Outcome o;
  for (auto _ : state) {
    o = plain_run(p, nullptr);
    benchmark::DoNotOptimize(std::as_const(o.e_norm_final));
  }
  state.counters["e_final"] = o.e_norm_final;
  state.SetItemsProcessed(state.iterations() * o.steps);
}

/// Framework and plain runs alternated inside one benchmark, timed by the thread's CPU clock: the
/// ratio of the two sums is robust against load that changes between separate benchmarks.
double thread_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void sim1_ratio(benchmark::State& state, bool with_log) {
  verify_once();
  const PlainParams& p = params();
  std::string csv;
  csv.reserve(kCsvReserve);
  double fw = 0.0, pl = 0.0;
  for (auto _ : state) {
    const double t0 = thread_cpu_seconds();
    const Outcome a = framework_run(with_log, &csv);
    const double t1 = thread_cpu_seconds();
    const Outcome b = plain_run(p, with_log ? &csv : nullptr);
    const double t2 = thread_cpu_seconds();
    benchmark::DoNotOptimize(std::as_const(a.e_norm_final));
    benchmark::DoNotOptimize(std::as_const(b.e_norm_final));
    fw += t1 - t0;
    pl += t2 - t1;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["framework_ms"] = 1e3 * fw / n;
  state.counters["plain_ms"] = 1e3 * pl / n;
  state.counters["framework_over_plain"] = fw / pl;
}
void BM_Sim1_Ratio_CsvLog(benchmark::State& state) { sim1_ratio(state, true); }
void BM_Sim1_Ratio_NoLog(benchmark::State& state) { sim1_ratio(state, false); }

void BM_Sim1_Setup(benchmark::State& state) {
  for (auto _ : state) {
    const Config cfg = load_config(NTRAILER_SIM1_CONFIG, {}, {});
    const RunSetup setup = instantiate(cfg);
    benchmark::DoNotOptimize(setup.controller.get());
  }
}

BENCHMARK(BM_Sim1_Framework_CsvLog)->Name("Sim1/Framework/CsvLog")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sim1_Plain_CsvLog)->Name("Sim1/Plain/CsvLog")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sim1_Framework_NoLog)->Name("Sim1/Framework/NoLog")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sim1_Plain_NoLog)->Name("Sim1/Plain/NoLog")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sim1_Ratio_CsvLog)->Name("Sim1/Ratio/CsvLog")->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sim1_Ratio_NoLog)->Name("Sim1/Ratio/NoLog")->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sim1_Setup)->Name("Sim1/Setup")->Unit(benchmark::kMicrosecond);

// Per-sample and per-row pieces of simulate() (Sim1 reference, N = 3), for the profile.

const Reference& sim1_reference() {
  static const RunSetup* setup = [] {
    static const Config cfg = load_config(NTRAILER_SIM1_CONFIG, {}, {});
    static const RunSetup s = instantiate(cfg);
    return &s;
  }();
  return *setup->reference;
}

// Once per controller sample: at an arbitrary time (from the checkpoint), and forward in time with a
// cursor as the simulator samples (from the previous sample).
void BM_ReferenceSample(benchmark::State& state) {
  const Reference& ref = sim1_reference();
  const bool forward = state.range(0) != 0;
  ReferenceCursor cursor;
  double t = 0.0;
  for (auto _ : state) {
    ReferenceSample<double> s = forward ? ref.sample(t, cursor) : ref.sample(t);
    benchmark::DoNotOptimize(s);
    t += 1e-3;
    if (t > 60.0) t = 0.0, cursor = {};
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ReferenceSample)->Name("Component/ReferenceSample")->ArgName("forward")->Arg(0)->Arg(1);

void BM_FeasibleConfiguration(benchmark::State& state) {  // once per logged row
  const Reference& ref = sim1_reference();
  const std::vector<double> L(N, 0.25);
  double t = 0.0;
  for (auto _ : state) {
    FeasibleConfiguration f = feasible_configuration(ref, L, t);
    benchmark::DoNotOptimize(f.beta.data());
    t += 1e-2;
    if (t > 60.0) t = 0.0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FeasibleConfiguration)->Name("Component/FeasibleConfiguration");

void BM_PlainFeasibleBeta(benchmark::State& state) {  // the plain loop's β_t (4-coefficient series)
  const PlainParams& p = params();
  double t = 0.0, beta_t[N];
  for (auto _ : state) {
    feasible_beta(p, -1.0, std::sin(p.w_b * t + p.w_phi), std::cos(p.w_b * t + p.w_phi), beta_t);
    benchmark::DoNotOptimize(beta_t);
    t += 1e-2;
    if (t > 60.0) t = 0.0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlainFeasibleBeta)->Name("Component/PlainFeasibleBeta");

void BM_CsvRow(benchmark::State& state) {  // once per logged row
  std::string out;
  out.reserve(1 << 16);
  const double q[N + 3] = {0.1, -0.2, 0.3, 1.2345678901234567, -0.98765432109876543, 0.5};
  const double bt[N] = {-0.1, -0.11, -0.12}, bd[N] = {0.21, 0.22, 0.23};
  double t = 0.0;
  for (auto _ : state) {
    if (out.size() > (1 << 15)) out.clear();
    append_row(out, t, q, Posture<double>{1.0, 2.0, 3.0}, bt, Posture<double>{1e-5, -2e-5, 3e-6}, 0.123, -0.2, bd);
    t += 0.01;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CsvRow)->Name("Component/CsvRow");

// The same row with "%.17g" (the format of timeseries.csv before the CSV writer's shortest round
// trip): what the switch to std::to_chars saved.
void BM_CsvRowPrintf(benchmark::State& state) {
  std::string out;
  out.reserve(1 << 16);
  const double q[N + 3] = {0.1, -0.2, 0.3, 1.2345678901234567, -0.98765432109876543, 0.5};
  const double bt[N] = {-0.1, -0.11, -0.12}, bd[N] = {0.21, 0.22, 0.23};
  auto num = [&out](double x) {
    char buf[32];
    const int n = std::snprintf(buf, sizeof buf, "%.17g", x);
    out.append(buf, static_cast<std::size_t>(n));
  };
  double t = 0.0;
  for (auto _ : state) {
    if (out.size() > (1 << 15)) out.clear();
    num(t);
    for (double x : q) out += ',', num(x);
    for (double x : {1.0, 2.0, 3.0}) out += ',', num(x);
    for (double x : bt) out += ',', num(x);
    const double e[3] = {1e-5, -2e-5, 3e-6};
    for (double x : {e[0], e[1], e[2], std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]), 0.123, -0.2}) out += ',', num(x);
    for (double x : bd) out += ',', num(x);
    out += '\n';
    t += 0.01;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CsvRowPrintf)->Name("Component/CsvRowPrintf");

}  // namespace
