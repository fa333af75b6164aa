#include "ntrailer/feasible_reference.hpp"

#include <cmath>

namespace ntrailer {
namespace {

/// A truncated Taylor series of any order, for the chain beyond Jet::kMaxOrder (N = 25 … 64
/// trailers need ω_tN, v_tN to order N). The same recurrences as Jet's (jet.hpp); Jet, whose order
/// is part of the plugin ABI, stays the type of every N up to its order.
class Series {
 public:
  Series(double value, int order) : c_(order + 1, 0.0) { c_[0] = value; }
  int order() const { return static_cast<int>(c_.size()) - 1; }
  double operator[](int k) const { return c_[k]; }
  double& operator[](int k) { return c_[k]; }
  Series truncated(int order) const {
    Series r(0.0, order);
    for (int k = 0; k <= std::min(order, this->order()); ++k) r.c_[k] = c_[k];
    return r;
  }
  Series differentiated() const {
    Series d(0.0, std::max(order() - 1, 0));
    for (int k = 0; k + 1 <= order(); ++k) d.c_[k] = (k + 1) * c_[k + 1];
    return d;
  }
  friend Series operator+(const Series& a, const Series& b) {
    Series r(0.0, std::min(a.order(), b.order()));
    for (int k = 0; k <= r.order(); ++k) r.c_[k] = a.c_[k] + b.c_[k];
    return r;
  }
  friend Series operator*(const Series& a, const Series& b) {  // Cauchy product
    Series r(0.0, std::min(a.order(), b.order()));
    for (int k = 0; k <= r.order(); ++k)
      for (int j = 0; j <= k; ++j) r.c_[k] += a.c_[j] * b.c_[k - j];
    return r;
  }
  friend Series operator*(double b, Series a) {
    for (double& x : a.c_) x *= b;
    return a;
  }
  friend Series sqrt(const Series& a) {  // r² = a
    Series r(std::sqrt(a[0]), a.order());
    for (int k = 1; k <= a.order(); ++k) {
      double s = a[k];
      for (int j = 1; j < k; ++j) s -= r[j] * r[k - j];
      r[k] = s / (2.0 * r[0]);
    }
    return r;
  }
  /// θ = atan2(y, x) through θ' = (x y' − y x') / (x² + y²), coefficient by coefficient.
  friend Series atan2(const Series& y, const Series& x) {
    const int n = std::min(y.order(), x.order());
    Series r(std::atan2(y[0], x[0]), n);
    std::vector<double> den(n), d(n);
    atan2_coefficients(y, x, r, n, den.data(), d.data());
    return r;
  }

 private:
  std::vector<double> c_;
};

/// A series (Jet or Series) of the given order from its coefficients.
template <class S>
S from_coefficients(const std::vector<double>& c, int order) {
  S s(c[0], order);
  for (int k = 1; k <= order; ++k) s[k] = c[k];
  return s;
}

/// The flatness chain from the last trailer forward, on series S (Jet or Series) of order N.
template <class S>
FeasibleConfiguration chain(S omega, S v, const std::vector<double>& L, double sigma) {
  const int N = static_cast<int>(L.size());
  FeasibleConfiguration f;
  f.beta.resize(N);
  f.omega.resize(N + 1);
  f.v.resize(N + 1);
  f.omega[N] = omega[0];
  f.v[N] = v[0];
  for (int i = N; i >= 1; --i) {
    const double Li = L[i - 1];
    const S beta = atan2(sigma * Li * omega, sigma * v);
    const S v_prev = sigma * sqrt(v * v + Li * Li * omega * omega);
    const S omega_prev = omega.truncated(beta.order() - 1) + beta.differentiated();
    f.beta[i - 1] = beta[0];
    v = v_prev.truncated(omega_prev.order());
    omega = omega_prev;
    f.omega[i - 1] = omega[0];
    f.v[i - 1] = v[0];
  }
  return f;
}

}  // namespace

FeasibleConfiguration feasible_configuration(const Reference& ref, const std::vector<double>& L, double t) {
  const int N = static_cast<int>(L.size());
  // Only ω_t and v_t are needed: the reference's motion series (no posture quadrature).
  std::vector<double> omega(N + 1), v(N + 1);
  ref.motion(t, N, omega, v);
  if (N <= Jet::kMaxOrder)
    return chain(from_coefficients<Jet>(omega, N), from_coefficients<Jet>(v, N), L, ref.sigma(t));
  return chain(from_coefficients<Series>(omega, N), from_coefficients<Series>(v, N), L, ref.sigma(t));
}

}  // namespace ntrailer
