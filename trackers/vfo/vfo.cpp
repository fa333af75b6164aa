// VFO tracker (Section 3.2, eqs. 24–26; Michałek & Kozłowski, ref. [4] of the paper).
//   Φ_ω = k_a e_a + θ̇_a,   Φ_v = h_x cos θ_N + h_y sin θ_N                        (24)
//   h = k_p [e_x, e_y] + [ẋ_t, ẏ_t],   e_a = θ_a − θ_N                             (25)
//   θ_a = Atan2c(σ h_y, σ h_x),   θ̇_a = (ḣ_y h_x − h_y ḣ_x)/(h_x² + h_y²)         (26)
// ḣ = k_p ė + q̈_t with ė = q̇_t − q̇ and q̇ from the unicycle with v_N := Φ_v (no algebraic loop).
// The law also runs in SIMD lanes (LaneTrackerPlugin: Monte Carlo sweeps with --lanes).
#include <cmath>
#include <ntrailer/sdk.hpp>

namespace ntrailer {

class Vfo final : public LaneTrackerPlugin<Vfo> {
 public:
  static constexpr const char* kName = "vfo";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kDescription = "Vector-Field-Orientation tracker, eqs. (24)-(26)";
  static constexpr const char* kCitation =
      "M. Michalek, K. Kozlowski, Vector-Field-Orientation feedback control method for a differentially driven "
      "vehicle, IEEE TCST 18(1), 2010";
  static std::vector<ParameterSpec> parameters() {
    return {ParameterSpec::real("k_a", 2.0, "orienting gain k_a of (24)", "1/s").positive(),
            ParameterSpec::real("k_p", 1.0, "position gain k_p of (25)", "1/s").positive()};
  }
  // Design capability (ntrailer design): linearised on a line the loop has the poles −k_a and −k_p,
  // so ω = −c_θ θ − c_y y needs k_a + k_p = c_θ and k_a k_p = c_y v: real roots only.
  static OuterLawRealisation realise_outer_law(const OuterLaw& law) {
    OuterLawRealisation r;
    r.model = "poles -k_a, -k_p";
    const double disc = law.c_theta * law.c_theta - 4 * law.c_y * law.v;
    if (disc >= 0 && law.c_theta > 0 && law.c_y * law.v > 0)
      r.values = {{"k_a", (law.c_theta + std::sqrt(disc)) / 2}, {"k_p", (law.c_theta - std::sqrt(disc)) / 2}};
    else
      r.why_not = "it needs real outer poles; here k_a, k_p would be complex";
    return r;
  }
  static std::vector<Capability> capabilities() { return {outer_law_capability<Vfo>()}; }

  explicit Vfo(const ParameterValues& p) : ka_(p.real("k_a")), kp_(p.real("k_p")) {}

  int memory_size() const override { return 1; }  // the Atan2c of θ_a
  /// θ_a (26) and the orientation error e_a = θ_a − θ_N.
  std::vector<std::string> signal_names() const override { return {"theta_a", "e_a"}; }

  template <class T>
  TrackerOutput<T> law(const TrackerInput<T>& in, TrackerContext<T>& ctx) const {
    const auto& r = in.ref;
    const T& th = in.q.theta;
    const auto [s, c] = sin_cos(th);
    const T hx = kp_ * (r.q.x - in.q.x) + r.dq.x;  // (25)
    const T hy = kp_ * (r.q.y - in.q.y) + r.dq.y;
    const T v = hx * c + hy * s;                   // (24) pushing control
    const T dhx = kp_ * (r.dq.x - v * c) + r.ddq.x;
    const T dhy = kp_ * (r.dq.y - v * s) + r.ddq.y;
    const T theta_a = ctx.atan2c(0, in.sigma * hy, in.sigma * hx, value(th));  // (26)
    const T dtheta_a = (dhy * hx - hy * dhx) / (hx * hx + hy * hy);
    if (ctx.logging()) {
      ctx.signal(0, theta_a);
      ctx.signal(1, theta_a - th);
    }
    return {ka_ * (theta_a - th) + dtheta_a, v};   // (24) orienting control
  }

 private:
  double ka_, kp_;
};

}  // namespace ntrailer

NTRAILER_TRACKER(ntrailer::Vfo)
