// The backward difference β̇̂(t_k) = (β_d(t_k) − β_d(t_{k−1}))/h_k — an example of an out-of-tree
// estimator. Its error on a smooth β_d is h/2 · β̈_d + O(h²) (Taylor: f(t−h) = f − h f' + h²/2 f''),
// first order in h; the conformance suite has no model of it, so the example declares one
// (CMakeLists.txt: --max-error, --order).
#include <cmath>
#include <ntrailer/sdk.hpp>

class Difference final : public ntrailer::EstimatorPlugin<Difference> {
 public:
  static constexpr const char* kName = "difference";
  static constexpr const char* kVersion = "0.1.0";
  static constexpr const char* kDescription = "backward difference of beta_d over one sample period (example)";
  static constexpr const char* kCitation = "the first backward difference; Remark 1 of the paper asks for any estimate";
  static std::vector<ntrailer::ParameterSpec> parameters() { return {}; }
  explicit Difference(const ntrailer::ParameterValues&) {}

  int state_size() const override { return 1; }  // β_d(t_{k−1})
  void reset(std::span<double> s, double beta_d0, double) const override { s[0] = beta_d0; }
  ntrailer::EstimatorOutput estimate(std::span<double> s, const ntrailer::EstimatorInput& in) const override {
    const double previous = s[0];
    s[0] = in.beta_d;
    if (!(in.h > 0.0)) return {0.0, false};  // first sample after reset: no period yet
    const double d = (in.beta_d - previous) / in.h;
    return {std::isfinite(d) ? d : 0.0, false};  // an estimate, never the exact Lie derivative
  }
};

NTRAILER_ESTIMATOR(Difference)
