#include "ntrailer/baselines/full_reference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ntrailer/feasible_reference.hpp"

namespace ntrailer::baselines {

FullReference::FullReference(const Reference& reference, std::vector<double> lengths)
    : ref_(&reference), L_(std::move(lengths)), rest_time_(reference.duration()) {
  if (!std::isfinite(rest_time_)) return;
  // Back from T until the flat map is finite again (v_t > 0): 1e-9 T, doubling.
  for (double back = 1e-9 * std::max(1.0, rest_time_); back < rest_time_; back *= 2) {
    rest_ = flat(rest_time_ - back);
    if (rest_.q.allFinite() && rest_.u.allFinite()) {
      rest_time_ -= back;
      rest_.u.setZero();
      return;
    }
  }
  throw std::invalid_argument("FullReference: the reference is nowhere finite before its end");
}

FullReference FullReference::extended(const Reference& reference, std::vector<double> lengths, double horizon) {
  std::shared_ptr<const Reference> own = reference.extended(horizon);
  if (!own) return FullReference(reference, std::move(lengths));  // valid for all τ already
  FullReference r(*own, std::move(lengths));
  r.own_ = std::move(own);
  return r;
}

ReferencePoint FullReference::at(double t) const { return t < rest_time_ ? flat(t) : rest_; }

ReferencePoint FullReference::flat(double t) const {
  const int N = static_cast<int>(L_.size());
  const FeasibleConfiguration f = feasible_configuration(*ref_, L_, t);
  const Posture<double> p = ref_->posture(t);
  ReferencePoint r{Vector(N + 3), Input(f.omega[0], f.v[0])};
  for (int i = 0; i < N; ++i) r.q[i] = f.beta[i];
  r.q[N] = p.theta;
  r.q[N + 1] = p.x;
  r.q[N + 2] = p.y;
  return r;
}

}  // namespace ntrailer::baselines
