#include "ntrailer/actuator.hpp"

#include <cmath>
#include <stdexcept>

namespace ntrailer {

Actuator::Actuator(const ActuatorLimits& limits, double h) : l_(limits) {
  for (double b : {l_.omega_max, l_.v_max, l_.omega_rate_max, l_.v_rate_max})
    if (!(b > 0.0)) throw std::invalid_argument("actuator: every bound must be > 0");
  if (!(l_.time_constant >= 0.0) || !std::isfinite(l_.time_constant))
    throw std::invalid_argument("actuator: the time constant must be finite and >= 0");
  const double lag = l_.time_constant > 0.0 ? -std::expm1(-h / l_.time_constant) : 0.0;  // 1 − e^{−h/T}
  omega_ = {l_.omega_max, l_.omega_rate_max * h, lag};
  v_ = {l_.v_max, l_.v_rate_max * h, lag};
}

double Actuator::through(const Channel& c, double u, const double* previous, bool& saturated) {
  if (previous) {
    if (c.lag > 0.0) u = *previous + c.lag * (u - *previous);
    if (std::abs(u - *previous) > c.rate_step) {
      u = *previous + std::copysign(c.rate_step, u - *previous);
      saturated = true;
    }
  }
  if (std::abs(u) > c.max) {
    u = std::copysign(c.max, u);
    saturated = true;
  }
  return u;
}

ActuatorOutput Actuator::apply(const ControlOutput& commanded, const ControlOutput* previous) const {
  ActuatorOutput out;
  out.applied.omega0 = through(omega_, commanded.omega0, previous ? &previous->omega0 : nullptr, out.saturated);
  out.applied.v0 = through(v_, commanded.v0, previous ? &previous->v0 : nullptr, out.saturated);
  return out;
}

}  // namespace ntrailer
