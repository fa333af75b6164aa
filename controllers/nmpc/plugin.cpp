// Controller plugin `nmpc`: multiple-shooting NMPC on the full kinematics, one real-time iteration
// every update_period with the input held in between (nmpc.hpp, docs/baselines.md), or with
// solver: ipopt the horizon solved to convergence at every update (the accuracy reference, slow);
// start_iterations > 1 or line_search: the RTI's robust start (sqp.hpp).
// Rate bounds of 0 mean "none". With hitch offsets in the context (an off-axle plant) the
// prediction model is the off-axle chain unless off_axle: false. A parameter the chosen solver does
// not read, set away from its default, is refused by make() at its key (not_applying). The only
// plugin linking Ipopt.
#include <algorithm>
#include <limits>
#include <ntrailer/sdk.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nmpc/ipopt_ocp.hpp"
#include "nmpc/nmpc.hpp"
#include "nmpc/sqp.hpp"
#include "plugin/baseline_controller.hpp"
#include "plugin/off_axle_parameter.hpp"
#include "plugin/weight_parameters.hpp"

namespace ntrailer::baselines {

class NmpcPlugin final : public ControllerFactory {
 public:
  static constexpr const char* kName = "nmpc";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kDescription =
      "NMPC on the full N-trailer kinematics: multiple shooting, real-time iteration, interior-point QP";
  static constexpr const char* kCitation = "docs/baselines.md";
  static std::vector<ParameterSpec> parameters() {
    const NmpcParameters d;
    std::vector<ParameterSpec> v = weight_parameters();
    v.push_back(ParameterSpec::integer("stages", d.ocp.stages, "H, shooting intervals").at_least(1).at_most(1000));
    v.push_back(ParameterSpec::real("stage_dt", d.ocp.stage_dt, "Δ, length of one shooting interval", "s").positive());
    v.push_back(ParameterSpec::integer("substeps", d.ocp.substeps, "RK4 steps per interval").at_least(1).at_most(100));
    v.push_back(ParameterSpec::real("terminal", d.ocp.terminal, "weight at the end of the terminal LQ recursion").at_least(0.0));
    v.push_back(ParameterSpec::integer("terminal_stages", d.ocp.terminal_stages,
                                       "stages of the LQ recursion behind the horizon (0: P = terminal · Q)")
                    .at_least(0).at_most(10000));
    v.push_back(ParameterSpec::real("update_period", d.update_period, "period of the real-time iteration", "s").positive());
    v.push_back(ParameterSpec::real("omega_max", d.ocp.omega_max, "|ω_0| bound", "rad/s").positive());
    v.push_back(ParameterSpec::real("v_max", d.ocp.v_max, "|v_0| bound", "m/s").positive());
    v.push_back(ParameterSpec::real("omega_rate_max", 0.0, "|ω̇_0| bound (0: none)", "rad/s^2").at_least(0.0));
    v.push_back(ParameterSpec::real("v_rate_max", 0.0, "|v̇_0| bound (0: none)", "m/s^2").at_least(0.0));
    v.push_back(ParameterSpec::text("solver", "rti", {"rti", "ipopt"},
                                    "rti: one Gauss-Newton SQP step per update; ipopt: converged by Ipopt (a parameter "
                                    "of the other solver set away from its default is refused)"));
    v.push_back(ParameterSpec::text("ipopt_hessian", "exact", {"exact", "limited-memory"},
                                    "solver ipopt only: the Lagrangian's Hessian exact (second-order RK4 sensitivities) "
                                    "or Ipopt's limited-memory BFGS"));
    v.push_back(ParameterSpec::text("qp", "riccati", {"riccati", "condensed"},
                                    "solver rti only: the QP's form, riccati (stage-wise, O(H); accurate at long horizons) "
                                    "or condensed (dense, O(H^3); its Hessian's conditioning grows with the unstable "
                                    "prediction)"));
    v.push_back(ParameterSpec::real("qp_tolerance", d.qp.tolerance,
                                    "solver rti only: the QP's interior point, tolerance on the scaled KKT residuals")
                    .positive());
    v.push_back(ParameterSpec::real("qp_centring_floor", d.qp.centring_floor,
                                    "solver rti only: the QP's interior point, floor on the centring target σμ (0: "
                                    "Mehrotra's rule as is)")
                    .at_least(0.0));
    v.push_back(ParameterSpec::real("beta_max", d.ocp.beta_max, "|β_i| bound: the jack-knife limit less a margin", "rad")
                    .positive());
    v.push_back(off_axle_parameter("predict"));
    const SqpOptions st;
    v.push_back(ParameterSpec::integer("start_iterations", st.iterations,
                                       "solver rti only: Gauss-Newton steps per update at most while the step is large "
                                       "(1: one, the real-time iteration; docs/baselines.md §3, the robust start)")
                    .at_least(1).at_most(100));
    v.push_back(ParameterSpec::real("start_tolerance", st.tolerance,
                                    "solver rti with start_iterations > 1 only: another step only while the last one's "
                                    "max |δu| or its shooting gaps exceed this")
                    .at_least(0.0));
    v.push_back(ParameterSpec::boolean("line_search", st.line_search,
                                       "solver rti only: each step by Armijo backtracking on the l1 exact-penalty merit of "
                                       "the gaps (no step found: a run notice)"));
    return v;
  }
  explicit NmpcPlugin(const ParameterValues& v) {
    constexpr double kNone = std::numeric_limits<double>::infinity();
    OcpParameters& o = p_.ocp;
    o.weights = read_weights(v);
    o.stages = static_cast<int>(v.integer("stages"));
    o.stage_dt = v.real("stage_dt");
    o.substeps = static_cast<int>(v.integer("substeps"));
    o.terminal = v.real("terminal");
    o.terminal_stages = static_cast<int>(v.integer("terminal_stages"));
    o.omega_max = v.real("omega_max");
    o.v_max = v.real("v_max");
    o.omega_rate_max = v.real("omega_rate_max") > 0 ? v.real("omega_rate_max") : kNone;
    o.v_rate_max = v.real("v_rate_max") > 0 ? v.real("v_rate_max") : kNone;
    o.beta_max = v.real("beta_max");
    o.qp_form = v.text("qp") == "riccati" ? QpForm::riccati : QpForm::condensed;
    p_.update_period = v.real("update_period");
    p_.qp.tolerance = v.real("qp_tolerance");
    p_.qp.centring_floor = v.real("qp_centring_floor");
    off_axle_ = v.boolean("off_axle");
    IpoptOptions ipopt;
    ipopt.hessian = v.text("ipopt_hessian") == "exact" ? IpoptHessian::exact : IpoptHessian::limited_memory;
    const SqpOptions start{static_cast<int>(v.integer("start_iterations")), v.real("start_tolerance"),
                           v.boolean("line_search")};
    if (v.text("solver") == "ipopt") p_.solver = std::make_shared<IpoptHorizonSolver>(ipopt);
    else if (start.iterations > 1 || start.line_search) p_.solver = std::make_shared<SqpHorizonSolver>(start, p_.qp);
    refused_ = not_applying(v);
  }
  /// The first parameter set away from its default that the chosen solver does not read
  /// (docs/baselines.md §3, "Parameters that do not apply"): make() refuses it at its key. Its
  /// default is accepted: it is what the solver does anyway, and a resolved config.yaml lists every
  /// parameter, so it reruns as it is.
  static std::optional<ControllerInputError> not_applying(const ParameterValues& v) {
    const bool ipopt = v.text("solver") == "ipopt";
    std::vector<std::pair<std::string, std::string>> rules;  // (parameter, where it applies)
    if (ipopt) {
      for (const char* k : {"qp", "qp_tolerance", "qp_centring_floor", "start_iterations", "start_tolerance", "line_search"})
        rules.emplace_back(k, "applies to solver: rti only (solver: ipopt solves the horizon by Ipopt)");
    } else {
      rules.emplace_back("ipopt_hessian", "applies to solver: ipopt only (this is solver: rti)");
      if (v.integer("start_iterations") == 1)
        rules.emplace_back("start_tolerance", "applies only with start_iterations > 1 (one Gauss-Newton step per "
                                              "update takes no further step)");
    }
    for (const ParameterSpec& s : parameters())
      for (const auto& [key, why] : rules)
        if (s.name == key && v.all().at(key) != *s.default_value)
          return ControllerInputError(key, why + "; remove it or set it to its default " + to_string(*s.default_value));
    return std::nullopt;
  }
  /// The plan never asks more than the tractor can do: each input bound is the smaller of the
  /// parameter and plant.actuator's (a constraint of the QP, not a clip afterwards). The actuator's
  /// lag is not in the model.
  static NmpcParameters within_actuator(NmpcParameters p, const ActuatorLimits& a) {
    OcpParameters& o = p.ocp;
    o.omega_max = std::min(o.omega_max, a.omega_max);
    o.v_max = std::min(o.v_max, a.v_max);
    o.omega_rate_max = std::min(o.omega_rate_max, a.omega_rate_max);
    o.v_rate_max = std::min(o.v_rate_max, a.v_rate_max);
    return p;
  }
  std::unique_ptr<Controller> make(const ControllerContext& c) const override {
    if (refused_) throw *refused_;
    check_off_axle(off_axle_, c, "prediction");
    check_context(c, kName);
    const double ratio = p_.update_period / c.sample_period;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 || ratio < 0.5)
      throw std::invalid_argument("nmpc: update_period must be a multiple of the sample period");
    const NmpcParameters p = within_actuator(p_, c.actuator);
    const OcpParameters& o = p.ocp;
    FullModel model(c.lengths, off_axle_ ? c.hitch_offsets : std::vector<double>{});
    return std::make_unique<BaselineController<NmpcController>>(
        kName, NmpcController(std::move(model), p, c.notices), c, (o.stages + o.terminal_stages + 1) * o.stage_dt + p.update_period);
  }

 private:
  NmpcParameters p_;
  bool off_axle_ = true;
  std::optional<ControllerInputError> refused_;
};

}  // namespace ntrailer::baselines

NTRAILER_CONTROLLER(ntrailer::baselines::NmpcPlugin)
