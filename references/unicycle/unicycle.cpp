// The paper's reference family (Section 4): the last trailer moves as the unicycle (1) driven by
//   ω_t(τ) = c_ω + a_ω sin(b_ω τ + φ_ω),   v_t(τ) = c_v + a_v sin(b_v τ + φ_v)
// from q̄_t(0) = (θ, x, y). Sim1: ω_t = 0.15(1 + sin 0.3τ), v_t = −0.2; Sim2: ω_t = 0.15, v_t = −0.2.
// The config's reference: {omega, v, initial} form is this plugin's parameters written as keys.
#include <ntrailer/sdk.hpp>
#include <ntrailer/unicycle_reference.hpp>

namespace ntrailer {

class Unicycle final : public ReferenceFactory {
 public:
  static constexpr const char* kName = "unicycle";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kDescription =
      "the unicycle (1) driven by omega_t, v_t = offset + amplitude sin(frequency t + phase) (Sim1, Sim2, lines)";
  static constexpr const char* kCitation = "the paper, Section 4 (Sim1, Sim2)";
  static std::vector<ParameterSpec> parameters() {
    std::vector<ParameterSpec> p;
    for (const char* s : {"omega", "v"}) {
      const std::string n = s, unit = n == "v" ? "m/s" : "rad/s";
      p.push_back(ParameterSpec::real(n, n == "v" ? -0.2 : 0.0, "offset c of " + n + "_t", unit));
      p.push_back(ParameterSpec::real(n + "_amplitude", 0.0, "amplitude a of " + n + "_t", unit));
      p.push_back(ParameterSpec::real(n + "_frequency", 0.0, "angular frequency b of " + n + "_t", "rad/s"));
      p.push_back(ParameterSpec::real(n + "_phase", 0.0, "phase phi of " + n + "_t", "rad"));
    }
    p.push_back(ParameterSpec::real("theta", 0.0, "theta_t(0)", "rad"));
    p.push_back(ParameterSpec::real("x", 0.0, "x_t(0)", "m"));
    p.push_back(ParameterSpec::real("y", 0.0, "y_t(0)", "m"));
    return p;
  }

  explicit Unicycle(const ParameterValues& p)
      : omega_{p.real("omega"), p.real("omega_amplitude"), p.real("omega_frequency"), p.real("omega_phase")},
        v_{p.real("v"), p.real("v_amplitude"), p.real("v_frequency"), p.real("v_phase")},
        start_{p.real("theta"), p.real("x"), p.real("y")} {}

  std::unique_ptr<Reference> make(const ReferenceContext& c) const override {
    if (v_.min() * v_.max() <= 0.0)
      throw ReferenceInputError("v", "v_t must keep one sign and never vanish (assumption A1, sigma = sgn v_t)");
    if (const std::string why = UnicycleReference::infeasible(omega_, v_, c.horizon); !why.empty())
      throw ReferenceInputError("omega", why);
    return std::make_unique<UnicycleReference>(omega_, v_, start_, c.horizon);
  }

 private:
  Profile omega_, v_;
  Posture<double> start_;
};

}  // namespace ntrailer

NTRAILER_REFERENCE(ntrailer::Unicycle)
