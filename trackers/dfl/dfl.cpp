// Dynamic feedback linearisation tracker (Oriolo, De Luca, Vendittelli 2002).
//
// Flat output (x, y) of the unicycle; one integrator on the driving velocity, ξ = v, makes it
// linearisable by static feedback of the extended state (θ, x, y, ξ):
//   ẍ = a cos θ − ξ ω sin θ,   ÿ = a sin θ + ξ ω cos θ      (a = ξ̇)
// and with [ẍ, ÿ] := [u_1, u_2]
//   a = u_1 cos θ + u_2 sin θ,    ω = (u_2 cos θ − u_1 sin θ) / ξ,    v = ξ
//   u_1 = ẍ_d + k_p1 (x_d − x) + k_d1 (ẋ_d − ẋ),   u_2 = ÿ_d + k_p2 (y_d − y) + k_d2 (ẏ_d − ẏ),
//   ẋ = ξ cos θ, ẏ = ξ sin θ
// so that each position error obeys ë + k_d ė + k_p e = 0 (poles of s² + k_d s + k_p).
// The compensator state ξ lives in the context (state 0, ξ̇ = a returned by set_state_dot); the
// framework integrates it between samples. ξ(0) = the reference velocity projected on the heading,
// ẋ_d cos θ + ẏ_d sin θ = v_r cos(θ_r − θ).
//
// Singularity ξ = 0 (the law divides by ξ): ξ is used as σ·max(σξ, xi_min), i.e. at least xi_min in
// magnitude and with the sign σ of the reference motion (backward: ξ < 0). While held there, an
// acceleration pushing further towards 0 is not integrated (no wind-up). The held value is a
// constant (its jet has no derivatives). With v_r ≠ 0 and small errors the guard is inactive.
// With the same sign as v_r, ẋ → ẋ_d forces θ → θ_r, so the whole posture converges.
#include <ntrailer/sdk.hpp>

#include <algorithm>
#include <cmath>

namespace ntrailer {

class Dfl final : public TrackerPlugin<Dfl> {
 public:
  static constexpr const char* kName = "dfl";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kDescription =
      "Dynamic feedback linearisation of the unicycle (one integrator on v), PD on the flat output (x, y)";
  static constexpr const char* kCitation =
      "G. Oriolo, A. De Luca, M. Vendittelli, WMR control via dynamic feedback linearization: design, "
      "implementation, and experimental validation, IEEE Trans. Control Systems Technology 10(6), 2002, "
      "pp. 835-852 (trajectory tracking by dynamic feedback linearization with PD + feed-forward on x, y); "
      "singularity guard |xi| >= xi_min with the sign of v_r added here";
  static std::vector<ParameterSpec> parameters() {
    return {ParameterSpec::real("k_p1", 1.0, "proportional gain on x_d - x", "1/s^2").positive(),
            ParameterSpec::real("k_p2", 1.0, "proportional gain on y_d - y", "1/s^2").positive(),
            ParameterSpec::real("k_d1", 2.0, "derivative gain on xdot_d - xdot", "1/s").positive(),
            ParameterSpec::real("k_d2", 2.0, "derivative gain on ydot_d - ydot", "1/s").positive(),
            ParameterSpec::real("xi_min", 0.01,
                                "smallest |xi| = |v| used (singularity guard at xi = 0; sign kept = sigma)", "m/s")
                .positive()};
  }
  explicit Dfl(const ParameterValues& p)
      : kp1_(p.real("k_p1")), kp2_(p.real("k_p2")), kd1_(p.real("k_d1")), kd2_(p.real("k_d2")),
        xi_min_(p.real("xi_min")) {}

  int state_size() const override { return 1; }  // ξ = v

  void initial_state(const TrackerInput<double>& in, std::span<double> x) const override {
    const double xi = in.ref.dq.x * std::cos(in.q.theta) + in.ref.dq.y * std::sin(in.q.theta);
    x[0] = in.sigma * std::max(in.sigma * xi, xi_min_);
  }

  template <class T>
  TrackerOutput<T> law(const TrackerInput<T>& in, TrackerContext<T>& ctx) const {
    using std::cos;
    using std::sin;
    const double sigma = in.sigma;
    const T& xi_state = ctx.state(0);
    const bool held = sigma * value(xi_state) < xi_min_;
    const T xi = held ? constant_like(xi_state, sigma * xi_min_) : xi_state;
    const auto& r = in.ref;
    const auto [s, c] = sin_cos(in.q.theta);
    const T u1 = r.ddq.x + kp1_ * (r.q.x - in.q.x) + kd1_ * (r.dq.x - xi * c);
    const T u2 = r.ddq.y + kp2_ * (r.q.y - in.q.y) + kd2_ * (r.dq.y - xi * s);
    T a = u1 * c + u2 * s;
    if (sigma * value(xi_state) <= xi_min_ && sigma * value(a) < 0.0) a = constant_like(a, 0.0);  // no wind-up
    ctx.set_state_dot(0, a);
    return {(u2 * c - u1 * s) / xi, xi};
  }

 private:
  double kp1_, kp2_, kd1_, kd2_, xi_min_;
};

}  // namespace ntrailer

NTRAILER_TRACKER(ntrailer::Dfl)
