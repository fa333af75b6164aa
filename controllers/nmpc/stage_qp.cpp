#include "nmpc/stage_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ntrailer::baselines {
namespace {

using Eigen::ArrayXd;
using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The lower Cholesky factor of a small symmetric positive semidefinite block whose pivots
/// round-off may cost their sign: near convergence the barrier weights of active rows reach 1e20
/// and more, and the Schur complements that cancel them carry errors of ε times that. A pivot
/// below 1e-14 of its row's diagonal is raised to it (a modification of the order of the
/// round-off, local to that pivot — a shift of the whole diagonal by the largest entry, as the
/// dense form's, would add ε·1e20 to every curvature of the stage).
MatrixXd pivot_floored_cholesky(const MatrixXd& M) {
  const Eigen::Index n = M.rows();
  MatrixXd L = MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double d = M(j, j) - L.row(j).head(j).squaredNorm();
    const double floor = std::max(1e-14 * std::abs(M(j, j)), std::numeric_limits<double>::min());
    if (!std::isfinite(d)) throw std::runtime_error("solve_stage_qp: non-finite stage block");
    L(j, j) = std::sqrt(std::max(d, floor));
    for (Eigen::Index i = j + 1; i < n; ++i) L(i, j) = (M(i, j) - L.row(i).head(j).dot(L.row(j).head(j))) / L(j, j);
  }
  return L;
}

/// The stage-wise form: variables w = (u_0 … u_{H−1}, x_1 … x_H), rows (u box, x bounds, general
/// rows of every stage); the Newton system by the Riccati recursion of stage_qp.hpp.
class StageKkt final : public KktSystem {
 public:
  explicit StageKkt(const StageQp& qp)
      : qp_(qp),
        H_(static_cast<int>(qp.stages.size())),
        nx_(static_cast<int>(qp.x0.size())),
        nu_(static_cast<int>(qp.stages.front().B.cols())),
        goff_(H_ + 1),
        L_(H_),
        y_(H_) {
    goff_[0] = (nu_ + nx_) * H_;
    for (int k = 0; k < H_; ++k) goff_[k + 1] = goff_[k] + static_cast<int>(qp.stages[k].lg.size());
  }

  int variables() const override { return (nu_ + nx_) * H_; }
  int rows() const override { return goff_[H_]; }
  int box_rows() const override { return nu_ * H_; }

  VectorXd start(const VectorXd& box) const override {
    VectorXd w(variables());
    w.head(nu_ * H_) = box;
    VectorXd x = qp_.x0;
    for (int k = 0; k < H_; ++k) {
      const QpStage& s = qp_.stages[k];
      x = s.A * x + s.B * box.segment(nu_ * k, nu_) + s.c;
      w.segment(xo(k), nx_) = x;
    }
    return w;
  }
  VectorXd apply(const VectorXd& w) const override {
    VectorXd y(rows());
    y.head(variables()) = w;
    for (int k = 0; k < H_; ++k) {
      const QpStage& s = qp_.stages[k];
      if (ng(k) == 0) continue;
      auto yg = y.segment(goff_[k], ng(k));
      yg.noalias() = s.Dg * w.segment(nu_ * k, nu_);
      if (k > 0) yg.noalias() += s.Cg * w.segment(xo(k - 1), nx_);
    }
    return y;
  }
  VectorXd transpose_apply(const VectorXd& y) const override {
    VectorXd r = y.head(variables());
    for (int k = 0; k < H_; ++k) {
      const QpStage& s = qp_.stages[k];
      if (ng(k) == 0) continue;
      const auto yg = y.segment(goff_[k], ng(k));
      r.segment(nu_ * k, nu_).noalias() += s.Dg.transpose() * yg;
      if (k > 0) r.segment(xo(k - 1), nx_).noalias() += s.Cg.transpose() * yg;
    }
    return r;
  }
  VectorXd gradient(const VectorXd& w) const override {
    VectorXd g(variables());
    for (int k = 0; k < H_; ++k) {
      const QpStage& s = qp_.stages[k];
      g.segment(nu_ * k, nu_) = s.R * w.segment(nu_ * k, nu_) + s.r;
      g.segment(xo(k), nx_) = s.Q * w.segment(xo(k), nx_) + s.q;
    }
    return g;
  }
  /// The gradient reduced by the dynamics (the condensed form's gradient): the adjoint λ_k backward,
  /// ∂/∂u_k = v_{u_k} + B_kᵀ λ_{k+1},  λ_k = v_{x_k} + A_kᵀ λ_{k+1},  λ_H = v_{x_H}.
  double dual_norm(const VectorXd& v) const override {
    VectorXd lambda = v.segment(xo(H_ - 1), nx_);
    double m = 0.0;
    for (int k = H_ - 1; k >= 0; --k) {
      const QpStage& s = qp_.stages[k];
      m = std::max(m, (v.segment(nu_ * k, nu_) + s.B.transpose() * lambda).cwiseAbs().maxCoeff());
      if (k > 0) lambda = v.segment(xo(k - 1), nx_) + s.A.transpose() * lambda;
    }
    return m;
  }
  double gradient_scale() const override { return dual_norm(gradient(start(VectorXd::Zero(nu_ * H_)))); }

  /// Backward over the stages: the stage block [R̄ S̄; S̄ᵀ Q̃ + AᵀPA] (R̄ = R̃ + BᵀPB, S̄ = S̃ + BᵀPA)
  /// by one Cholesky L = [L_uu 0; L_xu L_xx]; its Schur complement L_xx L_xxᵀ is P_k — the cost-to-go
  /// as a Cholesky computes it (positive semidefinite by construction, the factorisation shifted
  /// as the dense form's when round-off costs it its definiteness). Stage 0: the R̄ block alone.
  void factorize(const ArrayXd& D) override {
    MatrixXd P = state_hessian(H_, D), PA, PB;
    for (int k = H_ - 1; k >= 0; --k) {
      const QpStage& s = qp_.stages[k];
      PA.noalias() = P * s.A;
      PB.noalias() = P * s.B;
      MatrixXd M(k > 0 ? nu_ + nx_ : nu_, k > 0 ? nu_ + nx_ : nu_);
      auto Ruu = M.topLeftCorner(nu_, nu_);
      Ruu = s.R;
      Ruu.diagonal() += D.segment(nu_ * k, nu_).matrix();
      Ruu.noalias() += s.B.transpose() * PB;
      if (ng(k) > 0) Ruu.noalias() += s.Dg.transpose() * D.segment(goff_[k], ng(k)).matrix().asDiagonal() * s.Dg;
      if (k > 0) {
        auto Sxu = M.bottomLeftCorner(nx_, nu_);  // S̄ᵀ
        Sxu.noalias() = PA.transpose() * s.B;
        if (ng(k) > 0) Sxu.noalias() += s.Cg.transpose() * D.segment(goff_[k], ng(k)).matrix().asDiagonal() * s.Dg;
        M.bottomRightCorner(nx_, nx_) = state_hessian(k, D);
        M.bottomRightCorner(nx_, nx_).noalias() += s.A.transpose() * PA;
      }
      L_[k] = pivot_floored_cholesky(M);
      if (k > 0) P.noalias() = L_[k].bottomRightCorner(nx_, nx_) * L_[k].bottomRightCorner(nx_, nx_).transpose();
    }
  }
  /// Backward: with l = −rhs and p the linear term of the cost-to-go, y_k = L_uu⁻¹ (l_u + Bᵀp),
  /// p_k = l_x + Aᵀp − L_xu y_k; forward: Δu_k = −L_uu⁻ᵀ (L_xuᵀ Δx_k + y_k), Δx_{k+1} = A Δx_k + B Δu_k.
  VectorXd solve(const VectorXd& rhs) const override {
    VectorXd p = -rhs.segment(xo(H_ - 1), nx_);
    for (int k = H_ - 1; k >= 0; --k) {
      const QpStage& s = qp_.stages[k];
      y_[k] = -rhs.segment(nu_ * k, nu_) + s.B.transpose() * p;
      L_[k].topLeftCorner(nu_, nu_).triangularView<Eigen::Lower>().solveInPlace(y_[k]);
      if (k > 0) p = -rhs.segment(xo(k - 1), nx_) + s.A.transpose() * p - L_[k].bottomLeftCorner(nx_, nu_) * y_[k];
    }
    VectorXd d(variables()), dx = VectorXd::Zero(nx_);
    for (int k = 0; k < H_; ++k) {
      const QpStage& s = qp_.stages[k];
      VectorXd du = y_[k];
      if (k > 0) du.noalias() += L_[k].bottomLeftCorner(nx_, nu_).transpose() * dx;
      L_[k].topLeftCorner(nu_, nu_).transpose().triangularView<Eigen::Upper>().solveInPlace(du);
      du = -du;
      dx = s.A * dx + s.B * du;
      d.segment(nu_ * k, nu_) = du;
      d.segment(xo(k), nx_) = dx;
    }
    return d;
  }
  double objective(const VectorXd& w) const override {
    const VectorXd g = gradient(w);
    double J = 0.0;
    for (int k = 0; k < H_; ++k) {
      const QpStage& s = qp_.stages[k];
      J += 0.5 * w.segment(nu_ * k, nu_).dot(g.segment(nu_ * k, nu_) + s.r) +
           0.5 * w.segment(xo(k), nx_).dot(g.segment(xo(k), nx_) + s.q);
    }
    return J;
  }

 private:
  int xo(int k) const { return nu_ * H_ + nx_ * k; }  // offset of x_{k+1}
  int ng(int k) const { return goff_[k + 1] - goff_[k]; }
  /// The Hessian of the cost and barrier in x_j (j = 1 … H): Q_{j−1} + D_x + Cg_jᵀ D_g Cg_j.
  MatrixXd state_hessian(int j, const ArrayXd& D) const {
    MatrixXd M = qp_.stages[j - 1].Q;
    M.diagonal() += D.segment(xo(j - 1), nx_).matrix();
    if (j < H_ && ng(j) > 0)
      M.noalias() += qp_.stages[j].Cg.transpose() * D.segment(goff_[j], ng(j)).matrix().asDiagonal() * qp_.stages[j].Cg;
    return M;
  }

  const StageQp& qp_;
  int H_, nx_, nu_;
  std::vector<int> goff_;
  std::vector<MatrixXd> L_;           // the stage blocks' Cholesky factors
  mutable std::vector<VectorXd> y_;   // per solve: L_uu⁻¹ (l_u + Bᵀp)
};

void check_sizes(const StageQp& qp) {
  const auto n = qp.x0.size();
  if (qp.stages.empty() || n == 0) throw std::invalid_argument("solve_stage_qp: no stages or no state");
  const auto m = qp.stages.front().B.cols();
  for (const QpStage& s : qp.stages) {
    const auto ng = s.lg.size();
    if (s.A.rows() != n || s.A.cols() != n || s.B.rows() != n || s.B.cols() != m || s.c.size() != n ||
        s.R.rows() != m || s.R.cols() != m || s.r.size() != m || s.Q.rows() != n || s.Q.cols() != n ||
        s.q.size() != n || s.lbu.size() != m || s.ubu.size() != m || s.lbx.size() != n || s.ubx.size() != n ||
        s.ug.size() != ng || s.Cg.rows() != ng || s.Dg.rows() != ng || (ng > 0 && (s.Cg.cols() != n || s.Dg.cols() != m)))
      throw std::invalid_argument("solve_stage_qp: inconsistent sizes");
  }
}

}  // namespace

QpResult solve_stage_qp(const StageQp& qp, const QpOptions& opt) {
  check_sizes(qp);
  StageKkt kkt(qp);
  const int H = static_cast<int>(qp.stages.size()), n = static_cast<int>(qp.x0.size());
  const int m = static_cast<int>(qp.stages.front().B.cols());
  ArrayXd lo(kkt.rows()), hi(kkt.rows());
  for (int k = 0; k < H; ++k) {
    const QpStage& s = qp.stages[k];
    lo.segment(m * k, m) = s.lbu.array();
    hi.segment(m * k, m) = s.ubu.array();
    lo.segment(m * H + n * k, n) = s.lbx.array();
    hi.segment(m * H + n * k, n) = s.ubx.array();
  }
  for (int k = 0, off = (m + n) * H; k < H; off += static_cast<int>(qp.stages[k].lg.size()), ++k) {
    const QpStage& s = qp.stages[k];
    const auto ng = s.lg.size();
    if (ng == 0) continue;
    // The rows are linear in the variables; x_0 is not one: at stage 0 its term moves to the sides.
    const VectorXd fixed = k == 0 ? VectorXd(s.Cg * qp.x0) : VectorXd::Zero(ng);
    lo.segment(off, ng) = s.lg.array() - fixed.array();
    hi.segment(off, ng) = s.ug.array() - fixed.array();
  }
  if ((lo > hi).any()) throw std::invalid_argument("solve_stage_qp: a lower side above its upper side");
  return interior_point(kkt, lo, hi, opt);
}

}  // namespace ntrailer::baselines
