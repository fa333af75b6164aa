#include "ntrailer/unicycle_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ntrailer/shortest.hpp"

namespace ntrailer {
namespace {
// 8-point Gauss–Legendre nodes and weights on [−1, 1].
constexpr double kNodes[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                              -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                              0.7966664774136267,  0.9602898564975363};
constexpr double kWeights[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                0.2223810344533745, 0.1012285362903763};
constexpr double kNodes2[2] = {-0.5773502691896257, 0.5773502691896257};
constexpr double kWeights2[2] = {1.0, 1.0};
constexpr double kNodes4[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
constexpr double kWeights4[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};

/// The fastest rate of the integrand v cos θ, v sin θ [rad/s] (at least 1e-3).
double fastest_rate(const Profile& omega, const Profile& v) {
  return std::max({std::abs(omega.max()), std::abs(omega.min()), std::abs(omega.b), std::abs(v.b), 1e-3});
}
/// Quadrature pieces spaced small against the fastest oscillation of the integrand.
double piece_width(const Profile& omega, const Profile& v) { return std::min(0.05, 0.25 / fastest_rate(omega, v)); }
/// The pieces over [0, horizon] (+2 beyond it), as a double: may be far beyond any integer type.
double pieces_over(const Profile& omega, const Profile& v, double horizon) {
  return std::ceil(std::max(horizon, 0.0) / piece_width(omega, v)) + 2;
}
/// The profile's Taylor series at t to any order (Profile::jet beyond Jet::kMaxOrder).
void series(const Profile& p, double t, std::span<double> s) {
  s[0] = p(t);
  double bk = 1.0, fact = 1.0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    bk *= p.b;
    fact *= static_cast<double>(k);
    s[k] = p.a * bk * std::sin(p.b * t + p.phi + static_cast<double>(k) * std::numbers::pi / 2) / fact;
  }
}
}  // namespace

std::string UnicycleReference::infeasible(const Profile& omega, const Profile& v, double horizon) {
  const double pieces = pieces_over(omega, v, horizon);
  for (double x : {omega.c, omega.a, omega.b, omega.phi, v.c, v.a, v.b, v.phi, horizon, pieces,
                   std::abs(omega.max()) * horizon, std::abs(v.max()) * horizon, std::abs(v.min()) * horizon})
    if (!std::isfinite(x)) return "the reference (omega_t, v_t over the horizon) overflows double precision";
  if (pieces <= kMaxPieces) return "";
  return "the reference's rates (up to " + shortest(fastest_rate(omega, v)) + " rad/s) over the horizon (" +
         shortest(horizon) + " s) need " + shortest(pieces) + " quadrature pieces; at most " +
         shortest(kMaxPieces) + " can be computed (lower omega_t, the frequencies or the horizon)";
}

UnicycleReference::UnicycleReference(Profile omega, Profile v, Posture<double> start, double horizon)
    : omega_(omega), v_(v), start_(start) {
  if (v_.min() * v_.max() <= 0.0)
    throw std::invalid_argument("reference v_t changes sign or vanishes: assumption A1 requires v_t ≠ 0");
  if (const std::string why = infeasible(omega_, v_, horizon); !why.empty()) throw std::invalid_argument(why);
  piece_ = piece_width(omega_, v_);
  const auto pieces = static_cast<std::size_t>(pieces_over(omega_, v_, horizon));
  const std::size_t stride = (pieces + kMaxCheckpoints - 1) / kMaxCheckpoints;  // 1 below ~52000 s
  step_ = static_cast<double>(stride) * piece_;
  const std::size_t n = (pieces + stride - 1) / stride;
  cx_.resize(n + 1);
  cy_.resize(n + 1);
  cx_[0] = start_.x;
  cy_[0] = start_.y;
  for (std::size_t k = 0; k < n; ++k) {
    double dx, dy;
    integrate(k * step_, (k + 1) * step_, dx, dy);
    cx_[k + 1] = cx_[k] + dx;
    cy_[k + 1] = cy_[k] + dy;
  }
}

void UnicycleReference::integrate(double t0, double t1, double& dx, double& dy) const {
  dx = dy = 0.0;
  const double count = std::ceil((t1 - t0) / piece_ - 1e-12);
  if (!(count <= 1e9)) throw std::out_of_range("reference integrated over too long an interval (beyond its horizon)");
  const int pieces = std::max(1, static_cast<int>(count));
  const double w = (t1 - t0) / pieces;
  const bool v_const = v_.a == 0.0 || v_.b == 0.0;
  const double v_c = v_(0.0);
  // As few nodes as keep the error below round-off: n-point GL errs by about (rate·w)^(2n) times
  // 2e-4 (n = 2), 6e-10 (n = 4), so 2 nodes for a sample period, 4 for a short piece, else 8.
  const double rate = std::max({std::abs(omega_.max()), std::abs(omega_.min()), std::abs(omega_.b), std::abs(v_.b)});
  const int n = rate * w <= 2e-3 ? 2 : rate * w <= 0.05 ? 4 : 8;
  const double* nodes = n == 2 ? kNodes2 : n == 4 ? kNodes4 : kNodes;
  const double* weights = n == 2 ? kWeights2 : n == 4 ? kWeights4 : kWeights;
  for (int p = 0; p < pieces; ++p) {
    const double a = t0 + p * w, half = 0.5 * w, mid = a + half;
    for (int i = 0; i < n; ++i) {
      const double t = mid + half * nodes[i];
      const double vt = v_const ? v_c : v_(t), th = theta(t);
      const double c = std::cos(th), s = std::sin(th);  // one sincos
      dx += weights[i] * half * vt * c;
      dy += weights[i] * half * vt * s;
    }
  }
}

std::size_t UnicycleReference::interval(double t) const {
  if (t < 0.0) throw std::out_of_range("reference queried at negative time");
  const double k = t / step_;
  return k >= static_cast<double>(cx_.size() - 1) ? cx_.size() - 1 : static_cast<std::size_t>(k);
}

Posture<double> UnicycleReference::posture(double t) const {
  const std::size_t k = interval(t);
  double dx = 0.0, dy = 0.0;
  if (t > k * step_) integrate(k * step_, t, dx, dy);
  return {theta(t), cx_[k] + dx, cy_[k] + dy};
}

void UnicycleReference::advance(double t, ReferenceCursor& cursor) const {
  const std::size_t k = interval(t);
  const bool from_cursor = cursor.t >= 0.0 && cursor.k == k && cursor.t <= t;
  const double t0 = from_cursor ? cursor.t : k * step_;
  double dx = 0.0, dy = 0.0;
  if (t > t0) integrate(t0, t, dx, dy);
  cursor = {t, (from_cursor ? cursor.x : cx_[k]) + dx, (from_cursor ? cursor.y : cy_[k]) + dy, k};
}


ReferenceJets UnicycleReference::jets(double t, int order) const {
  const Posture<double> p = posture(t);
  ReferenceJets r;
  r.omega = omega_.jet(t, order);
  r.v = v_.jet(t, order);
  r.theta = r.omega.truncated(order > 0 ? order - 1 : 0).integrated(p.theta).truncated(order);
  r.theta[0] = p.theta;
  Jet s, c;
  sincos(r.theta, s, c);
  // ẋ = v cos θ: coefficient k+1 of x is coefficient k of (v cos θ) over k+1.
  r.x = (r.v * c).integrated(p.x).truncated(order);
  r.y = (r.v * s).integrated(p.y).truncated(order);
  r.x[0] = p.x;
  r.y[0] = p.y;
  return r;
}

ReferenceSample<double> UnicycleReference::sample(double t) const {
  const Posture<double> p = posture(t);
  return sample_at(t, p.x, p.y);
}

ReferenceSample<double> UnicycleReference::sample(double t, ReferenceCursor& cursor) const {
  advance(t, cursor);
  return sample_at(t, cursor.x, cursor.y);
}

ReferenceSample<double> UnicycleReference::sample_at(double t, double x, double y) const {
  // Closed form (no jets): ω, ω̇, v, v̇ from the profiles, ẋ = v cos θ, ẍ = v̇ cos θ − v ω sin θ, ...
  const double aw = omega_.b * t + omega_.phi, av = v_.b * t + v_.phi;
  const double sw = std::sin(aw), cw = std::cos(aw);
  const double w = omega_.c + omega_.a * sw, dw = omega_.a * omega_.b * cw;
  double v = v_.c, dv = 0.0;
  if (v_.a != 0.0) {
    const double sv = std::sin(av), cv = std::cos(av);
    v += v_.a * sv;
    dv = v_.a * v_.b * cv;
  }
  const double theta = start_.theta + omega_.integral(t, cw);
  const double c = std::cos(theta), s = std::sin(theta);
  ReferenceSample<double> r;
  r.q = {theta, x, y};
  r.dq = {w, v * c, v * s};
  r.ddq = {dw, dv * c - v * w * s, dv * s + v * w * c};
  r.v = v;
  r.omega = w;
  return r;
}

std::shared_ptr<const Reference> UnicycleReference::extended(double horizon) const {
  return std::make_shared<const UnicycleReference>(omega_, v_, start_, horizon);
}

void UnicycleReference::motion(double t, int order, std::span<double> omega, std::span<double> v) const {
  if (order <= Jet::kMaxOrder) {  // Profile::jet, the series every N up to Jet's order has used
    const Jet w = omega_.jet(t, order), u = v_.jet(t, order);
    for (int k = 0; k <= order; ++k) omega[k] = w[k], v[k] = u[k];
    return;
  }
  series(omega_, t, omega.first(order + 1));
  series(v_, t, v.first(order + 1));
}

}  // namespace ntrailer
