// A whole 60-s Sim1 run (configs/paper/sim1.yaml) through the framework, versus the same equations
// written as one plain loop in this file (docs/performance.md).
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
// The plain loop: standard 3-trailer kinematics (2), RK4 with `substeps` steps per sample and
// zero-order hold, VFO (24)–(26) with the Atan2c branch logic, SCM_3 … SCM_1 (23), (8), (11), and
// the ramp-invariant filtered β̇ y_k = a y_{k−1} + (1 − a)/h (u_k − u_{k−1}) with a = e^{−h/T_F}
// computed once. No virtual calls, no plugins, no heap in the loop. The reference unicycle is
// integrated alongside in the same RK4 (state z = e^{iθ_t}, x_t, y_t; sin(bτ + φ) of ω_t by a
// rotation recurrence on the RK4 stage grid, re-synchronised every second), θ_t in closed form.
// The feasible β_t of the CSV rows comes from a 4-coefficient Taylor chain written here.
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
#include "ntrailer/unicycle_reference.hpp"

#ifndef NTRAILER_SIM1_CONFIG
#error "NTRAILER_SIM1_CONFIG must name configs/paper/sim1.yaml"
#endif

namespace {

using namespace ntrailer;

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

struct Outcome {
  std::string status;
  double e_norm_final = 0.0;
  double e_norm_tail_max = 0.0;
  double e_beta_norm_final = 0.0;
  double max_abs_beta = 0.0;
  long rows = 0;
  long steps = 0;
};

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

constexpr int N = 3;

struct PlainParams {
  double L[N], k[N];
  double ka, kp, TF;
  double w_c, w_a, w_b, w_phi;  // ω_t = c + a sin(bτ + φ)
  double v;                     // v_t (constant)
  double th0, x0, y0;           // reference start
  double q0[N + 3];
  double h;
  int substeps;
  double horizon, log_period, jackknife, divergence;
};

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

struct Atan2cMem {
  double last = 0.0;
  bool init = false;
};

/// Atan2c: the branch of atan2(y, x) nearest the previous output (first call: nearest `anchor0`);
/// (0, 0) holds the previous value (Remark 1).
inline double atan2c(double y, double x, Atan2cMem& m, double anchor0) {
  constexpr double pi = std::numbers::pi, two_pi = 2.0 * std::numbers::pi;
  const double anchor = m.init ? m.last : anchor0;
  double out = anchor;
  if (y != 0.0 || x != 0.0) {
    double d = std::atan2(y, x) - anchor;
    while (d > pi) d -= two_pi;
    while (d <= -pi) d += two_pi;
    out = anchor + d;
  }
  m.last = out;
  m.init = true;
  return out;
}

/// A truncated Taylor series with at most 4 coefficients (order ≤ 3 = N): enough for β_t by
/// flatness on 3 trailers. Only for the CSV rows (once per log period).
struct J {
  double c[4] = {0, 0, 0, 0};
  int n = 0;
};
J jadd(const J& a, const J& b) { J r; r.n = std::min(a.n, b.n); for (int k = 0; k <= r.n; ++k) r.c[k] = a.c[k] + b.c[k]; return r; }
J jsub(const J& a, const J& b) { J r; r.n = std::min(a.n, b.n); for (int k = 0; k <= r.n; ++k) r.c[k] = a.c[k] - b.c[k]; return r; }
J jscale(const J& a, double s) { J r = a; for (int k = 0; k <= r.n; ++k) r.c[k] *= s; return r; }
J jmul(const J& a, const J& b) {
  J r; r.n = std::min(a.n, b.n);
  for (int k = 0; k <= r.n; ++k) for (int j = 0; j <= k; ++j) r.c[k] += a.c[j] * b.c[k - j];
  return r;
}
J jdiv(const J& a, const J& b) {
  J r; r.n = std::min(a.n, b.n);
  for (int k = 0; k <= r.n; ++k) {
    double s = a.c[k];
    for (int j = 1; j <= k; ++j) s -= b.c[j] * r.c[k - j];
    r.c[k] = s / b.c[0];
  }
  return r;
}
J jsqrt(const J& a) {
  J r; r.n = a.n; r.c[0] = std::sqrt(a.c[0]);
  for (int k = 1; k <= a.n; ++k) {
    double s = a.c[k];
    for (int j = 1; j < k; ++j) s -= r.c[j] * r.c[k - j];
    r.c[k] = s / (2.0 * r.c[0]);
  }
  return r;
}
J jtrunc(const J& a, int n) { J r = a; r.n = n; for (int k = n + 1; k < 4; ++k) r.c[k] = 0.0; return r; }
J jdiff(const J& a) { J r; r.n = a.n > 0 ? a.n - 1 : 0; for (int k = 0; k + 1 <= a.n; ++k) r.c[k] = (k + 1) * a.c[k + 1]; return r; }
J jatan2(const J& y, const J& x) {
  J r; r.n = std::min(y.n, x.n); r.c[0] = std::atan2(y.c[0], x.c[0]);
  if (r.n == 0) return r;
  const J yt = jtrunc(y, r.n - 1), xt = jtrunc(x, r.n - 1);
  const J d = jdiv(jsub(jmul(xt, jdiff(y)), jmul(yt, jdiff(x))), jadd(jmul(xt, xt), jmul(yt, yt)));
  for (int k = 1; k <= r.n; ++k) r.c[k] = d.c[k - 1] / k;
  return r;
}

/// β_t1 … β_t3 by flatness at t (feasible_reference.hpp), from S = sin(bt + φ), C = cos(bt + φ).
void feasible_beta(const PlainParams& p, double sigma, double S, double C, double beta_t[N]) {
  J w; w.n = N;
  const double b = p.w_b, a = p.w_a;
  w.c[0] = p.w_c + a * S;  // d^k/dt^k sin = b^k sin(· + kπ/2), over k!
  w.c[1] = a * b * C;
  w.c[2] = -a * b * b * S / 2.0;
  w.c[3] = -a * b * b * b * C / 6.0;
  J v; v.n = N; v.c[0] = p.v;
  for (int i = N; i >= 1; --i) {
    const double Li = p.L[i - 1];
    const J beta = jatan2(jscale(w, sigma * Li), jscale(v, sigma));
    const J v_prev = jscale(jsqrt(jadd(jmul(v, v), jscale(jmul(w, w), Li * Li))), sigma);
    const J w_prev = jadd(jtrunc(w, beta.n - 1), jdiff(beta));
    beta_t[i - 1] = beta.c[0];
    v = jtrunc(v_prev, w_prev.n);
    w = w_prev;
  }
}

Outcome plain_run(const PlainParams& p, std::string* csv) {
  const double sigma = p.v < 0.0 ? -1.0 : 1.0;
  const double h = p.h, dt = h / p.substeps, half = 0.5 * dt;
  const long steps = std::lround(p.horizon / h);
  const long log_every = std::max(1L, std::lround(p.log_period / h));
  const long resync_every = std::max(1L, std::lround(1.0 / h));
  const double tail_from = 0.75 * p.horizon;
  const double a_f = std::exp(-h / p.TF), g_f = (1.0 - a_f) / h;  // ramp-invariant filter
  const double invL[N] = {1.0 / p.L[0], 1.0 / p.L[1], 1.0 / p.L[2]};
  const double wa = p.w_a, wb = p.w_b, wc = p.w_c, vt = p.v, kp = p.kp;
  const double cd = std::cos(wb * half), sd = std::sin(wb * half);  // rotation by b·dt/2

  // Plant q = [β1 β2 β3 θ x y] and reference r = [cos θ_t, sin θ_t, x_t, y_t], integrated together.
  double q[N + 3], r[4] = {std::cos(p.th0), std::sin(p.th0), p.x0, p.y0};
  for (int i = 0; i < N + 3; ++i) q[i] = p.q0[i];
  double S = 0.0, C = 1.0;  // sin, cos of bτ + φ at the current time
  Atan2cMem mem_a, mem_b[N];
  double y_f[N] = {0, 0, 0}, u_f[N] = {0, 0, 0};
  double u_w = 0.0, u_v = 0.0;
  double beta_d[N] = {0, 0, 0};

  if (csv) {
    csv->clear();
    *csv += csv_header(N);
  }
  Outcome o;
  o.status = "ok";
  double t = 0.0, e_norm = 0.0;

  // q̇ = f(q, u) (2), (9), (1) and the reference unicycle ż = iω_t z, ẋ_t = v_t Re z, ẏ_t = v_t Im z.
  auto f = [&](const double* x, const double* z, double w_t, double* dx, double* dz) {
    const double s1 = std::sin(x[0]), c1 = std::cos(x[0]);
    const double s2 = std::sin(x[1]), c2 = std::cos(x[1]);
    const double s3 = std::sin(x[2]), c3 = std::cos(x[2]);
    const double w1 = u_v * s1 * invL[0], v1 = u_v * c1;
    const double w2 = v1 * s2 * invL[1], v2 = v1 * c2;
    const double w3 = v2 * s3 * invL[2], v3 = v2 * c3;
    dx[0] = u_w - w1;
    dx[1] = w1 - w2;
    dx[2] = w2 - w3;
    dx[3] = w3;
    dx[4] = v3 * std::cos(x[3]);
    dx[5] = v3 * std::sin(x[3]);
    dz[0] = -w_t * z[1];
    dz[1] = w_t * z[0];
    dz[2] = vt * z[0];
    dz[3] = vt * z[1];
  };

  for (long k = 0;; ++k) {
    t = k * h;
    if (k % resync_every == 0) {
      S = std::sin(wb * t + p.w_phi);
      C = std::cos(wb * t + p.w_phi);
    }
    // Reference sample: θ_t closed form, x_t, y_t integrated, derivatives from the unicycle.
    const double w_t = wc + wa * S;
    const double th_t = p.th0 + (wb == 0.0 ? (wc + wa * std::sin(p.w_phi)) * t
                                           : wc * t + wa / wb * (std::cos(p.w_phi) - C));
    const double ct = r[0], st = r[1];
    const double xt = r[2], yt = r[3];
    const double dxt = vt * ct, dyt = vt * st;
    const double ddxt = -vt * w_t * st, ddyt = vt * w_t * ct;

    const double e_th = th_t - q[N], e_x = xt - q[N + 1], e_y = yt - q[N + 2];
    e_norm = std::sqrt(e_th * e_th + e_x * e_x + e_y * e_y);
    bool finite = std::isfinite(e_norm);
    for (double x : q) finite = finite && std::isfinite(x);
    if (!finite) { o.status = "non-finite state"; break; }
    for (int i = 0; i < N; ++i) o.max_abs_beta = std::max(o.max_abs_beta, std::abs(q[i]));
    if (t >= tail_from - 1e-12) o.e_norm_tail_max = std::max(o.e_norm_tail_max, e_norm);
    bool stop = false;
    for (int i = 0; i < N; ++i) stop = stop || std::abs(q[i]) > p.jackknife;
    if (stop) { o.status = "jack-knife"; break; }
    if (e_norm > p.divergence) { o.status = "diverged"; break; }

    // Controller sample. VFO (24)–(26):
    const double th = q[N], c = std::cos(th), s = std::sin(th);
    const double hx = kp * (xt - q[N + 1]) + dxt, hy = kp * (yt - q[N + 2]) + dyt;
    double v_d = hx * c + hy * s;
    const double dhx = kp * (dxt - v_d * c) + ddxt, dhy = kp * (dyt - v_d * s) + ddyt;
    const double theta_a = atan2c(sigma * hy, sigma * hx, mem_a, th);
    double w_d = p.ka * (theta_a - th) + (dhy * hx - hy * dhx) / (hx * hx + hy * hy);
    // SCM_3 … SCM_1: (23), (8), filtered β̇, (11).
    for (int i = N; i >= 1; --i) {
      const double b = q[i - 1], Li = p.L[i - 1];
      const double v_prev = sigma * std::abs(Li * w_d * std::sin(b) + v_d * std::cos(b));
      const double bd = atan2c(Li * w_d * v_prev, v_d * v_prev, mem_b[i - 1], b);
      const double bdot = k == 0 ? 0.0 : a_f * y_f[i - 1] + g_f * (bd - u_f[i - 1]);
      y_f[i - 1] = bdot;
      u_f[i - 1] = bd;
      beta_d[i - 1] = bd;
      w_d = p.k[i - 1] * (bd - b) + bdot + w_d;
      v_d = v_prev;
    }
    u_w = w_d;
    u_v = v_d;
    if (!std::isfinite(u_w) || !std::isfinite(u_v)) { o.status = "non-finite control input"; break; }
    if (csv && (k % log_every == 0 || k == steps)) {
      double beta_t[N];
      feasible_beta(p, sigma, S, C, beta_t);
      append_row(*csv, t, q, Posture<double>{th_t, xt, yt}, beta_t, Posture<double>{e_th, e_x, e_y}, u_w, u_v,
                 beta_d);
      ++o.rows;
    }
    if (k == steps) break;

    // Plant and reference between samples: RK4, `substeps` steps, u held.
    for (int j = 0; j < p.substeps; ++j) {
      const double S1 = S * cd + C * sd, C1 = C * cd - S * sd;     // τ + dt/2
      const double S2 = S1 * cd + C1 * sd, C2 = C1 * cd - S1 * sd;  // τ + dt
      const double w0 = wc + wa * S, w1 = wc + wa * S1, w2 = wc + wa * S2;
      double k1[N + 3], k2[N + 3], k3[N + 3], k4[N + 3], tmp[N + 3];
      double l1[4], l2[4], l3[4], l4[4], tz[4];
      f(q, r, w0, k1, l1);
      for (int i = 0; i < N + 3; ++i) tmp[i] = q[i] + half * k1[i];
      for (int i = 0; i < 4; ++i) tz[i] = r[i] + half * l1[i];
      f(tmp, tz, w1, k2, l2);
      for (int i = 0; i < N + 3; ++i) tmp[i] = q[i] + half * k2[i];
      for (int i = 0; i < 4; ++i) tz[i] = r[i] + half * l2[i];
      f(tmp, tz, w1, k3, l3);
      for (int i = 0; i < N + 3; ++i) tmp[i] = q[i] + dt * k3[i];
      for (int i = 0; i < 4; ++i) tz[i] = r[i] + dt * l3[i];
      f(tmp, tz, w2, k4, l4);
      for (int i = 0; i < N + 3; ++i) q[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      for (int i = 0; i < 4; ++i) r[i] += dt / 6.0 * (l1[i] + 2.0 * l2[i] + 2.0 * l3[i] + l4[i]);
      S = S2;
      C = C2;
    }
    ++o.steps;
  }
  o.e_norm_final = e_norm;
  {
    const double S_end = std::sin(wb * t + p.w_phi), C_end = std::cos(wb * t + p.w_phi);
    double beta_t[N], s2 = 0.0;
    feasible_beta(p, sigma, S_end, C_end, beta_t);
    for (int i = 0; i < N; ++i) s2 += (beta_t[i] - q[i]) * (beta_t[i] - q[i]);
    o.e_beta_norm_final = std::sqrt(s2);
  }
  return o;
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
