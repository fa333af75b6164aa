#include "ntrailer/baselines/reference_lq.hpp"

#include <cmath>
#include <stdexcept>

#include "ntrailer/baselines/discretization.hpp"

namespace ntrailer::baselines {

ReferenceLq::ReferenceLq(const FullModel& model, int stages, double stage_dt, int substeps, Matrix Q, Matrix R,
                         double terminal)
    : model_(model), H_(stages), dt_(stage_dt), substeps_(substeps), Q_(std::move(Q)), R_(std::move(R)) {
  if (H_ < 1 || !(dt_ > 0.0) || substeps_ < 1 || !(terminal >= 0.0))
    throw std::invalid_argument("reference LQ: stages, substeps >= 1, stage_dt > 0, terminal >= 0 required");
  P_H_ = terminal * Q_;
}

RiccatiResult ReferenceLq::solve(double t, const FullReference& ref, StageCache& cache) const {
  const double tol = 1e-9 * dt_;
  while (!cache.empty() && cache.front().t < t - tol) cache.pop_front();
  if (!cache.empty() && std::abs(cache.front().t - t) > tol) cache.clear();  // off the grid: start over
  while (static_cast<int>(cache.size()) > H_) cache.pop_back();
  while (static_cast<int>(cache.size()) < H_) {
    const double tk = t + static_cast<double>(cache.size()) * dt_;
    const ReferencePoint r = ref.at(tk);
    DiscreteStep d = rk4_step_sensitivity(model_, r.q, r.u, dt_, substeps_);
    cache.push_back({tk, std::move(d.A), std::move(d.B)});
  }
  std::vector<Matrix> A(H_), B(H_);
  for (int k = 0; k < H_; ++k) {
    A[k] = cache[k].A;
    B[k] = cache[k].B;
  }
  return riccati_recursion(A, B, Q_, R_, P_H_);
}

}  // namespace ntrailer::baselines
