// Filtered β̇ (Remark 1): β̇_dF = L⁻¹{ s β_d(s) / (1 + s T_F) }, discretised for the actual sample
// period h (recomputed each sample, so variable periods work):
//   exact (ramp-invariant): y_k = a y_{k−1} + (1 − a)/h (u_k − u_{k−1}),   a = e^{−h/T_F}
//   tustin:                 y_k = [2(u_k − u_{k−1}) − (h − 2T_F) y_{k−1}] / (h + 2T_F)
//   backward_euler:         y_k = [u_k − u_{k−1} + T_F y_{k−1}] / (h + T_F)
// The first sample after reset returns 0 (no history).
//
// order = 2: the critically damped second-order variant s / (1 + s T_F)², realised as the
// first-order filter above (x_k, the same three formulas with y → x) followed by the lag
// 1/(1 + s T_F) (y_k):
//   exact (ramp-invariant: exact for β_d linear between samples, slope m = (u_k − u_{k−1})/h):
//       x_k = m + a (x_{k−1} − m)                            (= the order-1 exact formula),
//       y_k = m + a [(y_{k−1} − m) + (h/T_F)(x_{k−1} − m)]   (computed without forming m)
//   tustin:          x_k as above,  y_k = [h (x_k + x_{k−1}) − (h − 2T_F) y_{k−1}] / (h + 2T_F)
//   backward_euler:  x_k as above,  y_k = [h x_k + T_F y_{k−1}] / (h + T_F)
// For constant h: exact is the ramp-invariant equivalent of s/(1+sT_F)² as a whole (the exact
// response of the continuous cascade to β_d linear between samples, not a product of two
// ramp-invariant stages); tustin and backward_euler are the bilinear and backward-difference
// equivalents, which are products over the cascade. The first sample after reset returns 0 and
// sets x = y = 0. order = 1 is computed exactly as before (bit-identical outputs).
//
// The filter is written once over the scalar (start<T>, step<T>): double, and Lane4 for runs in SIMD
// lanes (LaneEstimatorPlugin, sweeps with --lanes).
//
// Signals: difference_quotient (u_k − u_{k−1})/h, the unfiltered derivative (0 on the first sample),
// and for order 2 first_stage x_k.
#include <cmath>
#include <ntrailer/sdk.hpp>

namespace ntrailer {

class Filtered final : public LaneEstimatorPlugin<Filtered> {
 public:
  static constexpr const char* kName = "filtered";
  static constexpr const char* kVersion = "1.1.0";
  static constexpr const char* kDescription =
      "filtered derivative of beta_d: s/(1+sT_F) (order 1) or s/(1+sT_F)^2 (order 2, critically damped)";
  static constexpr const char* kCitation = "Remark 1 of the paper (beta_dot_diF)";
  static std::vector<ParameterSpec> parameters() {
    return {ParameterSpec::real("T_F", 0.05, "filter time constant T_F", "s").positive(),
            ParameterSpec::text("discretisation", "exact", {"exact", "tustin", "backward_euler"},
                                "discrete equivalent: exact = ramp-invariant"),
            ParameterSpec::integer("order", 1, "filter order: 1 = s/(1+sT_F), 2 = s/(1+sT_F)^2").at_least(1).at_most(2)};
  }
  explicit Filtered(const ParameterValues& p)
      : T_(p.real("T_F")), method_(method_of(p.text("discretisation"))), order_(static_cast<int>(p.integer("order"))) {}

  int state_size() const override { return order_ == 1 ? 2 : 3; }  // [y_{k−1}, u_{k−1}] (+ x_{k−1})
  void reset(std::span<double> s, double beta_d0, double) const override { start(s, beta_d0); }
  std::vector<std::string> signal_names() const override {
    if (order_ == 2) return {"difference_quotient", "first_stage"};
    return {"difference_quotient"};
  }
  EstimatorOutput estimate(std::span<double> s, const EstimatorInput& in) const override {
    if (!in.signals.empty()) in.signals[0] = in.h > 0.0 ? (in.beta_d - s[1]) / in.h : 0.0;
    const double y = step(s, in.beta_d, in.h);
    if (order_ == 2 && !in.signals.empty()) in.signals[1] = s[2];
    return {y, false};
  }

  template <class T>
  void start(std::span<T> s, const T& beta_d0) const {
    s[0] = T{};
    s[1] = beta_d0;
    if (order_ == 2) s[2] = T{};
  }
  /// The filter's sample: β_d(t_k) = u, h = t_k − t_{k−1} (0 on the first sample).
  template <class T>
  T step(std::span<T> s, const T& u, double h) const {
    return order_ == 2 ? estimate2(s, u, h) : estimate1(s, u, h);
  }

 private:
  /// order 1: s[0] = y_{k−1}, s[1] = u_{k−1}.
  template <class T>
  T estimate1(std::span<T> s, const T& u, double h) const {
    const T du = u - s[1];
    T y{};
    if (h > 0.0) {
      switch (method_) {
        case Method::Exact: {
          const double a = std::exp(-h / T_);
          y = a * s[0] + (1.0 - a) / h * du;
          break;
        }
        case Method::Tustin: y = (2.0 * du - (h - 2.0 * T_) * s[0]) / (h + 2.0 * T_); break;
        case Method::BackwardEuler: y = (du + T_ * s[0]) / (h + T_); break;
      }
    }
    s[0] = y;
    s[1] = u;
    return y;
  }

  /// order 2: s[0] = y_{k−1}, s[1] = u_{k−1}, s[2] = x_{k−1} (the first-order filtered derivative).
  template <class T>
  T estimate2(std::span<T> s, const T& u, double h) const {
    const T du = u - s[1], x0 = s[2], y0 = s[0];
    T x{}, y{};
    if (h > 0.0) {
      switch (method_) {
        case Method::Exact: {
          // y_k = a y_{k−1} + r a x_{k−1} + g(r)/h (u_k − u_{k−1}),  r = h/T_F, g(r) = 1 − e^{−r}(1 + r):
          // the form above with m = du/h expanded, which stays finite for any h > 0.
          const double r = h / T_, a = std::exp(-r), ra = a > 0.0 ? r * a : 0.0;
          x = a * x0 + (1.0 - a) / h * du;
          y = a * y0 + ra * x0 + g(r) / h * du;
          break;
        }
        case Method::Tustin:
          x = (2.0 * du - (h - 2.0 * T_) * x0) / (h + 2.0 * T_);
          y = (h * (x + x0) - (h - 2.0 * T_) * y0) / (h + 2.0 * T_);
          break;
        case Method::BackwardEuler:
          x = (du + T_ * x0) / (h + T_);
          y = (h * x + T_ * y0) / (h + T_);
          break;
      }
    }
    s[0] = y;
    s[1] = u;
    s[2] = x;
    return y;
  }

  /// g(r) = 1 − e^{−r}(1 + r) = Σ_{k≥2} (−1)^k (k−1) r^k / k!, by its series where the direct form cancels.
  static double g(double r) {
    if (r > 700.0) return 1.0;  // e^{−r}(1 + r) underflows (and r may be inf)
    if (r >= 0.1) return 1.0 - std::exp(-r) * (1.0 + r);
    double term = -r, sum = 0.0;  // term = (−1)^k r^k / k! after the update below
    for (int k = 2; k <= 12; ++k) {
      term *= -r / k;
      sum += (k - 1) * term;
    }
    return sum;
  }

  enum class Method { Exact, Tustin, BackwardEuler };
  static Method method_of(const std::string& m) {
    return m == "tustin" ? Method::Tustin : m == "backward_euler" ? Method::BackwardEuler : Method::Exact;
  }
  double T_;
  Method method_;
  int order_;
};

}  // namespace ntrailer

NTRAILER_ESTIMATOR(ntrailer::Filtered)
