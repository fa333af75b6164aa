// β̇_di := 0: the simplified implementation of Sim2 (the feed-forward of (11) omitted).
#include <ntrailer/sdk.hpp>

namespace ntrailer {

class Zero final : public LaneEstimatorPlugin<Zero> {
 public:
  static constexpr const char* kName = "zero";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kDescription = "omits the feed-forward term: beta_dot_d := 0";
  static constexpr const char* kCitation = "Section 3.1 and Sim2 of the paper";
  static std::vector<ParameterSpec> parameters() { return {}; }
  explicit Zero(const ParameterValues&) {}
  EstimatorOutput estimate(std::span<double> s, const EstimatorInput& in) const override {
    return {step(s, in.beta_d, in.h), false};
  }
  /// The law on any scalar (double; Lane4 for runs in SIMD lanes): no state, β̇_di = 0.
  template <class T>
  void start(std::span<T>, const T&) const {}
  template <class T>
  T step(std::span<T>, const T&, double) const {
    return T{};
  }
};

}  // namespace ntrailer

NTRAILER_ESTIMATOR(ntrailer::Zero)
