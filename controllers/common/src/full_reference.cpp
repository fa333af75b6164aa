#include "ntrailer/baselines/full_reference.hpp"

#include "ntrailer/feasible_reference.hpp"

namespace ntrailer::baselines {

FullReference::FullReference(const Reference& reference, std::vector<double> lengths)
    : ref_(&reference), L_(std::move(lengths)) {}

FullReference FullReference::extended(const Reference& reference, std::vector<double> lengths, double horizon) {
  std::shared_ptr<const Reference> own = reference.extended(horizon);
  if (!own) return FullReference(reference, std::move(lengths));  // valid for all τ already
  FullReference r(*own, std::move(lengths));
  r.own_ = std::move(own);
  return r;
}

ReferencePoint FullReference::at(double t) const {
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
