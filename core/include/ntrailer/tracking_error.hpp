// Tracking errors of the last trailer in its own frame — the error coordinates of the classical
// unicycle trackers (Kanayama, Samson, tangent linearisation, ...):
//   e_x =  cos θ (x_t − x) + sin θ (y_t − y),   e_y = −sin θ (x_t − x) + cos θ (y_t − y),   e_θ = θ_t − θ
// with ė_x = ω e_y − v + v_t cos e_θ,  ė_y = −ω e_x + v_t sin e_θ,  ė_θ = ω_t − ω.
#pragma once

#include <cmath>
#include <numbers>

#include "ntrailer/tracker.hpp"

namespace ntrailer {

template <class T>
struct FrameError {
  T x, y, theta;
};

/// e_θ wrapped to (−π, π] by a whole number of turns chosen on the constant term (smooth on jets).
template <class T>
T wrapped_angle(const T& a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  return a - two_pi * std::round(value(a) / two_pi);
}

/// The posture error in the frame of the last trailer; e_θ wrapped when `wrap` (continuous otherwise).
template <class T>
FrameError<T> frame_error(const TrackerInput<T>& in, bool wrap) {
  const auto [s, c] = sin_cos(in.q.theta);
  const T dx = in.ref.q.x - in.q.x, dy = in.ref.q.y - in.q.y;
  const T eth = in.ref.q.theta - in.q.theta;
  return {c * dx + s * dy, c * dy - s * dx, wrap ? wrapped_angle(eth) : eth};
}

}  // namespace ntrailer
