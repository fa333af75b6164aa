// Portable random draws: identical on every platform and standard library (std::normal_distribution
// is implementation-defined), so a seeded run or sweep is bit-reproducible anywhere.
#pragma once

#include <cmath>
#include <numbers>
#include <random>

namespace ntrailer {

/// Uniform in [0, 1) from the top 53 bits of a 64-bit engine's number (std::mt19937_64, or the
/// sweep's FirstDraws: the same numbers).
template <class Engine>
double uniform01(Engine& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

/// Standard normal by Box–Muller (one draw per call).
template <class Engine>
double standard_normal(Engine& g) {
  const double u1 = 1.0 - uniform01(g), u2 = uniform01(g);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace ntrailer
