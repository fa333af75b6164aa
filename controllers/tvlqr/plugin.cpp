// Controller plugin `tvlqr`: time-varying LQR along the feasible full reference (tvlqr.hpp,
// docs/baselines.md). The sample period is the loop's h; the gains are recomputed every
// gain_period by the Riccati recursion over `stages` stages of stage_dt. With hitch offsets in the
// context (an off-axle plant) the model linearised is the off-axle chain along its own reference
// (off_axle_reference.hpp) unless off_axle: false, as nmpc's (refused on a standard plant, where it
// would change nothing: off_axle_parameter.hpp).
#include <ntrailer/sdk.hpp>

#include "plugin/baseline_controller.hpp"
#include "plugin/off_axle_parameter.hpp"
#include "plugin/weight_parameters.hpp"
#include "tvlqr/tvlqr.hpp"

namespace ntrailer::baselines {

class TvlqrPlugin final : public ControllerFactory {
 public:
  static constexpr const char* kName = "tvlqr";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kDescription =
      "time-varying LQR on the full N-trailer model along the feasible reference (receding Riccati recursion)";
  static constexpr const char* kCitation = "docs/baselines.md";
  static std::vector<ParameterSpec> parameters() {
    const TvlqrParameters d;
    std::vector<ParameterSpec> v = weight_parameters();
    v.push_back(ParameterSpec::integer("stages", d.stages, "H, stages of the Riccati recursion").at_least(1).at_most(10000));
    v.push_back(ParameterSpec::real("stage_dt", d.stage_dt, "Δ, length of one stage", "s").positive());
    v.push_back(ParameterSpec::integer("substeps", d.substeps, "RK4 steps per stage of the linearisation").at_least(1).at_most(100));
    v.push_back(ParameterSpec::real("terminal", d.terminal, "P_H = terminal · Q").at_least(0.0));
    v.push_back(ParameterSpec::real("gain_period", d.gain_period, "how often K_0 is recomputed", "s").positive());
    v.push_back(off_axle_parameter("linearise"));
    return v;
  }
  explicit TvlqrPlugin(const ParameterValues& v) : weights_(read_weights(v)) {
    p_.stages = static_cast<int>(v.integer("stages"));
    p_.stage_dt = v.real("stage_dt");
    p_.substeps = static_cast<int>(v.integer("substeps"));
    p_.terminal = v.real("terminal");
    p_.gain_period = v.real("gain_period");
    p_.weights = weights_;
    off_axle_ = v.boolean("off_axle");
  }
  std::unique_ptr<Controller> make(const ControllerContext& c) const override {
    check_off_axle(off_axle_, c, "linearisation");
    check_context(c, kName);
    TvlqrParameters p = p_;
    p.sample_period = c.sample_period;
    FullModel model(c.lengths, off_axle_ ? c.hitch_offsets : std::vector<double>{});
    return std::make_unique<BaselineController<TvlqrController>>(kName, TvlqrController(std::move(model), p), c,
                                                                 p.stages * p.stage_dt + p.gain_period);
  }

 private:
  TrackingWeights weights_;
  TvlqrParameters p_;
  bool off_axle_ = true;
};

}  // namespace ntrailer::baselines

NTRAILER_CONTROLLER(ntrailer::baselines::TvlqrPlugin)
