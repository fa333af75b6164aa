// Levant's robust exact differentiator of order n = 1…5 (Remark 1: "the so-called robust exact
// differentiator proposed in [9]"), sampled, with a choice of three discretisations. The estimate
// of β̇_d is z_1 (see "implicit" below for n ≥ 2).
//
// Continuous time, non-recursive form (Levant 2003, IJC 76(9/10), written non-recursively as in
// Levant 2005, "Homogeneity approach to high-order sliding mode design", Automatica 41(5), and
// Livne & Levant 2014); e = z_0 − f:
//   ż_i = −k_i ⌊e⌉^{(n−i)/(n+1)} + z_{i+1},   i = 0 … n−1,
//   ż_n = −k_n sgn(e),
//   k_i = λ̃_{n−i} L^{(i+1)/(n+1)},   ⌊e⌉^α = |e|^α sgn(e),
// where L bounds |f^{(n+1)}|. Note the L exponent (i+1)/(n+1) (not 1/(n−i+1), which belongs to the
// recursive form, where stage i acts on z_i − v_{i−1}): it is what makes z_i scale like f.
//
// Gains. Levant 2003 gives the recursive-form sequence, valid for every n ≤ 5:
//   λ_0 = 1.1, λ_1 = 1.5, λ_2 = 2, λ_3 = 3, λ_4 = 5, λ_5 = 8.
// The equivalent non-recursive gains follow by substituting the recursive stages into each other
// (in the sliding mode z_i − v_{i−1} = λ̃_{n−i+1} L^{i/(n+1)} ⌊e⌉^{(n−i+1)/(n+1)}):
//   λ̃_n = λ_n,  λ̃_j = λ_j λ̃_{j+1}^{j/(j+1)}.
// Listed as (λ̃_n, …, λ̃_0), i.e. (k_0, …, k_n) for L = 1:
//   n = 1: 1.5, 1.1
//   n = 2: 2, 2.1213, 1.1
//   n = 3: 3, 4.1602, 3.0595, 1.1
//   n = 4: 5, 10.0311, 9.3024, 4.5750, 1.1
//   n = 5: 8, 26.3902, 34.9303, 21.3713, 6.9344, 1.1
// (Later papers of Levant & Livne, e.g. "Robust exact filtering differentiators", EJC 2020, use
//  λ_5 = 7 instead, and list 7, 23.72, 32.24, 20.26, 6.75, 1.1 for n = 5, which the same formula
//  reproduces; their rows n ≤ 4 are the ones above.) The gains are computed below from λ.
//
// Discretisations, for sample k with period h = t_k − t_{k−1} (variable; 0 on the first sample):
//   explicit_euler: z(t_k) = z(t_{k−1}) + h · RHS(z(t_{k−1}), f_{k−1})   (f_{k−1}: previous sample)
//   homogeneous (Livne & Levant 2014): the explicit step plus the Taylor terms of the chain,
//       z_i(t_k) = z_i + h(−k_i ⌊e⌉^{(n−i)/(n+1)} + z_{i+1}) + Σ_{s=2}^{n−i} h^s/s! z_{i+s},
//       z_n(t_k) = z_n − h k_n sgn(e),   all right-hand values at t_{k−1}, e = z_0(t_{k−1}) − f_{k−1};
//       this keeps the homogeneous accuracy |z_i − f^{(i)}| = O(L h^{n+1−i}) that the plain Euler
//       step loses for n ≥ 2. For n = 1 it coincides with explicit_euler.
//     Both explicit schemes are the published maps z_{k} = Φ(z_{k−1}, f_{k−1}, h_k): the estimate
//     returned at t_k uses the samples up to t_{k−1}.
//   implicit: implicit (backward) Euler with the set-valued sign, e_k = z_0(t_k) − f_k:
//       z_n(t_k) = z_n − H_{n+1} k_n s,  s ∈ Sgn(e_k),
//       z_i(t_k) = z_i + H_{i+1} (−k_i ⌊e_k⌉^{(n−i)/(n+1)} + z_{i+1}(t_k)),
//     with H_j = h for a constant period (the plain implicit Euler step). For a varying period,
//     H_j = (t_k − t_{k−j}) / j: on the sliding set (below) the states are then j! times the Newton
//     divided differences f[t_k, …, t_{k−j}], whatever the periods (with H_j = h they would be
//     backward differences over unequal steps, and the sliding set would be lost at every change
//     of h). The last n periods are kept in the state; those not yet seen after a reset are
//     taken equal to the current one.
//     Substituting upwards gives one scalar equation in e_k, with P_j = H_1 ⋯ H_j (P_0 = 1) and
//     w = Σ_{j=0}^{n} P_j z_j − f_k:
//       e_k + Σ_{i=0}^{n−1} P_{i+1} k_i ⌊e_k⌉^{(n−i)/(n+1)} + P_{n+1} k_n s = w.
//     If |w| ≤ P_{n+1} k_n: e_k = 0 and s = w / (P_{n+1} k_n). Otherwise e_k = sgn(w) x^{n+1} where
//     x > 0 is the unique root of x^{n+1} + Σ P_{i+1} k_i x^{n−i} = |w| − P_{n+1} k_n (increasing
//     and convex in x ≥ 0); for n = 1 in closed form (Brogliato, Polyakov & Efimov 2020;
//     Mojallizadeh, Brogliato et al. 2021):  x = 2c / (h k_0 + sqrt(h² k_0² + 4c)),  c = |w| − P_2 k_1;
//     for n ≥ 2 by Newton's method from an upper bound of the root (monotone, no overshoot).
//     Sliding set. w is the error of extrapolating f to t_k with the Newton polynomial through
//     t_{k−1} … t_{k−1−n}, w = −f^{(n+1)}(ξ) Π_{i=1}^{n+1} (t_k − t_{k−i}) / (n+1)!, so e_k = 0 holds
//     at every sample once reached, as long as |f^{(n+1)}| ≤ λ_0 L, for any periods. There
//     z_0 = f_k and z_1 = f[t_k, t_{k−1}] (the backward difference): z_1 alone carries the bias
//     −h f''/2 for every n. For n ≥ 2 the estimate returned is therefore the derivative at t_k of
//     the Newton interpolant of the last n + 1 samples,
//       β̇̂ = Σ_{j=1}^{n} z_j / j! · Π_{m=1}^{j−1} (t_k − t_{k−m})
//     (for a constant period Σ h^{j−1}/j z_j = (1/h) Σ ∇^j f / j, i.e. h D = −ln(1 − ∇) truncated),
//     whose error on the sliding set is f^{(n+1)}(ξ) Π_{m=1}^{n} (t_k − t_{k−m}) / (n+1)!, i.e.
//     h^n M_{n+1} / (n + 1) for a constant period. This follows the idea of Seeber (2024, "Proper
//     implicit discretization of arbitrary-order robust exact differentiators": outputs as linear
//     combinations of the states); the scheme here is derived independently and not claimed to be
//     identical to Seeber's. For n = 1 the estimate is z_1.
//
// State: [z_0, …, z_n, f_{k−1}] (+ the periods h_{k−1}, …, h_{k−n} for implicit). Reset:
// z_0 = β_d0, z_1…z_n = 0, f_{k−1} = β_d0, periods unknown. A sample with h ≤ 0 (the first after
// reset) only records the sample. Should an update ever produce a non-finite value (possible only
// with inputs near the overflow limit), the differentiator restarts at the sample and returns 0,
// so the output is finite for every finite input.
//
// Signals: z0 (the estimate of β_d itself) and raw (the estimate before that restart).
#include <array>
#include <cmath>
#include <ntrailer/sdk.hpp>

namespace ntrailer {

class Levant final : public EstimatorPlugin<Levant> {
 public:
  static constexpr int kMaxOrder = 5;
  static constexpr const char* kName = "levant";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kDescription =
      "Levant's robust exact differentiator of order 1..5 (explicit Euler, implicit or homogeneous discretisation)";
  static constexpr const char* kCitation =
      "A. Levant, Higher-order sliding modes, differentiation and output-feedback control, IJC 76(9/10), 2003; "
      "M. Livne, A. Levant, Proper discretization of homogeneous differentiators, Automatica 50(9), 2014";

  static std::vector<ParameterSpec> parameters() {
    auto order = ParameterSpec::integer("order", 1, "differentiation order n (the estimate is the first derivative)");
    order.at_least(1).at_most(kMaxOrder);
    return {order,
            ParameterSpec::real("L", 1.0, "Lipschitz constant of the n-th derivative: |d^(n+1) beta_d/dt^(n+1)| <= L",
                                "rad/s^(n+1)")
                .positive(),
            ParameterSpec::text("discretisation", "implicit", {"explicit_euler", "implicit", "homogeneous"},
                                "explicit_euler, implicit (backward Euler, set-valued sign) or homogeneous "
                                "(Livne-Levant, Euler plus Taylor terms)")};
  }

  explicit Levant(const ParameterValues& p)
      : n_(static_cast<int>(p.integer("order"))), method_(method_of(p.text("discretisation"))) {
    const double L = p.real("L");
    // Recursive-form sequence of Levant 2003, then the non-recursive gains λ̃ (see the header).
    constexpr std::array<double, kMaxOrder + 1> lambda{1.1, 1.5, 2.0, 3.0, 5.0, 8.0};
    std::array<double, kMaxOrder + 1> tilde{};
    tilde[n_] = lambda[n_];
    for (int j = n_ - 1; j >= 0; --j) tilde[j] = lambda[j] * std::pow(tilde[j + 1], double(j) / double(j + 1));
    for (int i = 0; i <= n_; ++i) k_[i] = tilde[n_ - i] * std::pow(L, double(i + 1) / double(n_ + 1));
    for (int s = 0; s <= kMaxOrder; ++s) inv_factorial_[s] = s == 0 ? 1.0 : inv_factorial_[s - 1] / s;
  }

  int state_size() const override { return n_ + 2 + (method_ == Method::Implicit ? n_ : 0); }
  void reset(std::span<double> s, double beta_d0, double) const override {
    for (int i = 0; i < state_size(); ++i) s[i] = 0.0;  // periods: 0 = not seen yet
    s[0] = beta_d0;
    s[n_ + 1] = beta_d0;
  }

  std::vector<std::string> signal_names() const override { return {"z0", "raw"}; }
  EstimatorOutput estimate(std::span<double> s, const EstimatorInput& in) const override {
    const double y = update(s, in);
    if (!in.signals.empty()) in.signals[0] = s[0];
    return {y, false};
  }

 private:
  double update(std::span<double> s, const EstimatorInput& in) const {
    const double h = in.h, f = in.beta_d;
    double* z = s.data();
    double* past = z + n_ + 2;  // implicit only: h_{k−1}, …, h_{k−n}
    if (!(h > 0.0) || !std::isfinite(h)) {  // first sample after reset (or no time elapsed)
      s[n_ + 1] = f;
      const double y = output(z, past);
      if (!in.signals.empty()) in.signals[1] = y;
      return y;
    }
    switch (method_) {
      case Method::ExplicitEuler: step_explicit(z, s[n_ + 1], h, false); break;
      case Method::Homogeneous: step_explicit(z, s[n_ + 1], h, true); break;
      case Method::Implicit:
        step_implicit(z, f, h, past);
        for (int i = n_ - 1; i >= 1; --i) past[i] = past[i - 1];
        past[0] = h;
        break;
    }
    s[n_ + 1] = f;
    const double y = output(z, past);
    if (!in.signals.empty()) in.signals[1] = y;
    bool finite = std::isfinite(y);
    for (int i = 0; i < state_size(); ++i) finite = finite && std::isfinite(s[i]);
    if (!finite) {  // restart at the sample rather than propagate inf/NaN
      reset(s, f, in.t);
      return 0.0;
    }
    return y;
  }

  enum class Method { ExplicitEuler, Implicit, Homogeneous };
  static Method method_of(const std::string& m) {
    return m == "explicit_euler" ? Method::ExplicitEuler : m == "homogeneous" ? Method::Homogeneous : Method::Implicit;
  }
  static double sgn(double x) { return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0; }
  /// |e|^{1/(n+1)}: the powers |e|^{(n−i)/(n+1)} are its integer powers.
  double root(double a) const {
    switch (n_) {
      case 1: return std::sqrt(a);
      case 2: return std::cbrt(a);
      case 3: return std::sqrt(std::sqrt(a));
      default: return std::pow(a, 1.0 / (n_ + 1));
    }
  }

  /// z_1, or for implicit with n ≥ 2 the derivative of the Newton interpolant (header, "implicit");
  /// past[0 … n−1] = h_k, h_{k−1}, … after the step (0: not seen, no sample yet: z_2… are 0 then).
  double output(const double* z, const double* past) const {
    if (method_ != Method::Implicit || n_ == 1) return z[1];
    double y = z[1], prod = 1.0, d = 0.0;
    for (int j = 2; j <= n_; ++j) {
      d += past[j - 2] > 0.0 ? past[j - 2] : past[0];  // t_k − t_{k−j+1}
      prod *= d / j;                                     // Π_{m<j} (t_k − t_{k−m}) / j!
      y += prod * z[j];
    }
    return y;
  }

  void step_explicit(double* z, double f_prev, double h, bool taylor) const {
    const double e = z[0] - f_prev, sg = sgn(e);
    const double r = root(std::abs(e));
    std::array<double, kMaxOrder + 1> rp{};  // rp[m] = r^m
    rp[0] = 1.0;
    for (int m = 1; m <= n_; ++m) rp[m] = rp[m - 1] * r;
    std::array<double, kMaxOrder + 1> out{};
    for (int i = 0; i < n_; ++i) {
      double v = z[i] + h * (z[i + 1] - k_[i] * rp[n_ - i] * sg);
      if (taylor) {
        double hs = h;
        for (int q = 2; q <= n_ - i; ++q) {
          hs *= h;
          v += hs * inv_factorial_[q] * z[i + q];
        }
      }
      out[i] = v;
    }
    out[n_] = z[n_] - h * k_[n_] * sg;
    for (int i = 0; i <= n_; ++i) z[i] = out[i];
  }

  void step_implicit(double* z, double f, double h, const double* past) const {
    // H_j = (t_k − t_{k−j})/j (periods not seen yet are taken equal to h);  P_j = H_1 ⋯ H_j
    std::array<double, kMaxOrder + 2> H{}, P{};
    double d = 0.0;
    P[0] = 1.0;
    for (int j = 1; j <= n_ + 1; ++j) {
      d += j == 1 ? h : (past[j - 2] > 0.0 ? past[j - 2] : h);
      H[j] = d / j;
      P[j] = P[j - 1] * H[j];
    }
    // w = Σ P_j z_j − f ;  c_i = P_{i+1} k_i
    double w = -f;
    std::array<double, kMaxOrder + 2> c{};
    for (int j = 0; j <= n_; ++j) {
      w += P[j] * z[j];
      c[j] = P[j + 1] * k_[j];
    }
    const double pkn = c[n_];  // P_{n+1} k_n
    const double aw = std::abs(w), sw = sgn(w);
    double x = 0.0, s = 0.0;  // x = |e_k|^{1/(n+1)}, s ∈ Sgn(e_k)
    if (aw <= pkn) {
      s = pkn > 0.0 ? w / pkn : 0.0;
    } else {
      s = sw;
      const double rhs = aw - pkn;
      if (n_ == 1) {
        const double b = c[0];
        x = 2.0 * rhs / (b + std::sqrt(b * b + 4.0 * rhs));
      } else {
        x = solve_root(c.data(), rhs);
      }
    }
    // z_n first, then downwards: z_i(t_k) = z_i + H_{i+1}(−k_i sgn(e) x^{n−i} + z_{i+1}(t_k))
    z[n_] -= H[n_ + 1] * k_[n_] * s;
    std::array<double, kMaxOrder + 2> xp{};  // xp[m] = x^m, m = 0 … n+1
    xp[0] = 1.0;
    for (int m = 1; m <= n_ + 1; ++m) xp[m] = xp[m - 1] * x;
    for (int i = n_ - 1; i >= 1; --i) z[i] += H[i + 1] * (z[i + 1] - k_[i] * s * xp[n_ - i]);
    z[0] = f + sw * xp[n_ + 1];  // = z_0 + H_1(−k_0 ⌊e⌉^{n/(n+1)} + z_1(t_k)), without the cancellation
  }

  /// Root x > 0 of P(x) = x^{n+1} + Σ_{i<n} c_i x^{n−i} − rhs (rhs > 0): P is increasing and convex
  /// on x ≥ 0, so Newton's method started above the root decreases monotonically onto it.
  double solve_root(const double* c, double rhs) const {
    // Each term alone is ≤ rhs at the root, so every single-term solution bounds it from above,
    // and the smallest of them is within a factor n+1 of the root.
    double x = root(rhs);
    for (int i = 0; i < n_; ++i)
      if (c[i] > 0.0) x = std::min(x, std::pow(rhs / c[i], 1.0 / (n_ - i)));
    for (int it = 0; it < 100; ++it) {
      // P and P' by Horner: coefficients of x^{n+1}, x^n, …, x^1: 1, c_0, …, c_{n−1}
      double p = 1.0, dp = 0.0;
      for (int i = 0; i < n_; ++i) {
        dp = dp * x + p;
        p = p * x + c[i];
      }
      dp = dp * x + p;
      p = p * x - rhs;
      if (!(p > 0.0) || !(dp > 0.0)) break;  // at (or, by rounding, just below) the root
      const double dx = p / dp;
      x -= dx;
      if (!(x > 0.0)) { x = 0.0; break; }
      if (dx <= 1e-15 * x) break;
    }
    return x;
  }

  int n_;
  Method method_;
  std::array<double, kMaxOrder + 1> k_{};
  std::array<double, kMaxOrder + 1> inv_factorial_{};
};

}  // namespace ntrailer

NTRAILER_ESTIMATOR(ntrailer::Levant)
