// Mehrotra's predictor–corrector primal–dual interior-point method for a convex QP
//   min ½ xᵀHx + gᵀx   s.t.   lo ≤ J x ≤ hi   (±∞ sides allowed)   [and E x = e, see below],
// shared by the two forms of the NMPC's QP: the dense condensed one (qp.hpp) and the stage-wise
// one solved by a Riccati recursion (stage_qp.hpp). Every finite side j of a row gets a slack
// s_j > 0 and a multiplier z_j > 0; each iteration solves the reduced Newton system
//   (H + Jᵀ D J) Δx = r,   D = Z_l S_l⁻¹ + Z_u S_u⁻¹,
// factorised once for the predictor and the corrector. How that system is built, factorised and
// solved is the form's own (KktSystem): dense Cholesky, or — with the linear dynamics E x = e of a
// stage-wise problem, which the start satisfies and every Newton direction keeps (E Δx = 0) — the
// Riccati recursion on the stages. The first box_rows() rows are bounds on variables themselves:
// the start is strictly inside them, their residual stays zero, and so every iterate — hence the
// solution — satisfies them to round-off (no clipping anywhere).
#pragma once

#include <Eigen/Dense>

namespace ntrailer::baselines {

struct QpOptions {
  int max_iterations = 60;
  double tolerance = 1e-10;  // on the scaled KKT residuals and the mean complementarity
  /// A floor on the corrector's centring target σμ (0: none, Mehrotra's rule as is). Without it,
  /// once the dual residual sits at its round-off floor just above the tolerance the method keeps
  /// driving μ down (by ≈ 200× an iteration, σ → 1e-17), the barrier weights of active rows pass
  /// 1e20 and the Newton directions lose their accuracy: the residual then grows by orders of
  /// magnitude and the QP ends at the iteration limit (tight rate bounds, docs/baselines.md §3).
  /// A floor of tolerance / 10 (the default) stops μ there.
  double centring_floor = 1e-11;
};

struct QpResult {
  Eigen::VectorXd x;
  int iterations = 0;
  bool converged = false;
  double objective = 0.0;
  Eigen::VectorXd multipliers;  // per row of J: z_u − z_l (> 0: upper bound active)
};

/// The linear algebra of one QP form.
class KktSystem {
 public:
  virtual ~KktSystem() = default;
  virtual int variables() const = 0;
  virtual int rows() const = 0;
  /// Rows 0 … box_rows()−1 are variables themselves (row i: the i-th box variable).
  virtual int box_rows() const = 0;
  /// The starting point, given the box variables' values.
  virtual Eigen::VectorXd start(const Eigen::VectorXd& box) const = 0;
  virtual Eigen::VectorXd apply(const Eigen::VectorXd& x) const = 0;            // J x (linear)
  virtual Eigen::VectorXd transpose_apply(const Eigen::VectorXd& w) const = 0;  // Jᵀ w
  virtual Eigen::VectorXd gradient(const Eigen::VectorXd& x) const = 0;         // H x + g
  /// max |·| of a gradient on the feasible set: the vector itself, or reduced by E x = e.
  virtual double dual_norm(const Eigen::VectorXd& v) const = 0;
  /// The scale of the dual tolerance: the dual norm of the gradient where the box variables are 0.
  virtual double gradient_scale() const = 0;
  /// H + Jᵀ diag(D) J, factorised; solve() then returns the Newton direction for a right-hand side.
  virtual void factorize(const Eigen::ArrayXd& D) = 0;
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const = 0;
  virtual double objective(const Eigen::VectorXd& x) const = 0;
};

/// Cholesky of a symmetric positive (semi)definite M. Near convergence the barrier weights D span
/// many decades and round-off can cost the factorisation its definiteness: a diagonal shift of
/// 1e-14…1e-8 of the largest entry then restores it (M is shifted in place). Throws
/// std::runtime_error("<what> not positive definite") if none does.
Eigen::LLT<Eigen::MatrixXd> shifted_cholesky(Eigen::MatrixXd& M, const char* what);

/// lo, hi: the rows' sides (size kkt.rows(), lo ≤ hi checked by the caller).
QpResult interior_point(KktSystem& kkt, const Eigen::ArrayXd& lo, const Eigen::ArrayXd& hi, const QpOptions& options);

}  // namespace ntrailer::baselines
