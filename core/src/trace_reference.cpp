#include "ntrailer/trace_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ntrailer/reference_series.hpp"

namespace ntrailer {

TraceReference::TraceReference(std::vector<double> t, const std::vector<double>& x, const std::vector<double>& y,
                               double sigma)
    : t_(std::move(t)), sigma_(sigma < 0 ? -1.0 : 1.0) {
  if (t_.size() < 2) throw std::invalid_argument("a trace needs at least 2 samples");
  if (t_.front() != 0.0) throw std::invalid_argument("a trace starts at t = 0");
  // The ends clamped to second-order one-sided slopes: natural ends (ẍ = 0) would bend the trace's
  // first and last velocities.
  const std::array<double, 2> sx = end_slopes(t_, x), sy = end_slopes(t_, y);
  x_ = cubic_spline(t_, x, sx[0], sx[1]);
  y_ = cubic_spline(t_, y, sy[0], sy[1]);
  // θ at the knots, continued from knot to knot (a piece turns far less than π).
  double theta = std::atan2(sigma_ * y_[0][1], sigma_ * x_[0][1]);
  for (std::size_t i = 0; i < t_.size(); ++i) {
    const std::size_t k = std::min(i, x_.size() - 1);
    double f, dx, dy, d2;
    evaluate(x_[k], t_[i] - t_[k], f, dx, d2);
    evaluate(y_[k], t_[i] - t_[k], f, dy, d2);
    if (!(std::hypot(dx, dy) > 1e-9))
      throw std::invalid_argument("the trace stops at sample " + std::to_string(i) +
                                  " (speed 0): a halt or a cusp, where theta is undefined");
    theta += std::remainder(std::atan2(sigma_ * dy, sigma_ * dx) - theta, 2 * std::numbers::pi);
    theta_.push_back(theta);
  }
}

std::size_t TraceReference::piece(double t) const {
  if (t < 0.0) throw std::out_of_range("reference queried at negative time");
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  return std::min(static_cast<std::size_t>(it - t_.begin()), x_.size()) - 1;
}

ReferenceJets TraceReference::jets(double t, int order) const {
  const bool after = t >= t_.back();  // at rest at the last sample
  const std::size_t k = after ? x_.size() - 1 : piece(t);
  const double w0 = (after ? t_.back() : t) - t_[k];
  const Jet w = after ? Jet(w0, order) : Jet::variable(w0, order);
  Jet X, Y, dX, dY, ddX, ddY;
  evaluate(x_[k], w, X, dX, ddX);
  evaluate(y_[k], w, Y, dY, ddY);
  const double raw = std::atan2(sigma_ * dY[0], sigma_ * dX[0]);
  const double theta = theta_[k] + std::remainder(raw - theta_[k], 2 * std::numbers::pi);
  const Jet speed2 = dX * dX + dY * dY;
  ReferenceJets r;
  r.x = X;
  r.y = Y;
  if (after) {  // the derivatives of the held posture vanish
    Jet th(theta, order);
    r.theta = th;
    r.v = r.omega = Jet(0.0, order);
    return r;
  }
  r.theta = atan2_with_value(sigma_ * dY, sigma_ * dX, theta);
  r.v = sigma_ * sqrt(speed2);
  r.omega = (dX * ddY - dY * ddX) / speed2;
  return r;
}

Posture<double> TraceReference::posture(double t) const {
  const ReferenceJets j = jets(t, 0);
  return {j.theta[0], j.x[0], j.y[0]};
}

void TraceReference::motion(double t, int order, std::span<double> omega, std::span<double> v) const {
  motion_of(*this, t, order, omega, v);
}

ReferenceSample<double> TraceReference::sample(double t) const { return sample_of(jets(t, 2)); }

}  // namespace ntrailer
