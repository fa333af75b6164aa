// The real-time iteration's QP (ocp.hpp): the shooting gaps linearised at the current horizon,
//   δs_{k+1} = A_k δs_k + B_k δu_k + (F(s_k, u_k) − s_{k+1}),   δs_0 = q − s_0,
// the cost Σ ‖s + δs − q_t‖²_Q + ‖u + δu − u_t‖²_R (+ the terminal ‖·‖²_P), the input box
// (the first input's rate against the input applied before intersected into it), |β_i(s_k + δs_k)| ≤ β_max
// for k = 1..H and the rates between consecutive stages — in the condensed or the stage-wise form.
#include <algorithm>
#include <cmath>
#include <limits>

#include "nmpc/ocp.hpp"
#include "nmpc/stage_qp.hpp"
#include "ntrailer/baselines/discretization.hpp"

namespace ntrailer::baselines {

namespace rti {

struct Linearization {
  std::vector<DiscreteStep> steps;  // F and its sensitivities at (s_k, u_k)
  std::vector<Vector> gaps;         // F(s_k, u_k) − s_{k+1}
  Vector x0;                        // δs_0 = q − s_0: the measurement enters here
  double gap = 0.0;                 // max |·| of x0 and the gaps
};

struct InputBounds {
  Vector lb, ub;  // on δU (2H): the input rows less u
  bool rates = false;  // rate bounds (the stage-wise form's state augmented by the previous input)
  ConstraintRows rows;
};

struct Step {
  Vector du, ds;  // δU (2H), δS (n(H+1))
  int iterations = 0;
  bool converged = false;
};

}  // namespace rti

namespace {

rti::Linearization linearize(const FullModel& m, const Trajectory& z, const Vector& q, double dt, int substeps) {
  const int H = static_cast<int>(z.u.cols());
  rti::Linearization lin;
  lin.x0 = q - z.s.col(0);
  lin.gap = lin.x0.cwiseAbs().maxCoeff();
  for (int k = 0; k < H; ++k) {
    lin.steps.push_back(rk4_step_sensitivity(m, z.s.col(k), z.u.col(k), dt, substeps));
    lin.gaps.push_back(lin.steps[k].x - z.s.col(k + 1));
    lin.gap = std::max(lin.gap, lin.gaps[k].cwiseAbs().maxCoeff());
  }
  return lin;
}

/// The condensed linearisation δS = G δU + g (block k of δS: δs_k; G block lower triangular).
struct Condensed {
  Matrix G;
  Vector g;
};

Condensed condense(const rti::Linearization& lin, int n) {
  const int H = static_cast<int>(lin.steps.size());
  Condensed c{Matrix::Zero(n * (H + 1), 2 * H), Vector(n * (H + 1))};
  c.g.head(n) = lin.x0;
  for (int k = 0; k < H; ++k) {
    const DiscreteStep& d = lin.steps[k];
    c.g.segment(n * (k + 1), n) = d.A * c.g.segment(n * k, n) + lin.gaps[k];
    if (k > 0) c.G.block(n * (k + 1), 0, n, 2 * k).noalias() = d.A * c.G.block(n * k, 0, n, 2 * k);
    c.G.block(n * (k + 1), 2 * k, n, 2) = d.B;
  }
  return c;
}

}  // namespace

IterationStats Ocp::iterate(Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                            const QpOptions& qo) const {
  const SqpDirection d = direction(z, q, u_prev, dt_prev, qo);
  apply(z, d);
  return d.stats;
}

SqpDirection Ocp::direction(const Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                            const QpOptions& qo) const {
  const rti::Linearization lin = linearize(model_, z, q, p_.stage_dt, p_.substeps);
  const rti::InputBounds b = input_bounds(z, u_prev, dt_prev);
  rti::Step st = p_.qp_form == QpForm::riccati ? solve_stagewise(z, lin, b, qo) : solve_condensed(z, lin, b, qo);
  IterationStats stats{st.iterations, st.converged, lin.gap, st.du.cwiseAbs().maxCoeff()};
  return {std::move(st.du), std::move(st.ds), stats};
}

void Ocp::apply(Trajectory& z, const SqpDirection& d, double alpha) const {
  const int n = state_size(), H = p_.stages;
  Eigen::Map<Vector>(z.u.data(), 2 * H) += alpha * d.du;  // α = 1: the RTI's update bit for bit (1·x = x)
  Eigen::Map<Vector>(z.s.data(), n * (H + 1)) += alpha * d.ds;
}

rti::InputBounds Ocp::input_bounds(const Trajectory& z, const Input& u_prev, double dt_prev) const {
  const int H = p_.stages;
  rti::InputBounds b{Vector(), Vector(), has_rate_bounds(), constraint_rows(u_prev, dt_prev)};
  const Eigen::Map<const Vector> u(z.u.data(), 2 * H), lo(b.rows.input_lo.data(), 2 * H), hi(b.rows.input_hi.data(), 2 * H);
  b.lb = lo - u;  // max(a, b) − u = max(a − u, b − u): u_0's intersected box as its sides less u
  b.ub = hi - u;
  return b;
}

bool Ocp::has_rate_bounds() const { return std::isfinite(p_.omega_rate_max) || std::isfinite(p_.v_rate_max); }

std::pair<Input, Input> Ocp::first_input_bounds(const Input& u_prev, double dt_prev) const {
  const Input umax(p_.omega_max, p_.v_max), rate(p_.omega_rate_max, p_.v_rate_max);
  Input lo = -umax, hi = umax;
  if (!has_rate_bounds()) return {lo, hi};
  lo = lo.cwiseMax(u_prev - rate * dt_prev);
  hi = hi.cwiseMin(u_prev + rate * dt_prev);
  for (int j = 0; j < 2; ++j)  // an input applied outside today's bounds: the bounds win
    if (lo[j] > hi[j]) lo[j] = hi[j] = std::clamp(u_prev[j], -umax[j], umax[j]);
  return {lo, hi};
}

ConstraintRows Ocp::constraint_rows(const Input& u_prev, double dt_prev) const {
  const int H = p_.stages, N = model_.trailers();
  const Input umax(p_.omega_max, p_.v_max);
  const std::pair<Input, Input> first = first_input_bounds(u_prev, dt_prev);
  ConstraintRows r;
  r.input_lo = (-umax).replicate(1, H);
  r.input_hi = umax.replicate(1, H);
  r.input_lo.col(0) = first.first;
  r.input_hi.col(0) = first.second;
  const int rates = has_rate_bounds() ? H - 1 : 0;
  const Input band = Input(p_.omega_rate_max, p_.v_rate_max) * p_.stage_dt;
  r.rate_lo = (-band).replicate(1, rates);
  r.rate_hi = band.replicate(1, rates);
  r.joint_lo = Matrix::Constant(N, H, -p_.beta_max);
  r.joint_hi = Matrix::Constant(N, H, p_.beta_max);
  return r;
}

RtiQp Ocp::qp_data(const Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev) const {
  const rti::Linearization lin = linearize(model_, z, q, p_.stage_dt, p_.substeps);
  const rti::InputBounds b = input_bounds(z, u_prev, dt_prev);
  Condensed c = condense(lin, state_size());
  RtiQp r{stagewise_qp(z, lin, b), condensed_qp(z, c.G, c.g, b), std::move(c.G), std::move(c.g)};
  return r;
}

rti::Step Ocp::solve_condensed(const Trajectory& z, const rti::Linearization& lin, const rti::InputBounds& b,
                               const QpOptions& qo) const {
  const Condensed c = condense(lin, state_size());
  const QpResult res = solve_qp(condensed_qp(z, c.G, c.g, b), qo);
  return {res.x, c.G * res.x + c.g, res.iterations, res.converged};
}

Qp Ocp::condensed_qp(const Trajectory& z, const Matrix& G, const Vector& g, const rti::InputBounds& b) const {
  const int n = state_size(), N = model_.trailers(), H = p_.stages, nu = 2 * H;
  const Eigen::Map<const Vector> s(z.s.data(), n * (H + 1)), xr(z.xr.data(), n * (H + 1));
  const Eigen::Map<const Vector> u(z.u.data(), nu), ur(z.ur.data(), nu);

  // Cost Σ ‖s + δs − xr‖²_W + ‖u + δu − ur‖²_R as ½ δUᵀ H δU + hᵀ δU.
  Vector w(n * (H + 1)), wr(nu);
  for (int k = 0; k < H; ++k) w.segment(n * k, n) = qdiag_;
  w.tail(n).setZero();  // the terminal node's weight P is a full matrix, added below
  for (int k = 0; k < H; ++k) wr.segment(2 * k, 2) = rdiag_;
  const Vector rs = s + g - xr;
  const Matrix WG = w.cwiseSqrt().asDiagonal() * G;
  Qp qp;
  qp.H = 2.0 * WG.transpose() * WG;
  qp.H.diagonal() += 2.0 * wr;
  qp.g = 2.0 * (G.transpose() * w.cwiseProduct(rs) + wr.cwiseProduct(u - ur));
  const auto GH = G.bottomRows(n);
  qp.H.noalias() += 2.0 * GH.transpose() * z.P * GH;
  qp.g.noalias() += 2.0 * GH.transpose() * (z.P * rs.tail(n));
  qp.lb = b.lb;
  qp.ub = b.ub;

  // General rows: β_i at stages 1..H, then the rates between consecutive stages.
  const int nr = b.rates ? 2 * (H - 1) : 0;
  qp.C.setZero(N * H + nr, nu);
  qp.cl.resize(N * H + nr);
  qp.cu.resize(N * H + nr);
  for (int k = 1; k <= H; ++k)
    for (int i = 0; i < N; ++i) {
      const int r = N * (k - 1) + i, row = n * k + i;
      qp.C.row(r) = G.row(row);
      qp.cl[r] = b.rows.joint_lo(i, k - 1) - (s[row] + g[row]);
      qp.cu[r] = b.rows.joint_hi(i, k - 1) - (s[row] + g[row]);
    }
  for (int k = 1; k < H && b.rates; ++k)
    for (int j = 0; j < 2; ++j) {
      const int r = N * H + 2 * (k - 1) + j;
      qp.C(r, 2 * k + j) = 1.0;
      qp.C(r, 2 * (k - 1) + j) = -1.0;
      const double du = u[2 * k + j] - u[2 * (k - 1) + j];
      qp.cl[r] = b.rows.rate_lo(j, k - 1) - du;
      qp.cu[r] = b.rows.rate_hi(j, k - 1) - du;
    }
  return qp;
}

/// The stage-wise form: stage k holds δu_k and δs_{k+1}. With rate bounds the state is augmented by
/// the previous input, x̃_k = (δs_k, δu_{k−1}),
///   x̃_{k+1} = [A_k 0; 0 0] x̃_k + [B_k; I] δu_k + [c_k; 0],   x̃_0 = (δs_0, 0),
/// and the rate rows −δu_{k−1} + δu_k (k ≥ 1) are stage k's rows on (x̃_k, δu_k) (Cg = [0 −I], Dg = I;
/// stage 0's rate is in the first input's box): the condensed form's rows, start and Newton steps.
rti::Step Ocp::solve_stagewise(const Trajectory& z, const rti::Linearization& lin, const rti::InputBounds& b,
                               const QpOptions& qo) const {
  const int n = state_size(), H = p_.stages, nx = b.rates ? n + 2 : n;
  const QpResult res = solve_stage_qp(stagewise_qp(z, lin, b), qo);
  rti::Step step{res.x.head(2 * H), Vector(n * (H + 1)), res.iterations, res.converged};
  step.ds.head(n) = lin.x0;
  for (int k = 0; k < H; ++k) step.ds.segment(n * (k + 1), n) = res.x.segment(2 * H + nx * k, n);
  return step;
}

StageQp Ocp::stagewise_qp(const Trajectory& z, const rti::Linearization& lin, const rti::InputBounds& b) const {
  const int n = state_size(), N = model_.trailers(), H = p_.stages, nx = b.rates ? n + 2 : n;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  StageQp qp;
  qp.x0 = Vector::Zero(nx);
  qp.x0.head(n) = lin.x0;
  qp.stages.resize(H);
  for (int k = 0; k < H; ++k) {
    QpStage& st = qp.stages[k];
    st.A = Matrix::Zero(nx, nx);
    st.A.topLeftCorner(n, n) = lin.steps[k].A;
    st.B = Matrix::Zero(nx, 2);
    st.B.topRows(n) = lin.steps[k].B;
    if (b.rates) st.B.bottomRows(2).setIdentity();  // the augmented part: δu_k itself
    st.c = Vector::Zero(nx);
    st.c.head(n) = lin.gaps[k];
    st.R = (2.0 * rdiag_).asDiagonal();
    st.r = 2.0 * rdiag_.cwiseProduct(z.u.col(k) - z.ur.col(k));
    const Vector e = z.s.col(k + 1) - z.xr.col(k + 1);
    st.Q = Matrix::Zero(nx, nx);
    st.Q.topLeftCorner(n, n) = k + 1 < H ? Matrix((2.0 * qdiag_).asDiagonal()) : Matrix(2.0 * z.P);
    st.q = Vector::Zero(nx);
    st.q.head(n) = k + 1 < H ? Vector(2.0 * qdiag_.cwiseProduct(e)) : Vector(2.0 * (z.P * e));
    st.lbu = b.lb.segment(2 * k, 2);
    st.ubu = b.ub.segment(2 * k, 2);
    st.lbx = Vector::Constant(nx, -kInf);
    st.ubx = Vector::Constant(nx, kInf);
    st.lbx.head(N) = b.rows.joint_lo.col(k) - z.s.col(k + 1).head(N);
    st.ubx.head(N) = b.rows.joint_hi.col(k) - z.s.col(k + 1).head(N);
    const bool rate_rows = b.rates && k > 0;
    st.Cg = Matrix::Zero(rate_rows ? 2 : 0, nx);
    st.Dg = Matrix::Identity(rate_rows ? 2 : 0, 2);
    if (!rate_rows) continue;
    st.Cg.rightCols(2) = -Matrix::Identity(2, 2);
    const Eigen::Vector2d du = z.u.col(k) - z.u.col(k - 1);
    st.lg = b.rows.rate_lo.col(k - 1) - du;
    st.ug = b.rows.rate_hi.col(k - 1) - du;
  }
  return qp;
}

}  // namespace ntrailer::baselines
