#include "nmpc/ocp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ntrailer/baselines/discretization.hpp"

namespace ntrailer::baselines {

Ocp::Ocp(std::vector<double> lengths, OcpParameters p)
    : model_(std::move(lengths)),
      p_(p),
      terminal_lq_(model_, std::max(1, p.terminal_stages), p.stage_dt, p.substeps, p.weights.Q(model_.trailers()),
                   p.weights.R(), p.terminal) {
  if (p_.stages < 1 || !(p_.stage_dt > 0.0) || p_.substeps < 1 || !(p_.terminal >= 0.0))
    throw std::invalid_argument("nmpc: stages, substeps >= 1, stage_dt > 0 and terminal >= 0 required");
  if (!(p_.omega_max > 0.0) || !(p_.v_max > 0.0) || !(p_.omega_rate_max > 0.0) || !(p_.v_rate_max > 0.0) ||
      !(p_.beta_max > 0.0))
    throw std::invalid_argument("nmpc: input, rate and joint-angle bounds must be > 0");
  qdiag_ = p_.weights.Q(model_.trailers()).diagonal();
  rdiag_ = p_.weights.R().diagonal();
}

Input Ocp::project(const Input& u) const {
  return {std::clamp(u[0], -p_.omega_max, p_.omega_max), std::clamp(u[1], -p_.v_max, p_.v_max)};
}

void Ocp::fill_reference(Trajectory& z, const FullReference& ref, StageCache& cache) const {
  const int H = p_.stages;
  z.xr.resize(state_size(), H + 1);
  z.ur.resize(2, H);
  for (int k = 0; k <= H; ++k) {
    const ReferencePoint r = ref.at(z.t0 + k * p_.stage_dt);
    z.xr.col(k) = r.q;
    if (k < H) z.ur.col(k) = r.u;
  }
  const Matrix Q = qdiag_.asDiagonal();
  // The recursion runs on the fixed grid jΔ (its stages cached across updates): P is the cost-to-go
  // at the first grid time at or after τ_H (the same time when the updates move by whole stages).
  const double tH = std::ceil((z.t0 + H * p_.stage_dt) / p_.stage_dt - 1e-9) * p_.stage_dt;
  z.P = p_.terminal_stages > 0 ? terminal_lq_.solve(tH, ref, cache).P0 : Matrix(p_.terminal * Q);
}

Trajectory Ocp::initial_guess(double t, const Vector& q, const FullReference& ref, StageCache& cache) const {
  Trajectory z;
  z.t0 = t;
  fill_reference(z, ref, cache);
  z.s = z.xr;
  z.s.col(0) = q;
  z.u.resize(2, p_.stages);
  for (int k = 0; k < p_.stages; ++k) z.u.col(k) = project(z.ur.col(k));
  return z;
}

Trajectory Ocp::shifted(const Trajectory& old, double t, const FullReference& ref, StageCache& cache) const {
  const int H = p_.stages;
  Trajectory z;
  z.t0 = t;
  fill_reference(z, ref, cache);
  z.s.resize(state_size(), H + 1);
  z.u.resize(2, H);
  for (int k = 0; k <= H; ++k) {
    const double tau = (t - old.t0) / p_.stage_dt + k;
    const int j = static_cast<int>(std::floor(tau + 1e-9));
    const double frac = std::max(0.0, tau - j);
    if (j + 1 <= H) z.s.col(k) = (1.0 - frac) * old.s.col(j) + frac * old.s.col(j + 1);
    else z.s.col(k) = z.xr.col(k);
    if (k < H) z.u.col(k) = j < H ? Input(old.u.col(j)) : project(z.ur.col(k));
  }
  return z;
}

double Ocp::cost(const Trajectory& z) const {
  const int H = p_.stages;
  double J = 0.0;
  for (int k = 0; k <= H; ++k) {
    const Vector e = z.s.col(k) - z.xr.col(k);
    J += k < H ? e.dot(qdiag_.cwiseProduct(e)) : e.dot(z.P * e);
    if (k < H) {
      const Input du = z.u.col(k) - z.ur.col(k);
      J += du.dot(rdiag_.cwiseProduct(du));
    }
  }
  return J;
}

double Ocp::infeasibility(const Trajectory& z, const Vector& q) const {
  double gap = (z.s.col(0) - q).cwiseAbs().maxCoeff();
  for (int k = 0; k < p_.stages; ++k)
    gap = std::max(gap, (rk4_step(model_, z.s.col(k), z.u.col(k), p_.stage_dt, p_.substeps) - z.s.col(k + 1))
                            .cwiseAbs()
                            .maxCoeff());
  return gap;
}

namespace {
/// The condensed linearisation δS = G δU + g of the shooting gaps (block k of δS: δs_k).
struct Condensed {
  Matrix G;
  Vector g;
  double gap = 0.0;
};

Condensed condense(const FullModel& m, const Trajectory& z, const Vector& q, double dt, int substeps) {
  const int n = m.state_size(), H = static_cast<int>(z.u.cols());
  Condensed c{Matrix::Zero(n * (H + 1), 2 * H), Vector(n * (H + 1)), 0.0};
  c.g.head(n) = q - z.s.col(0);  // δs_0 = q − s_0: the measurement enters here
  c.gap = c.g.head(n).cwiseAbs().maxCoeff();
  for (int k = 0; k < H; ++k) {
    const DiscreteStep d = rk4_step_sensitivity(m, z.s.col(k), z.u.col(k), dt, substeps);
    const Vector gap = d.x - z.s.col(k + 1);
    c.gap = std::max(c.gap, gap.cwiseAbs().maxCoeff());
    c.g.segment(n * (k + 1), n) = d.A * c.g.segment(n * k, n) + gap;  // δs_{k+1} = A δs_k + B δu_k + gap
    if (k > 0) c.G.block(n * (k + 1), 0, n, 2 * k).noalias() = d.A * c.G.block(n * k, 0, n, 2 * k);
    c.G.block(n * (k + 1), 2 * k, n, 2) = d.B;
  }
  return c;
}
}  // namespace

IterationStats Ocp::iterate(Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                            const QpOptions& qo) const {
  const int n = state_size(), N = model_.trailers(), H = p_.stages, nu = 2 * H;
  const Condensed c = condense(model_, z, q, p_.stage_dt, p_.substeps);
  const Eigen::Map<const Vector> s(z.s.data(), n * (H + 1)), xr(z.xr.data(), n * (H + 1));
  const Eigen::Map<const Vector> u(z.u.data(), nu), ur(z.ur.data(), nu);

  // Cost Σ ‖s + δs − xr‖²_W + ‖u + δu − ur‖²_R as ½ δUᵀ H δU + hᵀ δU.
  Vector w(n * (H + 1)), wr(nu);
  for (int k = 0; k < H; ++k) w.segment(n * k, n) = qdiag_;
  w.tail(n).setZero();  // the terminal node's weight P is a full matrix, added below
  for (int k = 0; k < H; ++k) wr.segment(2 * k, 2) = rdiag_;
  const Vector rs = s + c.g - xr;
  const Matrix WG = w.cwiseSqrt().asDiagonal() * c.G;
  Qp qp;
  qp.H = 2.0 * WG.transpose() * WG;
  qp.H.diagonal() += 2.0 * wr;
  qp.g = 2.0 * (c.G.transpose() * w.cwiseProduct(rs) + wr.cwiseProduct(u - ur));
  const auto GH = c.G.bottomRows(n);
  qp.H.noalias() += 2.0 * GH.transpose() * z.P * GH;
  qp.g.noalias() += 2.0 * GH.transpose() * (z.P * rs.tail(n));

  // Input bounds on u + δu (a box), the first input's rate against the one applied before.
  const Vector umax = Eigen::Vector2d(p_.omega_max, p_.v_max).replicate(H, 1);
  const Eigen::Vector2d rate(p_.omega_rate_max, p_.v_rate_max);
  qp.lb = -umax - u;
  qp.ub = umax - u;
  const bool rates = std::isfinite(rate[0]) || std::isfinite(rate[1]);
  if (rates) {
    qp.lb.head(2) = qp.lb.head(2).cwiseMax(u_prev - rate * dt_prev - u.head(2));
    qp.ub.head(2) = qp.ub.head(2).cwiseMin(u_prev + rate * dt_prev - u.head(2));
    for (int j = 0; j < 2; ++j)  // an input applied outside today's bounds: the bounds win
      if (qp.lb[j] > qp.ub[j]) qp.lb[j] = qp.ub[j] = std::clamp(u_prev[j], -umax[j], umax[j]) - u[j];
  }
  // General rows: β_i at stages 1..H, then the rates between consecutive stages.
  const int nr = rates ? 2 * (H - 1) : 0;
  qp.C.setZero(N * H + nr, nu);
  qp.cl.resize(N * H + nr);
  qp.cu.resize(N * H + nr);
  for (int k = 1; k <= H; ++k)
    for (int i = 0; i < N; ++i) {
      const int r = N * (k - 1) + i, row = n * k + i;
      qp.C.row(r) = c.G.row(row);
      qp.cl[r] = -p_.beta_max - (s[row] + c.g[row]);
      qp.cu[r] = p_.beta_max - (s[row] + c.g[row]);
    }
  for (int k = 1; k < H && rates; ++k)
    for (int j = 0; j < 2; ++j) {
      const int r = N * H + 2 * (k - 1) + j;
      qp.C(r, 2 * k + j) = 1.0;
      qp.C(r, 2 * (k - 1) + j) = -1.0;
      const double du = u[2 * k + j] - u[2 * (k - 1) + j];
      qp.cl[r] = -rate[j] * p_.stage_dt - du;
      qp.cu[r] = rate[j] * p_.stage_dt - du;
    }

  const QpResult res = solve_qp(qp, qo);
  const Vector dS = c.G * res.x + c.g;
  Eigen::Map<Vector>(z.u.data(), nu) += res.x;
  Eigen::Map<Vector>(z.s.data(), n * (H + 1)) += dS;
  return {res.iterations, res.converged, c.gap, res.x.cwiseAbs().maxCoeff()};
}

}  // namespace ntrailer::baselines
