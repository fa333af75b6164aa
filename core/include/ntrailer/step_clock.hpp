// The clock that times every controller step of a run. Read twice per sample, it must cost far
// less than the cascade's step: std::chrono::steady_clock costs ~30 ns a read here (vDSO), two
// reads 4 % of Sim1's 1.65 µs per sample; the CPU's time-stamp counter (x86-64, rdtsc) ~10 ns.
// Ticks become seconds by the rate measured over the run against steady_clock (TickRate), so no
// fixed TSC frequency is assumed (only a constant one: the `constant_tsc` CPUs of the last 15 years).
// Elsewhere a tick is a steady_clock tick.
#pragma once

#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace ntrailer {

inline std::uint64_t step_clock_ticks() {
#if defined(__x86_64__) || defined(__i386__)
  return __rdtsc();
#else
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

/// Seconds per tick, measured from construction to seconds_per_tick() against steady_clock.
class TickRate {
 public:
  TickRate() : wall0_(std::chrono::steady_clock::now()), ticks0_(step_clock_ticks()) {}
  double seconds_per_tick() const {
    const std::uint64_t ticks = step_clock_ticks() - ticks0_;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
    return ticks > 0 ? s / static_cast<double>(ticks) : 0.0;
  }

 private:
  std::chrono::steady_clock::time_point wall0_;
  std::uint64_t ticks0_;
};

}  // namespace ntrailer
