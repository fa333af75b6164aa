#include "ntrailer/baselines/full_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ntrailer/feasible_reference.hpp"

namespace ntrailer::baselines {

namespace {
bool any_nonzero(const std::vector<double>& b) {
  return std::any_of(b.begin(), b.end(), [](double x) { return x != 0.0; });
}
}  // namespace

FullReference::FullReference(const Reference& reference, std::vector<double> lengths, std::vector<double> offsets,
                             double span, OffAxleStart start)
    : ref_(&reference), L_(std::move(lengths)), V_(reference.path_speed()), rest_time_(reference.duration()) {
  if (any_nonzero(offsets)) {
    chain_ = std::make_shared<const OffAxleChainReference>(reference, L_, std::move(offsets), span, start);
  }
  if (!std::isfinite(rest_time_)) return;
  if (held_near_rest()) {  // a path driven to rest: the configuration held from where |v_tN| = 0.1 V
    rest_ = near_rest(rest_time_, -1);
    rest_.u.setZero();
    if (rest_.q.allFinite()) return;
  }
  // Back from T until the flat map is finite again (v_t > 0): 1e-9 T, doubling.
  for (double back = 1e-9 * std::max(1.0, rest_time_); back < rest_time_; back *= 2) {
    rest_ = flat(rest_time_ - back);
    if (rest_.q.allFinite() && rest_.u.allFinite()) {
      rest_time_ -= back;
      rest_.u.setZero();
      return;
    }
  }
  throw std::invalid_argument("FullReference: the reference is nowhere finite before its end");
}

FullReference FullReference::extended(const Reference& reference, std::vector<double> lengths, double horizon,
                                      std::vector<double> offsets) {
  std::shared_ptr<const Reference> own = reference.extended(horizon);
  if (!own) return FullReference(reference, std::move(lengths), std::move(offsets), horizon);  // valid for all τ
  FullReference r(*own, std::move(lengths), std::move(offsets), horizon);
  r.own_ = std::move(own);
  return r;
}

ReferencePoint FullReference::at(double t) const {
  if (t >= rest_time_) return rest_;
  if (held_near_rest()) {
    double w[2], v[2];
    ref_->motion(t, 1, w, v);
    if (std::abs(v[0]) < kNearRest * V_) return near_rest(t, v[0] * v[1] < 0 ? -1 : 1);
  }
  return flat(t);
}

double FullReference::speed(double t) const {
  double w = 0.0, v = 0.0;
  ref_->motion(t, 0, {&w, 1}, {&v, 1});
  return v;
}

double FullReference::rest_edge(double t, int direction) const {
  const auto fast = [&](double s) { return std::abs(speed(s)) >= kNearRest * V_; };  // false for NaN
  double inside = t, d = 1e-3;
  for (; !fast(t + direction * d); d *= 2) {
    inside = t + direction * d;
    if (d > 1e3 || inside < 0.0) return std::numeric_limits<double>::quiet_NaN();
  }
  double outside = t + direction * d;
  for (int k = 0; k < 60; ++k) {  // bisection to round-off
    const double mid = 0.5 * (inside + outside);
    (fast(mid) ? outside : inside) = mid;
  }
  return outside;
}

double FullReference::travelled(double a, double b) const {
  static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static constexpr double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) sum += w[k] * (speed(m - r * x[k]) + speed(m + r * x[k]));  // Gauss–Legendre, 8 nodes
  return r * sum;
}

// Near rest the vehicle hardly moves (|v| ≤ 0.1 V): β_t(τ) = β_t(τ_e) + (dβ_t/ds)(τ_e) Δs, with
// dβ_t/ds = β̇_t(τ_e)/v_tN(τ_e) and Δs = ∫ v_tN from τ_e (8-point Gauss–Legendre), and the inputs of a
// driftless chain scale with the speed: u_t(τ) = (v_tN(τ)/v_tN(τ_e)) u_t(τ_e).
// The edge is searched in `direction` first, then in the other; it must lie on the segment of t
// (sgn v_tN(τ_e) = σ(t)): a time law that overshoots rest by a hair (a CSV trace) has |v| > 0 of the
// wrong sign inside the window, and the end of a path has no edge after it.
ReferencePoint FullReference::near_rest(double t, int direction) const {
  const double sigma = ref_->sigma(t);
  for (int d : {direction, -direction}) {
    const double te = rest_edge(t, d);
    if (std::isfinite(te) && speed(te) * sigma > 0) return continued(t, te);
  }
  return flat(t);
}

ReferencePoint FullReference::continued(double t, double te) const {
  const int N = static_cast<int>(L_.size());
  ReferencePoint r = flat(te);
  Vector rate;
  FullModel(L_).derivative(r.q, r.u, rate);  // q̇_t(τ_e): (q_t, u_t) is a trajectory of the model
  const double ve = speed(te);
  r.q.head(N) += rate.head(N) * (travelled(te, t) / ve);
  r.u *= speed(t) / ve;
  const Posture<double> p = ref_->posture(t);
  r.q.tail(3) << p.theta, p.x, p.y;
  return r;
}

ReferencePoint FullReference::flat(double t) const {
  const int N = static_cast<int>(L_.size());
  if (chain_) {
    const Posture<double> p = ref_->posture(t);
    ReferencePoint r{Vector(N + 3), Input()};
    r.u = chain_->at(t, r.q.data());
    r.q.tail(3) << p.theta, p.x, p.y;
    return r;
  }
  const FeasibleConfiguration f = feasible_configuration(*ref_, L_, t);
  const Posture<double> p = ref_->posture(t);
  ReferencePoint r{Vector(N + 3), Input(f.omega[0], f.v[0])};
  for (int i = 0; i < N; ++i) r.q[i] = f.beta[i];
  r.q[N] = p.theta;
  r.q[N + 1] = p.x;
  r.q[N + 2] = p.y;
  return r;
}

}  // namespace ntrailer::baselines
