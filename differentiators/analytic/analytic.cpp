// The exact β̇_di: the Lie derivative of β_di along the desired flow (every segment moving with
// its desired velocities), computed by the controller with Taylor-series (jet) arithmetic pushed
// through the reference, the tracker and the SCM chain (docs/mathematics.md, "exact β̇").
// It coincides with the true derivative on the manifold β = β_d. Optional safeguards, applied to
// the exact value: a saturation |β̇| ≤ limit (0 = none) and a first-order low-pass with time
// constant T_F (0 = none). The value is reported exact only when neither acts (the controller then
// propagates it exactly along the chain); signal: lie_derivative, the exact value before both.
#include <algorithm>
#include <cmath>
#include <limits>
#include <ntrailer/sdk.hpp>

namespace ntrailer {

class Analytic final : public EstimatorPlugin<Analytic> {
 public:
  static constexpr const char* kName = "analytic";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kDescription = "exact beta_dot_d: Lie derivative along the desired flow (jets)";
  static constexpr const char* kCitation = "eq. (8) differentiated formally, Remark 1 of the paper; ntrailer docs/mathematics.md";
  static std::vector<ParameterSpec> parameters() {
    return {ParameterSpec::real("limit", 0.0, "saturation of the returned value, |beta_dot| <= limit (0 = none)",
                                "rad/s")
                .at_least(0.0),
            ParameterSpec::real("T_F", 0.0, "low-pass time constant applied to the exact value (0 = none)", "s")
                .at_least(0.0)};
  }
  explicit Analytic(const ParameterValues& p) : limit_(p.real("limit")), T_(p.real("T_F")) {}

  bool needs_lie_derivative() const override { return true; }
  int state_size() const override { return 1; }  // low-pass output
  void reset(std::span<double> s, double, double) const override { s[0] = std::numeric_limits<double>::quiet_NaN(); }
  std::vector<std::string> signal_names() const override { return {"lie_derivative"}; }
  EstimatorOutput estimate(std::span<double> s, const EstimatorInput& in) const override {
    const bool saturated = limit_ > 0.0 && std::abs(in.lie_derivative) > limit_;
    double y = limit_ > 0.0 ? std::clamp(in.lie_derivative, -limit_, limit_) : in.lie_derivative;
    const bool filtered = T_ > 0.0 && !std::isnan(s[0]);
    if (filtered) {
      const double a = std::exp(-in.h / T_);
      y = a * s[0] + (1.0 - a) * y;
    }
    s[0] = y;
    if (!in.signals.empty()) in.signals[0] = in.lie_derivative;
    return {y, !saturated && !filtered};
  }

 private:
  double limit_, T_;
};

}  // namespace ntrailer

NTRAILER_ESTIMATOR(ntrailer::Analytic)
