#include "nmpc/ipopt_optimality.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <vector>

#include "nmpc/ipopt_nlp.hpp"

namespace ntrailer::baselines {
namespace {

using detail::OcpNlp;
using Ipopt::Index;

/// Whether v lies within tol·max(1, |side|) of a finite side.
bool at_side(double v, double side, double tol) {
  return std::abs(side) < 1e19 && std::abs(v - side) <= tol * std::max(1.0, std::abs(side));
}

/// The dense Jacobian of the constraints and the dense symmetric Hessian of the Lagrangian (σ = 1)
/// at w, from the NLP's own sparse evaluations.
std::pair<Matrix, Matrix> dense_derivatives(OcpNlp& nlp, const Vector& w, const Vector& lambda, Index nnz_jac,
                                            Index nnz_h) {
  const Index nv = static_cast<Index>(w.size()), m = static_cast<Index>(lambda.size());
  std::vector<Index> row(std::max(nnz_jac, nnz_h)), col(row.size());
  std::vector<double> val(row.size());
  Matrix J = Matrix::Zero(m, nv), W = Matrix::Zero(nv, nv);
  nlp.eval_jac_g(nv, w.data(), true, m, nnz_jac, row.data(), col.data(), nullptr);
  nlp.eval_jac_g(nv, w.data(), true, m, nnz_jac, nullptr, nullptr, val.data());
  for (Index e = 0; e < nnz_jac; ++e) J(row[e], col[e]) += val[e];
  nlp.eval_h(nv, w.data(), true, 1.0, m, lambda.data(), true, nnz_h, row.data(), col.data(), nullptr);
  nlp.eval_h(nv, w.data(), true, 1.0, m, lambda.data(), true, nnz_h, nullptr, nullptr, val.data());
  for (Index e = 0; e < nnz_h; ++e) {
    W(row[e], col[e]) += val[e];
    if (row[e] != col[e]) W(col[e], row[e]) += val[e];
  }
  return {J, W};
}

}  // namespace

OptimalityCheck optimality_check(const Ocp& ocp, const IpoptSolution& s, const Vector& q, const PreviousInput& previous,
                                 double tol) {
  Ipopt::SmartPtr<OcpNlp> nlp = new OcpNlp(ocp, s.z, q, previous, nullptr, IpoptOptions{});
  Index nv = 0, m = 0, nnz_jac = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp->get_nlp_info(nv, m, nnz_jac, nnz_h, style);
  Vector xl(nv), xu(nv), gl(m), gu(m), grad(nv), g(m);
  nlp->get_bounds_info(nv, xl.data(), xu.data(), m, gl.data(), gu.data());
  const Vector w = nlp->variables(s.z);
  nlp->eval_grad_f(nv, w.data(), true, grad.data());
  nlp->eval_g(nv, w.data(), true, m, g.data());
  const IpoptMultipliers& y = s.multipliers;
  const auto [J, W] = dense_derivatives(*nlp, w, y.lambda, nnz_jac, nnz_h);

  OptimalityCheck c;
  const Vector r = grad + J.transpose() * y.lambda - y.zl + y.zu;
  std::vector<Vector> active;  // the rows of the active constraints, in w
  for (Index i = 0; i < nv; ++i) {
    const bool fixed = xl[i] == xu[i];
    if (!fixed) c.stationarity = std::max(c.stationarity, std::abs(r[i]));
    if (fixed || at_side(w[i], xl[i], tol) || at_side(w[i], xu[i], tol)) {
      active.push_back(Vector::Unit(nv, i));
      c.active_bounds += fixed ? 0 : 1;
    }
  }
  for (Index i = 0; i < m; ++i) {
    c.feasibility = std::max({c.feasibility, gl[i] - g[i], g[i] - gu[i]});
    const bool equality = gl[i] == gu[i];
    if (equality || at_side(g[i], gl[i], tol) || at_side(g[i], gu[i], tol)) {
      active.push_back(J.row(i).transpose());
      c.active_rows += equality ? 0 : 1;
    }
  }
  Matrix Ct(nv, static_cast<Index>(active.size()));
  for (size_t j = 0; j < active.size(); ++j) Ct.col(static_cast<Index>(j)) = active[j];
  const Eigen::ColPivHouseholderQR<Matrix> qr(Ct);
  const Matrix Q = qr.householderQ();
  c.null_space = static_cast<int>(nv - qr.rank());
  const Matrix Z = Q.rightCols(c.null_space);
  c.reduced_eigenvalues = Eigen::SelfAdjointEigenSolver<Matrix>(Z.transpose() * W * Z).eigenvalues();
  return c;
}

}  // namespace ntrailer::baselines
