#include "qp_reference.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

namespace ntrailer::baselines::test {
namespace {

using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

/// One row of the QP over w: coefficients (variable, value) and its sides.
struct Row {
  std::vector<std::pair<int, long double>> a;
  long double lo, hi;
};

/// The rows in solve_stage_qp's order: u boxes, x bounds, then every stage's general rows
/// Dg u_k + Cg x_k (at stage 0, Cg x_0 moves to the sides).
std::vector<Row> rows(const StageQp& qp) {
  const int H = static_cast<int>(qp.stages.size()), n = static_cast<int>(qp.x0.size());
  const int m = static_cast<int>(qp.stages.front().B.cols());
  std::vector<Row> r;
  for (int k = 0; k < H; ++k)
    for (int i = 0; i < m; ++i) r.push_back({{{m * k + i, 1.0L}}, qp.stages[k].lbu[i], qp.stages[k].ubu[i]});
  for (int k = 0; k < H; ++k)
    for (int i = 0; i < n; ++i) r.push_back({{{m * H + n * k + i, 1.0L}}, qp.stages[k].lbx[i], qp.stages[k].ubx[i]});
  for (int k = 0; k < H; ++k) {
    const QpStage& s = qp.stages[k];
    for (Eigen::Index j = 0; j < s.lg.size(); ++j) {
      Row row{{}, s.lg[j], s.ug[j]};
      for (int i = 0; i < m; ++i) row.a.push_back({m * k + i, s.Dg(j, i)});
      long double fixed = 0.0L;
      for (int i = 0; i < n; ++i) {
        if (k > 0) row.a.push_back({m * H + n * (k - 1) + i, s.Cg(j, i)});
        else fixed += static_cast<long double>(s.Cg(j, i)) * qp.x0[i];
      }
      row.lo -= fixed;
      row.hi -= fixed;
      r.push_back(row);
    }
  }
  return r;
}

long double value(const Row& row, const LongVector& w) {
  long double y = 0.0L;
  for (const auto& [j, a] : row.a) y += a * w[j];
  return y;
}

long double worst_violation(const std::vector<Row>& r, const LongVector& w) {
  long double v = 0.0L;
  for (const Row& row : r) {
    const long double y = value(row, w);
    v = std::max({v, row.lo - y, y - row.hi});
  }
  return v;
}

/// The cost's Hessian (block diagonal: R_k on u_k, Q_k on x_{k+1}) and linear term.
std::pair<LongMatrix, LongVector> cost(const StageQp& qp) {
  const int H = static_cast<int>(qp.stages.size()), n = static_cast<int>(qp.x0.size());
  const int m = static_cast<int>(qp.stages.front().B.cols()), nv = (m + n) * H;
  LongMatrix Hw = LongMatrix::Zero(nv, nv);
  LongVector h(nv);
  for (int k = 0; k < H; ++k) {
    const QpStage& s = qp.stages[k];
    Hw.block(m * k, m * k, m, m) = s.R.cast<long double>();
    Hw.block(m * H + n * k, m * H + n * k, n, n) = s.Q.cast<long double>();
    h.segment(m * k, m) = s.r.cast<long double>();
    h.segment(m * H + n * k, n) = s.q.cast<long double>();
  }
  return {Hw, h};
}

}  // namespace

std::vector<ActiveRow> active_rows(const Eigen::VectorXd& multipliers, double threshold) {
  std::vector<ActiveRow> a;
  for (Eigen::Index j = 0; j < multipliers.size(); ++j)
    if (std::abs(multipliers[j]) > threshold) a.push_back({static_cast<int>(j), multipliers[j] > 0 ? 1 : -1});
  return a;
}

ReferenceSolution reference_solution(const StageQp& qp, const std::vector<ActiveRow>& active) {
  const int H = static_cast<int>(qp.stages.size()), n = static_cast<int>(qp.x0.size());
  const int m = static_cast<int>(qp.stages.front().B.cols()), nv = (m + n) * H;
  const int na = static_cast<int>(active.size()), size = nv + n * H + na;
  const std::vector<Row> r = rows(qp);
  const auto [Hw, h] = cost(qp);
  std::vector<Eigen::Triplet<long double>> t;
  auto symmetric = [&](int i, int j, long double a) {  // a constraint's entry and its transpose
    t.emplace_back(i, j, a);
    t.emplace_back(j, i, a);
  };
  for (int i = 0; i < nv; ++i)
    for (int j = 0; j < nv; ++j)
      if (Hw(i, j) != 0.0L) t.emplace_back(i, j, Hw(i, j));
  LongVector rhs = LongVector::Zero(size);
  rhs.head(nv) = -h;
  for (int k = 0; k < H; ++k) {  // x_{k+1} − A_k x_k − B_k u_k = c_k (+ A_0 x_0 at k = 0)
    const QpStage& s = qp.stages[k];
    const int e = nv + n * k;
    for (int i = 0; i < n; ++i) {
      symmetric(e + i, m * H + n * k + i, 1.0L);
      for (int j = 0; j < m; ++j) symmetric(e + i, m * k + j, -s.B(i, j));
      for (int j = 0; j < n && k > 0; ++j) symmetric(e + i, m * H + n * (k - 1) + j, -s.A(i, j));
    }
    rhs.segment(e, n) = s.c.cast<long double>();
    if (k == 0) rhs.segment(e, n) += s.A.cast<long double>() * qp.x0.cast<long double>();
  }
  for (int i = 0; i < na; ++i) {
    const Row& row = r[active[i].row];
    for (const auto& [j, a] : row.a) symmetric(nv + n * H + i, j, a);
    rhs[nv + n * H + i] = active[i].side > 0 ? row.hi : row.lo;
  }
  Eigen::SparseMatrix<long double> K(size, size);
  K.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<long double>> lu(K);
  LongVector sol = lu.solve(rhs);
  sol += lu.solve(LongVector(rhs - K * sol));  // one step of iterative refinement

  ReferenceSolution ref;
  ref.w = sol.head(nv);
  ref.multipliers = sol.tail(na);
  ref.stationarity = (K * sol - rhs).cwiseAbs().maxCoeff();
  ref.worst_sign = std::numeric_limits<long double>::infinity();
  for (int i = 0; i < na; ++i) ref.worst_sign = std::min(ref.worst_sign, active[i].side * ref.multipliers[i]);
  ref.worst_violation = worst_violation(r, ref.w);
  return ref;
}

ReferenceSolution certified_reference(const StageQp& qp, std::vector<ActiveRow> active, int changes, int& changed) {
  const std::vector<Row> r = rows(qp);
  ReferenceSolution ref = reference_solution(qp, active);
  for (changed = 0; !ref.optimal() && changed < changes; ++changed) {
    if (ref.worst_sign < 0.0L) {  // the row whose multiplier is the most wrong leaves
      Eigen::Index i = 0;
      LongVector signed_multipliers(active.size());
      for (std::size_t j = 0; j < active.size(); ++j) signed_multipliers[j] = active[j].side * ref.multipliers[j];
      signed_multipliers.minCoeff(&i);
      active.erase(active.begin() + i);
    } else {  // the most violated row joins at the side it crosses
      long double worst = 0.0L;
      ActiveRow join;
      for (std::size_t j = 0; j < r.size(); ++j) {
        const long double y = value(r[j], ref.w);
        if (r[j].lo - y > worst) worst = r[j].lo - y, join = {static_cast<int>(j), -1};
        if (y - r[j].hi > worst) worst = y - r[j].hi, join = {static_cast<int>(j), 1};
      }
      active.push_back(join);
    }
    ref = reference_solution(qp, active);
  }
  return ref;
}

Evaluation evaluate(const StageQp& qp, const LongVector& u) {
  const int H = static_cast<int>(qp.stages.size()), n = static_cast<int>(qp.x0.size());
  const int m = static_cast<int>(qp.stages.front().B.cols());
  LongVector w((m + n) * H), x = qp.x0.cast<long double>();
  w.head(m * H) = u.head(m * H);
  for (int k = 0; k < H; ++k) {
    const QpStage& s = qp.stages[k];
    x = s.A.cast<long double>() * x + s.B.cast<long double>() * u.segment(m * k, m) + s.c.cast<long double>();
    w.segment(m * H + n * k, n) = x;
  }
  const auto [Hw, h] = cost(qp);
  return {0.5L * w.dot(Hw * w) + h.dot(w), worst_violation(rows(qp), w)};
}

}  // namespace ntrailer::baselines::test
