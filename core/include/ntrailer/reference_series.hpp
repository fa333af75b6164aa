// What a reference built on its Taylor series (a path, a trace) derives from ReferenceJets: the
// tracker's sample (q, q̇, q̈ from the coefficients 0–2) and the motion series the flatness chain reads.
#pragma once

#include <stdexcept>
#include <string>

#include "ntrailer/reference.hpp"

namespace ntrailer {

/// q̄_t, q̇_t, q̈_t, v_t, ω_t from jets of order ≥ 2.
inline ReferenceSample<double> sample_of(const ReferenceJets& j) {
  ReferenceSample<double> r;
  r.q = {j.theta[0], j.x[0], j.y[0]};
  r.dq = {j.theta[1], j.x[1], j.y[1]};
  r.ddq = {2 * j.theta[2], 2 * j.x[2], 2 * j.y[2]};
  r.v = j.v[0];
  r.omega = j.omega[0];
  return r;
}

/// Reference::motion for a reference whose series stop at Jet::kMaxOrder (N ≤ 24 trailers).
template <class R>
void motion_of(const R& ref, double t, int order, std::span<double> omega, std::span<double> v) {
  if (order > Jet::kMaxOrder)
    throw std::invalid_argument("this reference has Taylor series up to order " + std::to_string(Jet::kMaxOrder) +
                                " (N <= " + std::to_string(Jet::kMaxOrder) + " trailers)");
  const ReferenceJets j = ref.jets(t, order);
  for (int k = 0; k <= order; ++k) omega[k] = j.omega[k], v[k] = j.v[k];
}

}  // namespace ntrailer
