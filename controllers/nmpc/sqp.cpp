#include "nmpc/sqp.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "ntrailer/baselines/discretization.hpp"

namespace ntrailer::baselines {
namespace {

constexpr double kArmijo = 1e-4;     // η of N&W (18.28)
constexpr double kRho = 0.5;         // ρ of N&W (18.36)
constexpr int kMaxHalvings = 10;     // α ≥ 2⁻¹⁰

/// Σ max(0, x − hi) + max(0, lo − x) over the entries.
double excess(const Eigen::ArrayXd& x, const Eigen::ArrayXd& lo, const Eigen::ArrayXd& hi) {
  return ((x - hi).max(0.0) + (lo - x).max(0.0)).sum();
}

/// The rows' part of v(z): the l1 excess of u, its rates and β over the OCP's rows (Ocp::constraint_rows).
double rows_violation(const ConstraintRows& b, const Trajectory& z) {
  const int H = static_cast<int>(z.u.cols()), N = static_cast<int>(b.joint_lo.rows());
  double v = excess(z.u.col(0).array(), b.input_lo.col(0).array(), b.input_hi.col(0).array());
  for (int k = 1; k < H; ++k) {
    v += excess(z.u.col(k).array(), b.input_lo.col(k).array(), b.input_hi.col(k).array());
    if (b.rate_lo.cols() > 0)
      v += excess((z.u.col(k) - z.u.col(k - 1)).array(), b.rate_lo.col(k - 1).array(), b.rate_hi.col(k - 1).array());
  }
  const Eigen::ArrayXd beta = z.s.rightCols(H).topRows(N).reshaped().array();
  return v + excess(beta, b.joint_lo.reshaped().array(), b.joint_hi.reshaped().array());
}

/// v(z) with the rows given.
double violation(const Ocp& ocp, const ConstraintRows& rows, const Trajectory& z, const Vector& q) {
  const OcpParameters& p = ocp.parameters();
  double v = (z.s.col(0) - q).lpNorm<1>();
  for (int k = 0; k < p.stages; ++k)
    v += (rk4_step(ocp.model(), z.s.col(k), z.u.col(k), p.stage_dt, p.substeps) - z.s.col(k + 1)).lpNorm<1>();
  return v + rows_violation(rows, z);
}

/// z + α d without touching z.
Trajectory moved(const Ocp& ocp, const Trajectory& z, const SqpDirection& d, double alpha) {
  Trajectory t = z;
  ocp.apply(t, d, alpha);
  return t;
}

/// J and v at a horizon, the two parts of φ_μ.
struct MeritParts {
  double cost = 0.0, violation = 0.0;
};

/// The line search above (sqp.hpp); μ carried across the update's steps (it only grows). `at`: J and
/// v of z on entry, those of the accepted z + αd on return (the next step's z: not evaluated again).
/// Returns the accepted α, or 0 when none of 1 … 2⁻¹⁰ meets Armijo's condition.
MeritStep line_search(const Ocp& ocp, const ConstraintRows& rows, const Trajectory& z, const SqpDirection& d,
                      const Vector& q, double& mu, MeritParts& at) {
  const Trajectory full = moved(ocp, z, d, 1.0);  // also the first trial's (α = 1)
  const double J = at.cost, Jp = ocp.cost(full), Jm = ocp.cost(moved(ocp, z, d, -1.0));
  const double slope = 0.5 * (Jp - Jm), curvature = std::max(0.0, 0.5 * (Jp + Jm) - J), v = at.violation;
  if (v > 0.0) mu = std::max(mu, (slope + curvature) / ((1.0 - kRho) * v));
  MeritStep m{J + mu * v, 0.0, 1.0, mu};
  const double D = slope - mu * v;
  for (int i = 0; i <= kMaxHalvings; ++i, m.alpha *= 0.5) {
    Trajectory shorter;
    const Trajectory& t = i == 0 ? full : (shorter = moved(ocp, z, d, m.alpha));
    const MeritParts trial{i == 0 ? Jp : ocp.cost(t), violation(ocp, rows, t, q)};
    m.after = trial.cost + mu * trial.violation;
    if (m.after <= m.before + kArmijo * m.alpha * std::min(D, 0.0)) {
      at = trial;
      return m;
    }
  }
  m.alpha = 0.0;
  m.after = m.before;
  return m;
}

}  // namespace

double merit_violation(const Ocp& ocp, const Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev) {
  return violation(ocp, ocp.constraint_rows(u_prev, dt_prev), z, q);
}

SqpReport sqp_iterate(const Ocp& ocp, Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                      const QpOptions& qp, const SqpOptions& o) {
  SqpReport r;
  r.stats.qp_converged = true;
  const Matrix u0 = z.u;
  double mu = 0.0;
  std::optional<MeritParts> at;  // J and v of z, once a line search has evaluated them
  const ConstraintRows rows = o.line_search ? ocp.constraint_rows(u_prev, dt_prev) : ConstraintRows{};
  for (int i = 0; i < o.iterations; ++i) {
    const SqpDirection d = ocp.direction(z, q, u_prev, dt_prev, qp);
    r.stats.qp_iterations += d.stats.qp_iterations;
    r.stats.qp_converged = r.stats.qp_converged && d.stats.qp_converged;
    if (i == 0) r.stats.gap_norm = d.stats.gap_norm;
    double alpha = 1.0;
    if (o.line_search) {
      if (!at) at = MeritParts{ocp.cost(z), violation(ocp, rows, z, q)};
      r.merit.push_back(line_search(ocp, rows, z, d, q, mu, *at));
      alpha = r.merit.back().alpha;
      if (alpha == 0.0) {
        r.stats.line_search_failed = true;
        break;
      }
    }
    ocp.apply(z, d, alpha);
    ++r.iterations;
    if (alpha == 1.0 && d.stats.step_norm <= o.tolerance && d.stats.gap_norm <= o.tolerance) break;
  }
  r.stats.step_norm = (z.u - u0).cwiseAbs().maxCoeff();
  return r;
}

SqpHorizonSolver::SqpHorizonSolver(SqpOptions o, QpOptions qp) : o_(o), qp_(qp) {
  if (o_.iterations < 1 || !(o_.tolerance >= 0.0))
    throw std::invalid_argument("nmpc: start_iterations >= 1 and start_tolerance >= 0 required");
}

IterationStats SqpHorizonSolver::solve(const Ocp& ocp, Trajectory& z, const Vector& q, const Input& u_prev,
                                       double dt_prev, std::any&) const {
  return sqp_iterate(ocp, z, q, u_prev, dt_prev, qp_, o_).stats;
}

}  // namespace ntrailer::baselines
