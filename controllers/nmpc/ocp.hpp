// The optimal-control problem of the NMPC baseline (docs/baselines.md, "NMPC"), in multiple
// shooting on the full kinematics sampled by RK4 (common/discretization.hpp):
//   min  Σ_{k<H} ‖s_k − q_t(τ_k)‖²_Q + ‖u_k − u_t(τ_k)‖²_R + ‖s_H − q_t(τ_H)‖²_P
//   s.t. s_0 = q (the measurement),  s_{k+1} = F(s_k, u_k),  τ_k = t + kΔ,
//        |ω_0k| ≤ ω_max, |v_0k| ≤ v_max,  |u_k − u_{k−1}| ≤ rate·Δ (u_{−1}: the input applied last),
//        |β_i(s_k)| ≤ β_max (k = 1..H),   β_max = jack-knife limit − margin.
// Q weighs the last trailer's posture error and β − β_t (TrackingWeights, as in tvlqr). The
// terminal weight P is the cost-to-go of the LQ problem along the reference beyond the horizon
// (reference_lq.hpp: the Riccati recursion over `terminal_stages` more stages from τ_H), so that a
// short horizon behaves like a long one; with terminal_stages = 0, P = terminal · Q.
// One Gauss–Newton SQP iteration (the real-time iteration) linearises the shooting gaps and solves
// the box- and inequality-constrained QP of the step by the interior-point method, in one of two
// forms (QpForm): condensed — the states eliminated (δS = G δU + g), a dense QP in δU (qp.hpp),
// O(H³) — or stage-wise — states and inputs kept, the Newton systems by a Riccati recursion
// (stage_qp.hpp), O(H). The two give the same interior-point iterates up to round-off, with or
// without rate bounds; but condensing the unstable (reversing) prediction squares its growth in
// the Hessian (cond₂ up to 1e15 at H = 80), so at long horizons only the stage-wise form's
// round-off stays small: it is the default (docs/baselines.md §3). The cost is quadratic, so
// Gauss–Newton is its exact Hessian.
#pragma once

#include <limits>
#include <utility>

#include "ntrailer/baselines/reference_lq.hpp"
#include "nmpc/qp.hpp"
#include "nmpc/stage_qp.hpp"

namespace ntrailer::baselines {

namespace rti {  // the pieces of one real-time iteration (ocp_qp.cpp)
struct Linearization;
struct InputBounds;
struct Step;
}  // namespace rti

/// How the RTI's QP is formed and solved (ocp_qp.cpp). With rate bounds the stage-wise form
/// augments the state by the previous input and takes the rate rows as stage rows on (state, input)
/// (ocp_qp.cpp, solve_stagewise): the condensed form's rows and iterates.
enum class QpForm { condensed, riccati };

struct OcpParameters {
  TrackingWeights weights;
  int stages = 20;        // H (HΔ = 2 s)
  double stage_dt = 0.1;  // Δ [s]
  int substeps = 2;       // RK4 steps per stage
  double terminal = 1.0;    // the weight at the end of the terminal recursion (or P itself): terminal · Q
  int terminal_stages = 100;  // stages of the LQ recursion behind the horizon (0: none)
  double omega_max = 2.0, v_max = 1.0;  // actuator bounds [rad/s, m/s] (∞ allowed)
  double omega_rate_max = std::numeric_limits<double>::infinity(),
         v_rate_max = std::numeric_limits<double>::infinity();  // [rad/s², m/s²]
  double beta_max = 2.6;  // jack-knife limit 2.8 − margin 0.2 [rad]
  QpForm qp_form = QpForm::riccati;  // the accurate one at long horizons (docs/baselines.md §3)
};

/// The shooting nodes and controls of one horizon starting at t0, with the reference on its grid.
struct Trajectory {
  double t0 = 0.0;
  Matrix s;   // n×(H+1)
  Matrix u;   // 2×H
  Matrix xr;  // q_t(τ_k), n×(H+1)
  Matrix ur;  // u_t(τ_k), 2×H
  Matrix P;   // terminal weight (n×n)
};

/// One real-time iteration's QP in both forms (Ocp::qp_data), for the studies and tests of the
/// forms' accuracy: the stage-wise QP is the original one (inputs and states, the linearised
/// dynamics as equalities); the condensed one is in δU alone with δS = G δU + g.
struct RtiQp {
  StageQp stagewise;
  Qp condensed;
  Matrix G;
  Vector g;
};

/// The OCP's inequality rows (the constraints above but the dynamics) in one description, which the
/// RTI's QP in both forms (ocp_qp.cpp), the robust start's merit (sqp.cpp) and Ipopt's bounds
/// (ipopt_nlp.hpp) read. Three kinds of rows, each a block of lower and upper sides (±∞: no bound on
/// that side):
///   input:  on u_kj (2×H); column 0 is u_0's box with its rate against the input applied before
///           intersected (Ocp::first_input_bounds)
///   rate:   on u_kj − u_{k−1,j}, k = 1 … H−1 (2×(H−1), column k − 1; no columns without rate bounds)
///   joint:  on β_i(s_k) = s_k[i], i < N, k = 1 … H (N×H, column k − 1)
struct ConstraintRows {
  Matrix input_lo, input_hi, rate_lo, rate_hi, joint_lo, joint_hi;
};

struct IterationStats {
  int qp_iterations = 0;
  bool qp_converged = false;
  double gap_norm = 0.0;  // max |F(s_k, u_k) − s_{k+1}| before the step
  double step_norm = 0.0; // max |δu|
  bool line_search_failed = false;  // the robust start's line search found no step (sqp.hpp); else false
};

/// One Gauss–Newton step's direction at a horizon (Ocp::direction): δU, δS and the stats of the QP
/// that gave it (gap_norm: the gaps at the horizon, step_norm: max |δU|).
struct SqpDirection {
  Vector du, ds;  // 2H, n(H+1)
  IterationStats stats;
};

class Ocp {
 public:
  /// `model`: the prediction model (standard, or off-axle with the model's hitch offsets).
  Ocp(FullModel model, OcpParameters p);

  /// Nodes on the reference (s_0 = q), controls u_t projected into the bounds. `cache`: the
  /// terminal recursion's stages (per-run state, reused by later horizons on the same grid).
  Trajectory initial_guess(double t, const Vector& q, const FullReference& ref, StageCache& cache) const;
  /// The warm start for time t from a trajectory of an earlier time: nodes interpolated, controls
  /// held, the part beyond the old horizon taken from the reference.
  Trajectory shifted(const Trajectory& old, double t, const FullReference& ref, StageCache& cache) const;
  /// The cost of the trajectory (its own nodes, whatever the gaps).
  double cost(const Trajectory& z) const;
  /// Max |F(s_k, u_k) − s_{k+1}| and |s_0 − q|.
  double infeasibility(const Trajectory& z, const Vector& q) const;
  /// One Gauss–Newton SQP step in place; u_prev: the input applied before (for the rate bounds;
  /// ignored when the rates are unbounded), dt_prev the time since it was applied.
  IterationStats iterate(Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                         const QpOptions& qp = {}) const;

  /// The step iterate() takes at z, z unchanged; apply(z, d, α): z ← z + α·d (α = 1: iterate()'s).
  SqpDirection direction(const Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                         const QpOptions& qp = {}) const;
  void apply(Trajectory& z, const SqpDirection& d, double alpha = 1.0) const;

  /// The QP that iterate() would solve at z, in both forms (nothing solved, z unchanged).
  RtiQp qp_data(const Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev) const;

  /// Whether omega_rate_max or v_rate_max is finite.
  bool has_rate_bounds() const;
  /// The bounds (lower, upper) on the first input u_0: the input box, intersected with
  /// |u_0 − u_prev| ≤ rate·dt_prev when rates are bounded (the box alone where they are disjoint).
  std::pair<Input, Input> first_input_bounds(const Input& u_prev, double dt_prev) const;
  /// The inequality rows of the horizon after the input u_prev, applied dt_prev ago.
  ConstraintRows constraint_rows(const Input& u_prev, double dt_prev) const;

  const OcpParameters& parameters() const { return p_; }
  const FullModel& model() const { return model_; }
  int state_size() const { return model_.state_size(); }

 private:
  void fill_reference(Trajectory& z, const FullReference& ref, StageCache& cache) const;
  Input project(const Input& u) const;
  rti::InputBounds input_bounds(const Trajectory& z, const Input& u_prev, double dt_prev) const;
  rti::Step solve_condensed(const Trajectory& z, const rti::Linearization& lin, const rti::InputBounds& b,
                            const QpOptions& qo) const;
  rti::Step solve_stagewise(const Trajectory& z, const rti::Linearization& lin, const rti::InputBounds& b,
                            const QpOptions& qo) const;
  Qp condensed_qp(const Trajectory& z, const Matrix& G, const Vector& g, const rti::InputBounds& b) const;
  StageQp stagewise_qp(const Trajectory& z, const rti::Linearization& lin, const rti::InputBounds& b) const;

  FullModel model_;
  OcpParameters p_;
  Vector qdiag_, rdiag_;
  ReferenceLq terminal_lq_;
};

}  // namespace ntrailer::baselines
