// β_t of the flatness chain (feasible_reference.hpp) along a run sampled forward in time, with its
// at-rest limit. Where the reference is at rest (v_t = ω_t = 0: after the end of a path, at a
// cusp's instant) the chain is 0/0: β_tN = atan2(σ L_N ω_t, σ v_t) = atan2(0, 0) and its derivative
// (x y' − y x') / (x² + y²) = 0/0, so β_t,N−1 … β_t1 are NaN for N ≥ 2 (and β_tN reads 0, not its
// limit atan(σ L_N κ)). β_t depends on the path only, not on its timing (numerator and denominator
// of each atan2 scale alike when the clock is re-timed), so its limit at a stop is the value it had
// while the reference moved towards it: the joints of the rest posture are the last moving values,
// held. Before the reference has moved at all (a path starting from rest) nothing is held: the
// chain's own values (NaN for N ≥ 2) until it moves.
//
// The held values are those of the last moving time seen, computed when first asked for: pass(t)
// notes a time without computing the chain (a run whose log computes β_t elsewhere, on the output
// thread), and a later beta() is what it would have been had beta(t) been called instead.
#pragma once

#include <optional>
#include <vector>

#include "ntrailer/reference.hpp"

namespace ntrailer {

class RestingChain {
 public:
  RestingChain(const Reference& ref, std::vector<double> lengths) : ref_(ref), lengths_(std::move(lengths)) {}
  /// β_t1 … β_tN at t (non-decreasing from call to call): the chain where the reference moves, the
  /// last moving values where it is at rest.
  const std::vector<double>& beta(double t);
  /// t seen as by beta(t), the chain not computed (only whether the reference moves at t).
  void pass(double t);

 private:
  bool at_rest(double t) const;

  const Reference& ref_;
  std::vector<double> lengths_;
  std::optional<double> moving_t_;  // the last moving time seen (none: no motion yet)
  bool held_current_ = false;       // held_ is the chain at *moving_t_
  std::vector<double> held_;        // the last moving values
  std::vector<double> unheld_;      // the chain at rest before any motion
};

}  // namespace ntrailer
