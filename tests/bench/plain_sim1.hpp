// The plain Sim1 loop of the benchmarks (docs/performance.md): standard 3-trailer kinematics (2),
// RK4 with `substeps` steps per sample and zero-order hold, VFO (24)–(26) with the Atan2c branch
// logic, SCM_3 … SCM_1 (23), (8), (11), and the ramp-invariant filtered β̇
// y_k = a y_{k−1} + (1 − a)/h (u_k − u_{k−1}) with a = e^{−h/T_F} computed once. No virtual calls,
// no plugins, no heap in the loop. The reference unicycle is integrated alongside in the same RK4
// (state z = e^{iθ_t}, x_t, y_t; sin(bτ + φ) of ω_t by a rotation recurrence on the RK4 stage grid,
// re-synchronised every second), θ_t in closed form. The feasible β_t of the logged rows comes from
// a 4-coefficient Taylor chain written here.
// Shared by sim1_bench.cpp (in-process, against the framework) and sim1_bare.cpp (a process of its
// own, against `ntrailer run`: tests/bench/end_to_end.py). Header-only, needs no ntrailer library.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>

#include "ntrailer/posture.hpp"

namespace ntrailer::plain {

struct Outcome {
  std::string status;
  double e_norm_final = 0.0;
  double e_norm_tail_max = 0.0;
  double e_beta_norm_final = 0.0;
  double max_abs_beta = 0.0;
  long rows = 0;
  long steps = 0;
};

/// Row sink of plain_loop that logs nothing (the rows' β_t are then not computed either).
struct NoRows {};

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
inline J jadd(const J& a, const J& b) { J r; r.n = std::min(a.n, b.n); for (int k = 0; k <= r.n; ++k) r.c[k] = a.c[k] + b.c[k]; return r; }
inline J jsub(const J& a, const J& b) { J r; r.n = std::min(a.n, b.n); for (int k = 0; k <= r.n; ++k) r.c[k] = a.c[k] - b.c[k]; return r; }
inline J jscale(const J& a, double s) { J r = a; for (int k = 0; k <= r.n; ++k) r.c[k] *= s; return r; }
inline J jmul(const J& a, const J& b) {
  J r; r.n = std::min(a.n, b.n);
  for (int k = 0; k <= r.n; ++k) for (int j = 0; j <= k; ++j) r.c[k] += a.c[j] * b.c[k - j];
  return r;
}
inline J jdiv(const J& a, const J& b) {
  J r; r.n = std::min(a.n, b.n);
  for (int k = 0; k <= r.n; ++k) {
    double s = a.c[k];
    for (int j = 1; j <= k; ++j) s -= b.c[j] * r.c[k - j];
    r.c[k] = s / b.c[0];
  }
  return r;
}
inline J jsqrt(const J& a) {
  J r; r.n = a.n; r.c[0] = std::sqrt(a.c[0]);
  for (int k = 1; k <= a.n; ++k) {
    double s = a.c[k];
    for (int j = 1; j < k; ++j) s -= r.c[j] * r.c[k - j];
    r.c[k] = s / (2.0 * r.c[0]);
  }
  return r;
}
inline J jtrunc(const J& a, int n) { J r = a; r.n = n; for (int k = n + 1; k < 4; ++k) r.c[k] = 0.0; return r; }
inline J jdiff(const J& a) { J r; r.n = a.n > 0 ? a.n - 1 : 0; for (int k = 0; k + 1 <= a.n; ++k) r.c[k] = (k + 1) * a.c[k + 1]; return r; }
inline J jatan2(const J& y, const J& x) {
  J r; r.n = std::min(y.n, x.n); r.c[0] = std::atan2(y.c[0], x.c[0]);
  if (r.n == 0) return r;
  const J yt = jtrunc(y, r.n - 1), xt = jtrunc(x, r.n - 1);
  const J d = jdiv(jsub(jmul(xt, jdiff(y)), jmul(yt, jdiff(x))), jadd(jmul(xt, xt), jmul(yt, yt)));
  for (int k = 1; k <= r.n; ++k) r.c[k] = d.c[k - 1] / k;
  return r;
}

/// β_t1 … β_t3 by flatness at t (feasible_reference.hpp), from S = sin(bt + φ), C = cos(bt + φ).
inline void feasible_beta(const PlainParams& p, double sigma, double S, double C, double beta_t[N]) {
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

/// The plain loop; `row(t, q, ref, beta_t, e, ω_0, v_0, beta_d)` is called every log period unless
/// Row is NoRows.
template <class Row>
Outcome plain_loop(const PlainParams& p, Row row) {
  constexpr bool logged = !std::is_same_v<Row, NoRows>;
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
    if constexpr (logged)
      if (k % log_every == 0 || k == steps) {
        double beta_t[N];
        feasible_beta(p, sigma, S, C, beta_t);
        row(t, q, Posture<double>{th_t, xt, yt}, beta_t, Posture<double>{e_th, e_x, e_y}, u_w, u_v, beta_d);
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

}  // namespace ntrailer::plain
