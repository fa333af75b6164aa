// The optimal-control problem of ocp.hpp as Ipopt's TNLP (ipopt_ocp.hpp describes the variables,
// constraints, derivatives and warm start): used by solve_with_ipopt and by the optimality check of
// a solution (ipopt_optimality.cpp), which evaluates the same gradient, Jacobian and Hessian. Only
// the files of the Ipopt path include it.
#pragma once

#include <IpTNLP.hpp>
#include <cmath>
#include <utility>

#include "nmpc/ipopt_ocp.hpp"
#include "ntrailer/baselines/discretization.hpp"

namespace ntrailer::baselines::detail {

using Ipopt::Index;
using Ipopt::Number;

constexpr Number kInf = 2e19;  // beyond Ipopt's nlp_*_bound_inf (1e19): no bound

class OcpNlp final : public Ipopt::TNLP {
 public:
  OcpNlp(const Ocp& ocp, const Trajectory& guess, const Vector& q, const PreviousInput& previous,
         const IpoptMultipliers* warm, const IpoptOptions& o)
      : ocp_(ocp),
        p_(ocp.parameters()),
        z_(guess),
        q_(q),
        previous_(previous),
        warm_(warm),
        o_(o),
        n_(ocp.state_size()),
        H_(p_.stages),
        rate_rows_(ocp.has_rate_bounds() ? 2 * (H_ - 1) : 0),
        qd_(p_.weights.Q(n_ - 3).diagonal()),
        rd_(p_.weights.R().diagonal()) {}

  IpoptSolution solution;

  /// w of a trajectory: its nodes, then its controls (s_0 as it is).
  Vector variables(const Trajectory& z) const {
    Vector w(n_ * (H_ + 1) + 2 * H_);
    Eigen::Map<Matrix>(w.data(), n_, H_ + 1) = z.s;
    Eigen::Map<Matrix>(w.data() + n_ * (H_ + 1), 2, H_) = z.u;
    return w;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = n_ * (H_ + 1) + 2 * H_;
    m = n_ * H_ + rate_rows_;
    nnz_jac = H_ * (n_ * n_ + n_ + 2 * n_) + 2 * rate_rows_;
    nnz_h = hessian_exact() ? H_ * block_entries(n_ + 2) + block_entries(n_) : 0;
    style = C_STYLE;
    return true;
  }

  /// The variables' bounds and the rows' sides from the OCP's one description (Ocp::constraint_rows):
  /// s_0 fixed to q, β_i(s_k) on the nodes, the inputs' box (u_0's with its rate), the gaps = 0, then
  /// the rate rows.
  bool get_bounds_info(Index, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    const ConstraintRows rows = ocp_.constraint_rows(previous_.u, previous_.dt);
    const int N = n_ - 3, uoff = n_ * (H_ + 1);
    for (int k = 0; k <= H_; ++k)
      for (int i = 0; i < n_; ++i) {
        const int j = n_ * k + i;
        if (k == 0) xl[j] = xu[j] = q_[i];  // s_0 = q
        else if (i < N) xl[j] = side(rows.joint_lo(i, k - 1)), xu[j] = side(rows.joint_hi(i, k - 1));
        else xl[j] = -kInf, xu[j] = kInf;
      }
    for (int j = 0; j < 2 * H_; ++j) xl[uoff + j] = side(rows.input_lo(j)), xu[uoff + j] = side(rows.input_hi(j));
    for (Index i = 0; i < n_ * H_; ++i) gl[i] = gu[i] = 0.0;
    for (Index i = n_ * H_; i < m; ++i)  // −rate·Δ ≤ u_k − u_{k−1} ≤ rate·Δ, k = 1 … H−1: row 2(k − 1) + j
      gl[i] = side(rows.rate_lo(i - n_ * H_)), gu[i] = side(rows.rate_hi(i - n_ * H_));
    return true;
  }

  bool get_starting_point(Index nv, bool init_x, Number* x, bool init_z, Number* zl, Number* zu, Index m,
                          bool init_lambda, Number* lambda) override {
    if (!init_x || ((init_z || init_lambda) && warm_ == nullptr)) return false;
    if (init_z) {
      Eigen::Map<Vector>(zl, nv) = warm_->zl;
      Eigen::Map<Vector>(zu, nv) = warm_->zu;
    }
    if (init_lambda) Eigen::Map<Vector>(lambda, m) = warm_->lambda;
    Eigen::Map<Matrix>(x, n_, H_ + 1) = z_.s;
    Eigen::Map<Matrix>(x + n_ * (H_ + 1), 2, H_) = z_.u;
    for (int i = 0; i < n_; ++i) x[i] = q_[i];
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = ocp_.cost(with(x));
    return true;
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    const Trajectory z = with(x);
    for (int k = 0; k <= H_; ++k) {
      const Vector e = z.s.col(k) - z.xr.col(k);
      const Vector gk = k < H_ ? Vector(2.0 * qd_.cwiseProduct(e)) : Vector(2.0 * z.P * e);
      Eigen::Map<Vector>(g + n_ * k, n_) = gk;
    }
    for (int k = 0; k < H_; ++k)
      Eigen::Map<Vector>(g + n_ * (H_ + 1) + 2 * k, 2) = 2.0 * rd_.cwiseProduct(z.u.col(k) - z.ur.col(k));
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    const Trajectory z = with(x);
    for (int k = 0; k < H_; ++k)
      Eigen::Map<Vector>(g + n_ * k, n_) =
          rk4_step(ocp_.model(), z.s.col(k), z.u.col(k), p_.stage_dt, p_.substeps) - z.s.col(k + 1);
    for (int r = 0; r < rate_rows_; ++r) g[n_ * H_ + r] = x[rate_column(r)] - x[rate_column(r) - 2];
    return true;
  }

  // Row block k (gap k): ∂/∂s_k = A_k (dense), ∂/∂s_{k+1} = −I, ∂/∂u_k = B_k; then the rate rows
  // (stage k ≥ 1, channel j): ∂/∂u_kj = 1, ∂/∂u_{k−1,j} = −1 (linear: constant entries).
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* row, Index* col, Number* val) override {
    const int uoff = n_ * (H_ + 1);
    if (val == nullptr) {
      Index e = 0;
      for (int k = 0; k < H_; ++k)
        for (int i = 0; i < n_; ++i) {
          for (int j = 0; j < n_; ++j) row[e] = n_ * k + i, col[e++] = n_ * k + j;
          row[e] = n_ * k + i, col[e++] = n_ * (k + 1) + i;
          for (int j = 0; j < 2; ++j) row[e] = n_ * k + i, col[e++] = uoff + 2 * k + j;
        }
      for (int r = 0; r < rate_rows_; ++r) {
        row[e] = n_ * H_ + r, col[e++] = rate_column(r);
        row[e] = n_ * H_ + r, col[e++] = rate_column(r) - 2;
      }
      return true;
    }
    const Trajectory z = with(x);
    Index e = 0;
    for (int k = 0; k < H_; ++k) {
      const DiscreteStep d = rk4_step_sensitivity(ocp_.model(), z.s.col(k), z.u.col(k), p_.stage_dt, p_.substeps);
      for (int i = 0; i < n_; ++i) {
        for (int j = 0; j < n_; ++j) val[e++] = d.A(i, j);
        val[e++] = -1.0;
        for (int j = 0; j < 2; ++j) val[e++] = d.B(i, j);
      }
    }
    for (int r = 0; r < rate_rows_; ++r) val[e++] = 1.0, val[e++] = -1.0;
    return true;
  }

  // The Lagrangian's Hessian σ∇²J + Σ_k λ_kᵀ∇²F_k (the rate rows are linear): per stage k < H the
  // lower triangle of the dense block on (s_k, u_k) — σ·2 diag(Q, R) plus ∇²(λ_kᵀF)(s_k, u_k)
  // (rk4_step_weighted_hessian) — then σ(P + Pᵀ) on s_H. Within a block s_k's columns precede u_k's
  // in w, so the block's lower triangle is w's.
  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool, Index, Index* row,
              Index* col, Number* val) override {
    const int uoff = n_ * (H_ + 1);
    auto index = [&](int k, int a) { return a < n_ ? n_ * k + a : uoff + 2 * k + (a - n_); };
    Index e = 0;
    if (val == nullptr) {
      for (int k = 0; k <= H_; ++k)
        for (int a = 0; a < (k < H_ ? n_ + 2 : n_); ++a)
          for (int b = 0; b <= a; ++b) row[e] = index(k, a), col[e++] = index(k, b);
      return true;
    }
    const Trajectory z = with(x);
    for (int k = 0; k <= H_; ++k) {
      Matrix block = Matrix::Zero(k < H_ ? n_ + 2 : n_, k < H_ ? n_ + 2 : n_);
      if (k < H_) {
        const Eigen::Map<const Vector> lk(lambda + n_ * k, n_);
        if ((lk.array() != 0.0).any())
          block = rk4_step_weighted_hessian(ocp_.model(), z.s.col(k), z.u.col(k), p_.stage_dt, p_.substeps, lk);
        block.diagonal().head(n_) += 2.0 * sigma * qd_;
        block.diagonal().tail(2) += 2.0 * sigma * rd_;
      } else {
        block = sigma * (z.P + z.P.transpose());
      }
      for (int a = 0; a < block.rows(); ++a)
        for (int b = 0; b <= a; ++b) val[e++] = block(a, b);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index nv, const Number* x, const Number* zl, const Number* zu,
                         Index m, const Number*, const Number* lambda, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution.z = with(x);
    solution.multipliers = {Eigen::Map<const Vector>(zl, nv), Eigen::Map<const Vector>(zu, nv),
                            Eigen::Map<const Vector>(lambda, m)};
    solution.cost = obj;
    solution.solved = status == Ipopt::SUCCESS;
  }

 private:
  bool hessian_exact() const { return o_.hessian == IpoptHessian::exact; }
  /// A side of a row as Ipopt takes it: ±∞ beyond its nlp_*_bound_inf.
  static Number side(double b) { return std::isfinite(b) ? b : (b > 0 ? kInf : -kInf); }
  static Index block_entries(int size) { return size * (size + 1) / 2; }
  /// The variable u_kj of rate row r = 2(k − 1) + j (its partner u_{k−1,j} two columns before).
  int rate_column(int r) const { return n_ * (H_ + 1) + 2 + r; }
  /// The guess with its nodes and controls replaced by x.
  Trajectory with(const Number* x) const {
    Trajectory z = z_;
    z.s = Eigen::Map<const Matrix>(x, n_, H_ + 1);
    z.u = Eigen::Map<const Matrix>(x + n_ * (H_ + 1), 2, H_);
    return z;
  }

  const Ocp& ocp_;
  const OcpParameters& p_;
  Trajectory z_;
  Vector q_;
  PreviousInput previous_;
  const IpoptMultipliers* warm_;
  IpoptOptions o_;
  int n_, H_, rate_rows_;
  Vector qd_, rd_;  // the diagonals of Q and R (built once: every callback reads them)
};

}  // namespace ntrailer::baselines::detail
