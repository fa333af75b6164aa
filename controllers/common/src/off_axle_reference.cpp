#include "ntrailer/baselines/off_axle_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "ntrailer/feasible_reference.hpp"

namespace ntrailer::baselines {

namespace {
constexpr double kStiffness = 0.1;  // |v_{i−1}/b_i| h per RK4 step
constexpr int kPrerollOrder = 12;    // the Taylor polynomial's degree
constexpr double kConsistency = 1e-2;  // [rad/s]: |β̇ of the interpolant − the chain's| at a midpoint
constexpr double kTaylor = 1.0, kBlend = 2.0, kPreroll = 4.0;  // [s]: [−kTaylor, 0] exact, the blend, the start

/// A C^∞ step from 1 (u ≤ 0) to 0 (u ≥ 1).
double smooth_off(double u) {
  const auto psi = [](double x) { return x > 0 ? std::exp(-1.0 / x) : 0.0; };
  return u <= 0 ? 1.0 : u >= 1 ? 0.0 : psi(1 - u) / (psi(1 - u) + psi(u));
}

/// The pre-roll's argument of the Taylor polynomial at time t < 0: t on [−kTaylor, 0], before that
/// −kTaylor − kBlend ∫_0^x smooth_off, x = (−kTaylor − t)/kBlend (Simpson, 64 intervals): it slows
/// down smoothly and stops at −kTaylor − kBlend g(1).
double preroll_argument(double t) {
  if (t >= -kTaylor) return t;
  const double a = std::min((-kTaylor - t) / kBlend, 1.0), h = a / 64;
  double sum = smooth_off(0.0) + smooth_off(a);
  for (int k = 1; k < 64; ++k) sum += (k % 2 ? 4 : 2) * smooth_off(k * h);
  return -kTaylor - kBlend * sum * h / 3;
}

/// a + 2πk nearest to `near`.
double nearest_branch(double a, double near) {
  return a + 2.0 * std::numbers::pi * std::round((near - a) / (2.0 * std::numbers::pi));
}

/// The root of ρ sin(β − φ) = rhs (ρ = √(v² + L² ω²), φ = atan2(L ω, v): the reflection's
/// v sin β − L ω cos β = rhs) nearest `near`; `near` where there is none.
double reflection_root(double v, double w, double L, double rhs, double near) {
  const double phi = std::atan2(L * w, v), a = std::asin(rhs / std::hypot(v, L * w));
  if (!std::isfinite(a)) return near;
  const double r1 = nearest_branch(phi + a, near), r2 = nearest_branch(phi + std::numbers::pi - a, near);
  return std::abs(r1 - near) < std::abs(r2 - near) ? r1 : r2;
}
}  // namespace

// The slow manifold to first order in b: β_i with v_i sin β_i − L_i ω_i cos β_i = b_i (ω_i + β̇_i⁰),
// β̇⁰ the flat map's (b = 0) rate; i.e. ρ sin(β_i − φ) = b_i (ω_i + β̇_i⁰), ρ = √(v_i² + L_i² ω_i²),
// φ = atan2(L_i ω_i, v_i), the root nearest the flat β_i⁰. Down the chain ω_{i−1} = ω_i + β̇_i⁰ and
// v_{i−1} from the reflection. The flat β⁰ itself where this has no root.
std::vector<double> OffAxleChainReference::slow_start(double t) const {
  const int N = static_cast<int>(L_.size());
  const FeasibleConfiguration flat = feasible_configuration(*ref_, L_, t);
  std::vector<double> beta(N);
  double w = 0.0, v = 0.0;
  ref_->motion(t, 0, {&w, 1}, {&v, 1});
  for (int i = N; i >= 1; --i) {
    const double L = L_[i - 1], flat_rate = flat.omega[i - 1] - flat.omega[i], b0 = flat.beta[i - 1];
    beta[i - 1] = reflection_root(v, w, L, b_[i - 1] * (w + flat_rate), b0);
    if (!std::isfinite(beta[i - 1])) beta[i - 1] = 0.0;
    const double s = std::sin(beta[i - 1]), c = std::cos(beta[i - 1]), v_prev = v * c + L * w * s;
    w += flat_rate;
    v = v_prev;
  }
  return beta;
}

Input OffAxleChainReference::chain(double t_motion, const double* beta, double* dbeta, double* stiffness) const {
  double w = 0.0, v = 0.0;
  motion(t_motion, w, v);  // (ω_tN, v_tN)
  for (int i = static_cast<int>(L_.size()); i >= 1; --i) {  // the reflection, segment i → i−1
    const double s = std::sin(beta[i - 1]), c = std::cos(beta[i - 1]), L = L_[i - 1];
    const double v_prev = v * c + L * w * s, w_prev = (v * s - L * w * c) / b_[i - 1];
    dbeta[i - 1] = w_prev - w;  // (9)
    if (stiffness) *stiffness = std::max(*stiffness, std::abs(v_prev / b_[i - 1]));  // |∂β̇_i/∂β_i|
    w = w_prev;
    v = v_prev;
  }
  return {w, v};
}

int OffAxleChainReference::substeps_for(double t, const std::vector<double>& beta) const {
  std::vector<double> unused(beta.size());
  double stiff = 0.0;
  chain(t, beta.data(), unused.data(), &stiff);
  const double n = std::ceil(stiff * dt_ / kStiffness);
  return std::isfinite(n) ? static_cast<int>(std::clamp(n, 1.0, 1e4)) : 1;
}

void OffAxleChainReference::advance(double t, double h, std::vector<double>& beta) const {
  const int n = static_cast<int>(beta.size()), m = substeps_for(t, beta);
  const double dh = h / m;
  std::vector<double> k[4], x(n);
  for (auto& kj : k) kj.resize(n);
  static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0};
  for (int s = 0; s < m; ++s) {
    const double ts = t + s * dh;
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < n; ++i) x[i] = beta[i] + (j == 0 ? 0.0 : c[j] * dh * k[j - 1][i]);
      chain(ts + c[j] * dh, x.data(), k[j].data());
    }
    for (int i = 0; i < n; ++i) beta[i] += dh / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
  }
}

void OffAxleChainReference::motion(double t, double& w, double& v) const {
  if (t < 0.0 && !pw_.empty()) {
    const double s = preroll_argument(t);
    w = v = 0.0;
    for (std::size_t k = pw_.size(); k-- > 0;) {  // Horner
      w = w * s + pw_[k];
      v = v * s + pv_[k];
    }
    return;
  }
  ref_->motion(std::max(t, 0.0), 0, {&w, 1}, {&v, 1});  // held before 0 (a grid's first node)
}

// The constant motion at −kPreroll is a circle: its steady state solves ρ sin(β_i − φ) = b_i ω_i
// (β̇ = 0, ω_{i−1} = ω_i), the root nearest the flat β_i = atan2(σ L_i ω, σ v_i); then kPreroll of
// the chain in 1 ms RK4 steps to 0.
std::vector<double> OffAxleChainReference::preroll() const {
  const int N = static_cast<int>(L_.size());
  double w = 0.0, v = 0.0;
  motion(-kPreroll, w, v);
  std::vector<double> beta(N);
  for (int i = N; i >= 1; --i) {
    const double L = L_[i - 1], sigma = v < 0 ? -1.0 : 1.0, flat = std::atan2(sigma * L * w, sigma * v);
    beta[i - 1] = reflection_root(v, w, L, b_[i - 1] * w, flat);
    v = v * std::cos(beta[i - 1]) + L * w * std::sin(beta[i - 1]);
  }
  const long n = static_cast<long>(std::ceil(kPreroll / dt_ - 1e-9));
  for (long k = 0; k < n; ++k) advance(-kPreroll + kPreroll * static_cast<double>(k) / n, kPreroll / n, beta);
  return beta;
}

double OffAxleChainReference::start_point(double ts, int direction, double t0, double t1) const {
  const double V = ref_->path_speed(), from = std::clamp(ts, t0, t1);
  if (!(V > 0.0)) return ts;  // never at rest
  const long n = static_cast<long>(std::ceil((t1 - t0) / dt_));
  for (long k = 0; k <= n; ++k) {
    const double t = std::clamp(from + direction * dt_ * static_cast<double>(k), t0, t1);
    double w = 0.0, v = 0.0;
    ref_->motion(t, 0, {&w, 1}, {&v, 1});
    if (std::abs(v) >= 0.1 * V) return t;
  }
  return ts;
}

std::vector<double> OffAxleChainReference::gear_bounds(double span) const {
  std::vector<double> bounds{0.0};
  double sigma = ref_->sigma(0.0), before = 0.0;
  const long n = static_cast<long>(std::ceil(span / dt_));
  for (long k = 1; k <= n; ++k) {
    const double t = std::min(dt_ * static_cast<double>(k), span);
    if (ref_->sigma(t) != sigma) {
      double a = before, b = t;
      for (int j = 0; j < 40; ++j) {  // bisection: 1 ms / 2^40 ≈ 1e-15 s
        const double m = 0.5 * (a + b);
        (ref_->sigma(m) == sigma ? a : b) = m;
      }
      bounds.push_back(b);
      sigma = ref_->sigma(t);
    }
    before = t;
  }
  bounds.push_back(span);
  return bounds;
}

// The segment's grid starts where its integration does: at t0 forward; backward at t1 (a cusp),
// or for the last segment at the first node ≥ span (the grid anchored at t0, as for one segment).
OffAxleChainReference::Segment OffAxleChainReference::integrate(double t0, double t1, bool last) const {
  const int N = static_cast<int>(L_.size());
  Segment g{t0, t1, t0, 0, ref_->sigma(t0) * b_[0] < 0 ? 1 : -1, {}, {}};
  const long n = std::max(1L, static_cast<long>(std::ceil((t1 - t0) / dt_ - 1e-9)));
  g.nodes = n + 1;
  if (g.direction < 0 && !last) g.g0 = t1 - dt_ * static_cast<double>(n);
  const double ts = g.direction > 0 ? g.g0 : g.g0 + dt_ * static_cast<double>(n);
  std::vector<double> beta =
      !pw_.empty() && g.direction > 0 && t0 == 0.0 ? preroll() : slow_start(start_point(ts, g.direction, t0, t1));
  g.beta.resize(N * g.nodes);
  g.dbeta.resize(N * g.nodes);
  for (long j = 0; j < g.nodes; ++j) {
    const long k = g.direction > 0 ? j : g.nodes - 1 - j;
    const double t = g.g0 + dt_ * static_cast<double>(k);
    for (double x : beta)
      if (!(std::abs(x) <= std::numbers::pi))
        throw std::invalid_argument("off-axle reference: beta_t leaves [-pi, pi] at t = " + std::to_string(t) +
                                    " (the start transient grows about L/b per joint: too many trailers for "
                                    "these hitch offsets)");
    std::copy(beta.begin(), beta.end(), g.beta.begin() + N * k);
    chain(t, beta.data(), g.dbeta.data() + N * k);
    if (j + 1 < g.nodes) advance(t, g.direction * dt_, beta);
  }
  check_consistency(g);
  return g;
}

// At the midpoint of every interval the cubic Hermite interpolant's rate, 1.5 (β_{k+1} − β_k)/Δ −
// (β̇_k + β̇_{k+1})/4, must agree with the chain's β̇ at the interpolated β: where the chain's
// ≈ (L/b)^(N−1) amplification turns the integration's or the interpolation's errors into O(1)
// ones, the reference is refused instead of handed on.
void OffAxleChainReference::check_consistency(const Segment& g) const {
  const int N = static_cast<int>(L_.size());
  std::vector<double> mid(N), rate(N);
  for (long k = 0; k + 1 < g.nodes; ++k) {
    const double t = g.g0 + dt_ * (static_cast<double>(k) + 0.5);
    interpolate(g, t, mid.data());
    chain(t, mid.data(), rate.data());
    const double* b0 = g.beta.data() + N * k;
    const double* d0 = g.dbeta.data() + N * k;
    for (int i = 0; i < N; ++i)
      if (!(std::abs(1.5 * (b0[N + i] - b0[i]) / dt_ - 0.25 * (d0[i] + d0[N + i]) - rate[i]) <= kConsistency))
        throw std::invalid_argument("off-axle reference: not a trajectory of the chain at t = " + std::to_string(t) +
                                    " (beta_t's rate off by more than 1e-2 rad/s: the chain amplifies errors about "
                                    "L/b per joint: too many trailers for these hitch offsets)");
  }
}

OffAxleChainReference::OffAxleChainReference(const Reference& reference, std::vector<double> lengths,
                                             std::vector<double> offsets, double span, OffAxleStart start)
    : ref_(&reference), L_(std::move(lengths)), b_(std::move(offsets)) {
  const int N = static_cast<int>(L_.size());
  if (static_cast<int>(b_.size()) != N) throw std::invalid_argument("off-axle reference: one hitch offset per trailer");
  for (double b : b_)
    if (b == 0.0 || (b < 0) != (b_[0] < 0))
      throw std::invalid_argument("off-axle reference: every hitch offset must be non-zero and of one sign");
  span = std::min(span, reference.duration());
  if (!(span > 0.0) || !std::isfinite(span)) throw std::invalid_argument("off-axle reference: a finite span > 0");
  if (start == OffAxleStart::preroll && !(reference.path_speed() > 0.0)) {  // a reference that never rests
    pw_.resize(kPrerollOrder + 1);
    pv_.resize(kPrerollOrder + 1);
    reference.motion(0.0, kPrerollOrder, pw_, pv_);
    for (double t = -kPreroll; t < 0.0; t += 0.01) {  // the pre-roll must keep the gear (and move)
      double w = 0.0, v = 0.0;
      motion(t, w, v);
      if (!(v * pv_[0] > 0.0)) throw std::invalid_argument("off-axle reference: the pre-roll would change gear");
    }
  }
  const std::vector<double> bounds = gear_bounds(span);
  for (std::size_t j = 0; j + 1 < bounds.size(); ++j)
    segments_.push_back(integrate(bounds[j], bounds[j + 1], j + 2 == bounds.size()));
  for (std::size_t j = 1; j < segments_.size(); ++j) {
    const double t = segments_[j].t0;
    Jump jump{t, std::vector<double>(N), std::vector<double>(N)};
    interpolate(segments_[j - 1], t, jump.before.data());
    interpolate(segments_[j], t, jump.after.data());
    jumps_.push_back(std::move(jump));
  }
}

double OffAxleChainReference::Jump::size() const {
  double d = 0.0;
  for (std::size_t i = 0; i < before.size(); ++i) d = std::max(d, std::abs(after[i] - before[i]));
  return d;
}

double OffAxleChainReference::span() const {
  const Segment& g = segments_.back();
  return g.g0 + dt_ * static_cast<double>(g.nodes - 1);
}

const OffAxleChainReference::Segment& OffAxleChainReference::segment_at(double t) const {
  for (std::size_t j = segments_.size(); j-- > 1;)
    if (t >= segments_[j].t0) return segments_[j];
  return segments_.front();
}

void OffAxleChainReference::interpolate(const Segment& g, double t, double* beta) const {
  const int N = static_cast<int>(L_.size());
  const double tc = std::clamp(t, g.g0, g.g0 + dt_ * static_cast<double>(g.nodes - 1)), x = (tc - g.g0) / dt_;
  const long k = std::min(static_cast<long>(x), g.nodes - 2);
  const double s = std::clamp(x - static_cast<double>(k), 0.0, 1.0), s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = 3 * s2 - 2 * s3, h11 = s3 - s2;
  const double* b0 = g.beta.data() + N * k;
  const double* d0 = g.dbeta.data() + N * k;
  for (int i = 0; i < N; ++i)  // cubic Hermite between nodes k and k + 1
    beta[i] = h00 * b0[i] + h10 * dt_ * d0[i] + h01 * b0[N + i] + h11 * dt_ * d0[N + i];
}

Input OffAxleChainReference::at(double t, double* beta) const {
  interpolate(segment_at(t), t, beta);
  std::vector<double> unused(L_.size());
  return chain(t, beta, unused.data());
}

}  // namespace ntrailer::baselines
