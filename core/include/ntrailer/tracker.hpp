// The Last-Trailer Posture Tracker (LTPT, Fig. 3): a tracking law for the last trailer treated as
// a unicycle. In: the reference q̄_t with its first two derivatives, the last-trailer posture q̄,
// time τ and σ. Out: (Φ_ω, Φ_v) = (ω_dN, v_dN), eqs. (12)–(13).
//
// Trackers are evaluated on double and on Jet (for exact β̇ by Taylor arithmetic). A tracker with
// internal dynamics (e.g. a dynamic extension) declares continuous states x_c and returns ẋ_c
// through the context; Atan2c instances declare memory slots. Both live outside the object, so one
// tracker object can serve many simulations at once. A tracker may publish named signals (e.g. VFO's
// θ_a) through the context; they reach the run's time series as columns tracker.<name> and cost
// nothing when nobody logs them (the context then has no place to write them).
#pragma once

#include <boost/config.hpp>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "ntrailer/atan2c.hpp"
#include "ntrailer/jet.hpp"
#include "ntrailer/posture.hpp"
#include "ntrailer/reference.hpp"
#include "ntrailer/scalar.hpp"

namespace ntrailer {

template <class T>
struct TrackerInput {
  ReferenceSample<T> ref;  // q̄_t, its derivatives, v_t, ω_t
  Posture<T> q;            // q̄ = (θ_N, x_N, y_N), measured
  T t{};                   // τ
  double sigma = 1.0;      // σ = sgn(v_tN)
};

template <class T>
struct TrackerOutput {
  T omega{};  // Φ_ω → ω_dN
  T v{};      // Φ_v → v_dN
};

/// Everything a tracker may keep between samples, handed in by the caller.
template <class T>
class TrackerContext {
 public:
  TrackerContext(std::span<const T> state, std::span<T> state_dot, std::span<Atan2cMemory> memory, bool write_memory,
                 std::span<double> signals = {})
      : x_(state), xdot_(state_dot), mem_(memory), sig_(signals), write_(write_memory) {}
  const T& state(int i) const { return x_[i]; }
  void set_state_dot(int i, const T& v) { xdot_[i] = v; }
  /// True when signals are logged at this evaluation (compute costly signals only then).
  bool logging() const { return !sig_.empty(); }
  /// Publishes signal i (Tracker::signal_names()[i]); ignored when not logging and on jets.
  void signal(int i, const T& v) {
    if constexpr (std::is_same_v<T, double>) {
      if (!sig_.empty()) sig_[i] = v;
    }
  }
  /// Atan2c instance `slot` (branch memory kept by the caller; first call nearest `anchor`).
  T atan2c(int slot, const T& y, const T& x, double anchor) {
    if constexpr (std::is_same_v<T, double>) {
      if (write_) return ntrailer::atan2c(y, x, mem_[slot], anchor);
      Atan2cMemory m = mem_[slot];
      return ntrailer::atan2c(y, x, m, anchor);
    } else {
      return ntrailer::atan2c(y, x, mem_[slot], anchor);
    }
  }

 private:
  std::span<const T> x_;
  std::span<T> xdot_;
  std::span<Atan2cMemory> mem_;
  std::span<double> sig_;
  bool write_;
};

class BOOST_SYMBOL_VISIBLE Tracker {
 public:
  virtual ~Tracker();
  /// Number of continuous states x_c (integrated by the controller between samples).
  virtual int state_size() const { return 0; }
  /// Number of Atan2c memories.
  virtual int memory_size() const { return 0; }
  /// Initial x_c given the first input (reset).
  virtual void initial_state(const TrackerInput<double>&, std::span<double>) const {}

  /// Names of the signals the law publishes through TrackerContext::signal.
  virtual std::vector<std::string> signal_names() const { return {}; }

  /// False for a tracker whose Jet evaluation is not meaningful (it cannot feed the exact β̇).
  virtual bool supports_jets() const { return true; }

  virtual TrackerOutput<double> evaluate(const TrackerInput<double>& in, TrackerContext<double>& ctx) const = 0;
  virtual TrackerOutput<Jet> evaluate(const TrackerInput<Jet>& in, TrackerContext<Jet>& ctx) const = 0;
};

}  // namespace ntrailer
