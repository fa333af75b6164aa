// Morin–Samson tracker: asymptotic tracking of a reference unicycle through the chained-form error
// (Springer Handbook of Robotics, ch. 34, §34.4.2 "Tracking of a reference vehicle with the same
// kinematics"). NOT the transverse-function tracker of the same authors: that one only stabilises
// practically (the error settles in a ball of the function's size ε), which a tracking error of
// 1e-6 rules out.
//
// Error of the robot relative to the reference, in the reference frame:
//   z_1 =  cos θ_r (x − x_r) + sin θ_r (y − y_r)
//   z_2 = −sin θ_r (x − x_r) + cos θ_r (y − y_r)
//   θ̃  = θ − θ_r (wrapped to (−π, π]),   z_3 = tan θ̃
// Dynamics with u_1 = v cos θ̃ − v_r and u_2 = (ω − ω_r)/cos² θ̃ (the chained-like form):
//   ż_1 = ω_r z_2 + u_1,   ż_2 = −ω_r z_1 + (v_r + u_1) z_3,   ż_3 = u_2.
// Feedback (any sign of v_r):
//   u_1 = −k_1 |v_r| (z_1 + z_2 z_3),    u_2 = −k_2 v_r z_2 − k_3 |v_r| z_3
// so that V = (z_1² + z_2²)/2 + z_3²/(2 k_2) has
//   V̇ = u_1 (z_1 + z_2 z_3) + v_r z_2 z_3 + z_3 u_2 / k_2 = −k_1|v_r|(z_1 + z_2 z_3)² − (k_3/k_2)|v_r| z_3² ≤ 0,
// and the invariance argument (v_r bounded away from 0) gives z → 0. The inputs are
//   v = (v_r + u_1)/cos θ̃,    ω = ω_r + u_2 cos² θ̃.
// Domain: |θ̃| < π/2 (tan θ̃); θ̃ = π is a second equilibrium (position tracked with the heading
// reversed), as for every law in the chained-form coordinates. Near |θ̃| = π/2 the divisor cos θ̃ is
// held at ±cos_min (declared) so that the law stays finite.
// Linearised on a line: s² + k_3|v_r| s + k_2 v_r² for (z_2, θ̃), rate k_1|v_r| for z_1: the gains are
// per metre travelled.
#include <ntrailer/sdk.hpp>
#include <ntrailer/tracking_error.hpp>

#include <cmath>

namespace ntrailer {

class MorinSamson final : public TrackerPlugin<MorinSamson> {
 public:
  static constexpr const char* kName = "morin_samson";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kDescription =
      "Morin-Samson asymptotic tracker on the chained-form error (z1, z2, tan theta~); not the transverse-function "
      "practical tracker";
  static constexpr const char* kCitation =
      "P. Morin, C. Samson, Motion control of wheeled mobile robots, in B. Siciliano, O. Khatib (eds.), Springer "
      "Handbook of Robotics, Springer, 2008, ch. 34, sec. 34.4.2 (tracking of a reference vehicle with the same "
      "kinematics, chained-form error z = (x1~, x2~, tan theta~)); feedback u1 = -k1|v_r|(z1 + z2 z3), "
      "u2 = -k2 v_r z2 - k3 |v_r| z3 with Lyapunov function (z1^2+z2^2)/2 + z3^2/(2 k2), derived in the source; "
      "the transverse-function approach of the same chapter is not implemented";
  static std::vector<ParameterSpec> parameters() {
    return {ParameterSpec::real("k_1", 5.0, "longitudinal gain: u1 = -k_1 |v_r| (z1 + z2 z3)", "1/m").positive(),
            ParameterSpec::real("k_2", 25.0, "lateral gain: u2 = -k_2 v_r z2 - ...; natural frequency sqrt(k_2)|v_r|",
                                "1/m^2")
                .positive(),
            ParameterSpec::real("k_3", 10.0, "heading gain: u2 = ... - k_3 |v_r| tan(theta~); damping k_3/(2 sqrt(k_2))",
                                "1/m")
                .positive(),
            ParameterSpec::real("cos_min", 0.1,
                                "smallest |cos theta~| used as divisor (the law is defined for |theta~| < pi/2)")
                .positive()
                .at_most(1.0)};
  }
  explicit MorinSamson(const ParameterValues& p)
      : k1_(p.real("k_1")), k2_(p.real("k_2")), k3_(p.real("k_3")), cos_min_(p.real("cos_min")) {}

  template <class T>
  TrackerOutput<T> law(const TrackerInput<T>& in, TrackerContext<T>&) const {
    using std::abs;
    const auto& r = in.ref;
    const auto [sr, cr] = sin_cos(r.q.theta);
    const T dx = in.q.x - r.q.x, dy = in.q.y - r.q.y;
    const T z1 = cr * dx + sr * dy;
    const T z2 = -sr * dx + cr * dy;
    const T th = wrapped_angle(in.q.theta - r.q.theta);
    auto [st, ct] = sin_cos(th);
    if (std::abs(value(ct)) < cos_min_) ct = constant_like(ct, value(ct) < 0.0 ? -cos_min_ : cos_min_);
    const T z3 = st / ct;
    const T speed = abs(r.v);
    const T u1 = -k1_ * speed * (z1 + z2 * z3);
    const T u2 = -k2_ * r.v * z2 - k3_ * speed * z3;
    return {r.omega + u2 * ct * ct, (r.v + u1) / ct};
  }

 private:
  double k1_, k2_, k3_, cos_min_;
};

}  // namespace ntrailer

NTRAILER_TRACKER(ntrailer::MorinSamson)
