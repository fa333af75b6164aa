#include "nmpc/interior_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <stdexcept>
#include <string>

namespace ntrailer::baselines {
namespace {

using Eigen::ArrayXd;
using Eigen::VectorXd;

/// The largest α ∈ (0, 1] keeping v + α dv ≥ 0 where mask is set.
double max_step(const ArrayXd& v, const ArrayXd& dv, const ArrayXd& mask) {
  double a = 1.0;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (mask[i] > 0 && dv[i] < 0) a = std::min(a, -v[i] / dv[i]);
  return a;
}

/// The interior-point iterate: slacks and multipliers of the lower and upper side of every row.
struct Iterate {
  VectorXd x;
  ArrayXd sl, su, zl, zu;
};

struct Direction {
  VectorXd dx;
  ArrayXd dsl, dsu, dzl, dzu;
};

/// Strictly inside the box rows (their slacks exact), elsewhere slacks of at least 1.
Iterate start(const KktSystem& kkt, const ArrayXd& lo, const ArrayXd& hi, const ArrayXd& ml, const ArrayXd& mu) {
  const int nb = kkt.box_rows();
  VectorXd box = VectorXd::Zero(nb);
  for (int i = 0; i < nb; ++i) {
    const double a = ml[i] > 0 ? lo[i] : -std::numeric_limits<double>::infinity();
    const double b = mu[i] > 0 ? hi[i] : std::numeric_limits<double>::infinity();
    if (std::isfinite(a) && std::isfinite(b)) box[i] = std::clamp(0.0, a + 0.01 * (b - a), b - 0.01 * (b - a));
    else if (std::isfinite(a)) box[i] = std::max(0.0, a + 1.0);
    else if (std::isfinite(b)) box[i] = std::min(0.0, b - 1.0);
  }
  const ArrayXd lo0 = (ml > 0).select(lo, 0.0), hi0 = (mu > 0).select(hi, 0.0);
  Iterate it;
  it.x = kkt.start(box);
  const ArrayXd y0 = kkt.apply(it.x).array();
  it.sl = (y0 - lo0).max(1.0);
  it.su = (hi0 - y0).max(1.0);
  it.sl.head(nb) = (ml.head(nb) > 0).select(y0.head(nb) - lo0.head(nb), 1.0);
  it.su.head(nb) = (mu.head(nb) > 0).select(hi0.head(nb) - y0.head(nb), 1.0);
  it.zl = ml;
  it.zu = mu;
  return it;
}

}  // namespace

Eigen::LLT<Eigen::MatrixXd> shifted_cholesky(Eigen::MatrixXd& M, const char* what) {
  Eigen::LLT<Eigen::MatrixXd> llt(M);
  const double big = M.diagonal().cwiseAbs().maxCoeff();
  for (double shift = 1e-14; llt.info() != Eigen::Success && shift <= 1e-8; shift *= 100) {
    M.diagonal().array() += shift * big;
    llt.compute(M);
  }
  if (llt.info() != Eigen::Success) throw std::runtime_error(std::string(what) + " not positive definite");
  return llt;
}

QpResult interior_point(KktSystem& kkt, const ArrayXd& lo, const ArrayXd& hi, const QpOptions& opt) {
  const ArrayXd ml = lo.isFinite().cast<double>(), mu = hi.isFinite().cast<double>();
  const ArrayXd lo0 = (ml > 0).select(lo, 0.0), hi0 = (mu > 0).select(hi, 0.0);
  const double sides = std::max(1.0, ml.sum() + mu.sum());
  Iterate it = start(kkt, lo, hi, ml, mu);

  const double scale = 1.0 + kkt.gradient_scale();
  QpResult res;
  for (res.iterations = 0; res.iterations < opt.max_iterations; ++res.iterations) {
    const ArrayXd y = kkt.apply(it.x).array();
    const VectorXd rd = kkt.gradient(it.x) + kkt.transpose_apply((it.zu * mu - it.zl * ml).matrix());
    const ArrayXd rpl = (y - lo0 - it.sl) * ml, rpu = (hi0 - y - it.su) * mu;
    const double mu_now = ((it.sl * it.zl * ml).sum() + (it.su * it.zu * mu).sum()) / sides;
    const double rp = std::max(rpl.abs().maxCoeff(), rpu.abs().maxCoeff());
    if (kkt.dual_norm(rd) <= opt.tolerance * scale && rp <= opt.tolerance * (1.0 + hi0.abs().maxCoeff()) &&
        mu_now <= opt.tolerance) {
      res.converged = true;
      break;
    }
    kkt.factorize(it.zl / it.sl * ml + it.zu / it.su * mu);

    auto direction = [&](const ArrayXd& rcl, const ArrayXd& rcu) {
      const ArrayXd al = (-rcl - it.zl * rpl) / it.sl * ml, au = (-rcu - it.zu * rpu) / it.su * mu;
      Direction d;
      d.dx = kkt.solve(-rd + kkt.transpose_apply((al - au).matrix()));
      const ArrayXd Jdx = kkt.apply(d.dx).array();
      d.dsl = (Jdx + rpl) * ml;
      d.dsu = (-Jdx + rpu) * mu;
      d.dzl = (-rcl - it.zl * d.dsl) / it.sl * ml;
      d.dzu = (-rcu - it.zu * d.dsu) / it.su * mu;
      return d;
    };
    auto step_length = [&](const Direction& d) {
      return std::min({max_step(it.sl, d.dsl, ml), max_step(it.su, d.dsu, mu), max_step(it.zl, d.dzl, ml),
                       max_step(it.zu, d.dzu, mu)});
    };
    // Predictor (affine scaling), then Mehrotra's centring σ = (μ_aff/μ)³ with the second-order term.
    const Direction aff = direction(it.sl * it.zl * ml, it.su * it.zu * mu);
    const double a_aff = step_length(aff);
    const double mu_aff = (((it.sl + a_aff * aff.dsl) * (it.zl + a_aff * aff.dzl) * ml).sum() +
                           ((it.su + a_aff * aff.dsu) * (it.zu + a_aff * aff.dzu) * mu).sum()) / sides;
    const double sigma = std::pow(mu_aff / std::max(mu_now, 1e-300), 3);
    const double target = std::max(sigma * mu_now, opt.centring_floor);  // σμ ≥ 0: the floor 0 changes nothing
    const Direction d = direction((it.sl * it.zl + aff.dsl * aff.dzl - target) * ml,
                                  (it.su * it.zu + aff.dsu * aff.dzu - target) * mu);
    const double a = std::min(1.0, 0.995 * step_length(d));
    it.x += a * d.dx;
    it.sl = (it.sl + a * d.dsl) * ml + (1.0 - ml);
    it.su = (it.su + a * d.dsu) * mu + (1.0 - mu);
    it.zl += a * d.dzl;
    it.zu += a * d.dzu;
  }
  res.x = it.x;
  res.objective = kkt.objective(it.x);
  res.multipliers = (it.zu * mu - it.zl * ml).matrix();
  return res;
}

}  // namespace ntrailer::baselines
