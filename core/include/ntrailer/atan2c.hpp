// Atan2c: the continuous four-quadrant arctangent used in eqs. (8) and (26).
// Atan2c(y, x) = atan2(y, x) + 2πc with the integer c that puts the result nearest the previous
// output. Every instance keeps its own memory (controller state, reset with it).
// Remark 1: at (0, 0) the previous value is held.
#pragma once

#include <cmath>
#include <numbers>

#include "ntrailer/jet.hpp"

namespace ntrailer {

/// The memory of one Atan2c instance. `initialized == false` until the first call.
struct Atan2cMemory {
  double last = 0.0;
  bool initialized = false;
};

/// Wraps an angle to (−π, π].
inline double wrap_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;  // the usual case: no libm call
  if (a > -5.0 * std::numbers::pi && a <= 5.0 * std::numbers::pi) {  // a few turns: subtract them
    while (a > std::numbers::pi) a -= two_pi;
    while (a <= -std::numbers::pi) a += two_pi;
    return a;
  }
  a = std::remainder(a, two_pi);
  return a <= -std::numbers::pi ? a + two_pi : a;
}

/// The branch of atan2(y, x) nearest `anchor`; (0,0) returns `anchor`.
inline double atan2_nearest(double y, double x, double anchor) {
  if (y == 0.0 && x == 0.0) return anchor;
  return anchor + wrap_angle(std::atan2(y, x) - anchor);
}

/// Atan2c on doubles. On the first call the branch nearest `first_anchor` is taken (the angle the
/// output is compared with: θ_N for θ_a, β_i for β_di).
inline double atan2c(double y, double x, Atan2cMemory& m, double first_anchor) {
  const double out = atan2_nearest(y, x, m.initialized ? m.last : first_anchor);
  m.last = out;
  m.initialized = true;
  return out;
}

/// Atan2c on jets: derivatives from atan2, the branch from the memory (which the double
/// evaluation at the same instant has set); the memory is only read.
inline Jet atan2c(const Jet& y, const Jet& x, const Atan2cMemory& m, double first_anchor) {
  const double anchor = m.initialized ? m.last : first_anchor;
  if (y[0] == 0.0 && x[0] == 0.0) return Jet(anchor, y.order() < x.order() ? y.order() : x.order());
  return atan2_with_value(y, x, atan2_nearest(y[0], x[0], anchor));
}

}  // namespace ntrailer
