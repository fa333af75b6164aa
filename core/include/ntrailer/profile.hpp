// A scalar reference input profile c + a·sin(bτ + φ): constant (Sim2, lines) and the Sim1 family
// ω_t = a(1 + sin bτ) (c = a, φ = 0). Exact value, integral and Taylor series at any τ.
#pragma once

#include <cmath>
#include <numbers>

#include "ntrailer/jet.hpp"

namespace ntrailer {

struct Profile {
  double c = 0.0;    // offset
  double a = 0.0;    // amplitude
  double b = 0.0;    // angular frequency [rad/s]
  double phi = 0.0;  // phase [rad]

  double operator()(double t) const { return c + a * std::sin(b * t + phi); }

  /// ∫_0^t of the profile.
  double integral(double t) const { return integral(t, b == 0.0 ? 0.0 : std::cos(b * t + phi)); }
  /// The same, given cos(bt + φ) (which a caller evaluating the profile has at hand).
  double integral(double t, double cos_phase) const {
    if (b == 0.0) return (c + a * std::sin(phi)) * t;
    return c * t + a / b * (std::cos(phi) - cos_phase);
  }

  /// Taylor series at t of the given order: d^k/dt^k sin(bt+φ) = b^k sin(bt + φ + kπ/2).
  Jet jet(double t, int order) const {
    Jet j(operator()(t), order);
    double bk = 1.0, fact = 1.0;
    for (int k = 1; k <= order; ++k) {
      bk *= b;
      fact *= k;
      j[k] = a * bk * std::sin(b * t + phi + k * std::numbers::pi / 2) / fact;
    }
    return j;
  }

  /// Bounds of the profile over all τ.
  double min() const { return b == 0.0 ? c + a * std::sin(phi) : c - std::abs(a); }
  double max() const { return b == 0.0 ? c + a * std::sin(phi) : c + std::abs(a); }
};

}  // namespace ntrailer
