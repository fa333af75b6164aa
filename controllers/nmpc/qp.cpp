#include "nmpc/qp.hpp"

#include <stdexcept>

namespace ntrailer::baselines {
namespace {

using Eigen::ArrayXd;
using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The dense form: the rows y = J x = [x; C x], the reduced Newton matrix by one Cholesky.
class DenseKkt final : public KktSystem {
 public:
  explicit DenseKkt(const Qp& qp) : qp_(qp), n_(static_cast<int>(qp.H.rows())), mc_(static_cast<int>(qp.C.rows())) {}

  int variables() const override { return n_; }
  int rows() const override { return n_ + mc_; }
  int box_rows() const override { return n_; }
  VectorXd start(const VectorXd& box) const override { return box; }
  VectorXd apply(const VectorXd& x) const override {
    VectorXd y(n_ + mc_);
    y.head(n_) = x;
    y.tail(mc_) = qp_.C * x;
    return y;
  }
  VectorXd transpose_apply(const VectorXd& w) const override {
    VectorXd r = w.head(n_);
    if (mc_ > 0) r += qp_.C.transpose() * w.tail(mc_);
    return r;
  }
  VectorXd gradient(const VectorXd& x) const override { return qp_.H * x + qp_.g; }
  double dual_norm(const VectorXd& v) const override { return v.cwiseAbs().maxCoeff(); }
  double gradient_scale() const override { return qp_.g.cwiseAbs().maxCoeff(); }
  void factorize(const ArrayXd& D) override {
    MatrixXd M = qp_.H;
    M.diagonal() += D.head(n_).matrix();
    if (mc_ > 0) M.noalias() += qp_.C.transpose() * D.tail(mc_).matrix().asDiagonal() * qp_.C;
    llt_ = shifted_cholesky(M, "solve_qp: reduced KKT matrix");
  }
  VectorXd solve(const VectorXd& rhs) const override { return llt_.solve(rhs); }
  double objective(const VectorXd& x) const override { return 0.5 * x.dot(qp_.H * x) + qp_.g.dot(x); }

 private:
  const Qp& qp_;
  int n_, mc_;
  Eigen::LLT<MatrixXd> llt_;
};

}  // namespace

QpResult solve_qp(const Qp& qp, const QpOptions& opt) {
  const int n = static_cast<int>(qp.H.rows()), mc = static_cast<int>(qp.C.rows());
  if (qp.H.cols() != n || qp.g.size() != n || qp.lb.size() != n || qp.ub.size() != n ||
      (mc > 0 && qp.C.cols() != n) || qp.cl.size() != mc || qp.cu.size() != mc)
    throw std::invalid_argument("solve_qp: inconsistent sizes");
  ArrayXd lo(n + mc), hi(n + mc);
  lo << qp.lb.array(), qp.cl.array();
  hi << qp.ub.array(), qp.cu.array();
  if ((lo > hi).any()) throw std::invalid_argument("solve_qp: a lower bound above its upper bound");
  DenseKkt kkt(qp);
  return interior_point(kkt, lo, hi, opt);
}

}  // namespace ntrailer::baselines
