#include "tvlqr.hpp"

#include <cmath>
#include <stdexcept>

#include "ntrailer/baselines/discretization.hpp"

namespace ntrailer::baselines {

TvlqrController::TvlqrController(std::vector<double> lengths, TvlqrParameters p)
    : model_(std::move(lengths)), p_(p), Q_(p.weights.Q(model_.trailers())), R_(p.weights.R()) {
  if (p_.stages < 1 || !(p_.stage_dt > 0.0) || p_.substeps < 1 || !(p_.gain_period > 0.0) ||
      !(p_.sample_period > 0.0))
    throw std::invalid_argument("tvlqr: stages, substeps >= 1 and stage_dt, gain_period, sample_period > 0 required");
}

Matrix TvlqrController::gain(double t, const FullReference& ref, std::deque<Stage>& stages) const {
  const double tol = 1e-9 * p_.stage_dt;
  while (!stages.empty() && stages.front().t < t - tol) stages.pop_front();
  if (!stages.empty() && std::abs(stages.front().t - t) > tol) stages.clear();  // off the grid: start over
  while (static_cast<int>(stages.size()) < p_.stages) {
    const double tk = t + static_cast<double>(stages.size()) * p_.stage_dt;
    const ReferencePoint r = ref.at(tk);
    DiscreteStep d = rk4_step_sensitivity(model_, r.q, r.u, p_.stage_dt, p_.substeps);
    stages.push_back({tk, std::move(d.A), std::move(d.B)});
  }
  std::vector<Matrix> A(p_.stages), B(p_.stages);
  for (int k = 0; k < p_.stages; ++k) {
    A[k] = stages[k].A;
    B[k] = stages[k].B;
  }
  return riccati_recursion(A, B, Q_, R_, p_.terminal * Q_).K0;
}

Input TvlqrController::step(State& s, double t, const Vector& q, const FullReference& ref) const {
  if (s.gain_updates == 0 || t >= s.next_gain_time - 1e-12) {
    s.K = gain(t, ref, s.stages);
    s.next_gain_time = t + p_.gain_period;
    ++s.gain_updates;
  }
  const ReferencePoint r = ref.at(t);
  return ref.at(t + 0.5 * p_.sample_period).u - s.K * (q - r.q);
}

}  // namespace ntrailer::baselines
