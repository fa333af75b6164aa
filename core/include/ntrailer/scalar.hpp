// The scalar types ntrailer evaluates with, and the few helpers a law needs on both.
#pragma once

#include <cmath>
#include <concepts>

#include "ntrailer/jet.hpp"

namespace ntrailer {

template <class T>
concept Scalar = std::same_as<T, double> || std::same_as<T, Jet>;

inline double value(double x) { return x; }
inline double value(const Jet& x) { return x.value(); }

/// sgn with sgn(0) = +1 (the paper's σ ∈ {−1, +1}).
inline double sgn(double x) { return x < 0.0 ? -1.0 : 1.0; }

/// Builds a constant of type T "like" another value (same jet order).
inline double constant_like(double, double c) { return c; }
inline Jet constant_like(const Jet& like, double c) { return Jet(c, like.order()); }

/// sin and cos together on either scalar (one series recurrence for a Jet): `auto [s, c] = sin_cos(x);`.
template <class T>
struct SinCos {
  T sin, cos;
};
inline SinCos<double> sin_cos(double x) { return {std::sin(x), std::cos(x)}; }
inline SinCos<Jet> sin_cos(const Jet& x) {
  SinCos<Jet> r;
  sincos(x, r.sin, r.cos);
  return r;
}

/// sin x / x, smooth at 0 (Samson's tracker and similar laws).
inline double sinc(double x) { return std::abs(x) < 1e-4 ? 1.0 - x * x / 6.0 + x * x * x * x / 120.0 : std::sin(x) / x; }
// sinc(const Jet&) is in jet.hpp.

}  // namespace ntrailer
