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

/// a + 2πk nearest to `near`.
double nearest_branch(double a, double near) {
  return a + 2.0 * std::numbers::pi * std::round((near - a) / (2.0 * std::numbers::pi));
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
    const double phi = std::atan2(L * w, v), a = std::asin(b_[i - 1] * (w + flat_rate) / std::hypot(v, L * w));
    const double r1 = nearest_branch(phi + a, b0), r2 = nearest_branch(phi + std::numbers::pi - a, b0);
    beta[i - 1] = !std::isfinite(a) ? b0 : std::abs(r1 - b0) < std::abs(r2 - b0) ? r1 : r2;
    if (!std::isfinite(beta[i - 1])) beta[i - 1] = 0.0;
    const double s = std::sin(beta[i - 1]), c = std::cos(beta[i - 1]), v_prev = v * c + L * w * s;
    w += flat_rate;
    v = v_prev;
  }
  return beta;
}

Input OffAxleChainReference::chain(double t_motion, const double* beta, double* dbeta, double* stiffness) const {
  double w = 0.0, v = 0.0;
  ref_->motion(std::max(t_motion, 0.0), 0, {&w, 1}, {&v, 1});  // (ω_tN, v_tN); held before 0 (a grid's first node)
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
  std::vector<double> beta = slow_start(start_point(ts, g.direction, t0, t1));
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
  return g;
}

OffAxleChainReference::OffAxleChainReference(const Reference& reference, std::vector<double> lengths,
                                             std::vector<double> offsets, double span)
    : ref_(&reference), L_(std::move(lengths)), b_(std::move(offsets)) {
  const int N = static_cast<int>(L_.size());
  if (static_cast<int>(b_.size()) != N) throw std::invalid_argument("off-axle reference: one hitch offset per trailer");
  for (double b : b_)
    if (b == 0.0 || (b < 0) != (b_[0] < 0))
      throw std::invalid_argument("off-axle reference: every hitch offset must be non-zero and of one sign");
  span = std::min(span, reference.duration());
  if (!(span > 0.0) || !std::isfinite(span)) throw std::invalid_argument("off-axle reference: a finite span > 0");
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
