// The LQ problem along the feasible reference: the sampled model linearised at (q_t(τ_k), u_t(τ_k))
// on the grid τ_k = t + kΔ, k = 0..H−1, and the Riccati recursion over it (riccati.hpp). The stages
// are kept in a cache handed in by the caller (per-run state): a receding horizon whose start moves
// along the grid linearises only the stages it has not seen, one per shift.
#pragma once

#include <deque>

#include "ntrailer/baselines/full_reference.hpp"
#include "ntrailer/baselines/riccati.hpp"

namespace ntrailer::baselines {

struct LinearizedStage {
  double t;
  Matrix A, B;  // ∂F/∂x, ∂F/∂u of the RK4 map at (q_t(t), u_t(t))
};
using StageCache = std::deque<LinearizedStage>;

class ReferenceLq {
 public:
  /// P_H = terminal · Q.
  ReferenceLq(const FullModel& model, int stages, double stage_dt, int substeps, Matrix Q, Matrix R, double terminal);

  /// K_0 and P_0 of the recursion over the H stages from t; `cache` brought to those stages.
  RiccatiResult solve(double t, const FullReference& ref, StageCache& cache) const;

  int stages() const { return H_; }
  double stage_dt() const { return dt_; }

 private:
  FullModel model_;
  int H_;
  double dt_;
  int substeps_;
  Matrix Q_, R_, P_H_;
};

}  // namespace ntrailer::baselines
