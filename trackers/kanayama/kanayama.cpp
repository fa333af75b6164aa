// Kanayama tracker (Kanayama, Kimura, Miyazaki, Noguchi 1990), extended to backward motion.
//
// Error posture in the robot frame (their eq. for q_e = R(θ)^T (q_r − q)):
//   e_x =  cos θ (x_r − x) + sin θ (y_r − y)
//   e_y = −sin θ (x_r − x) + cos θ (y_r − y)
//   e_θ =  θ_r − θ
// with dynamics ė_x = ω e_y − v + v_r cos e_θ,  ė_y = −ω e_x + v_r sin e_θ,  ė_θ = ω_r − ω.
//
// Original law (v_r > 0):     v = v_r cos e_θ + k_x e_x,   ω = ω_r + v_r (k_y e_y + k_θ sin e_θ).
// Law used here (any sign):   v = v_r cos e_θ + k_x e_x,   ω = ω_r + k_y v_r e_y + k_θ |v_r| sin e_θ.
// Derivation: with V = (e_x² + e_y²)/2 + (1 − cos e_θ)/k_y,
//   V̇ = −k_x e_x² + v_r e_y sin e_θ − (sin e_θ / k_y)(k_y v_r e_y + k_θ |v_r| sin e_θ)
//     = −k_x e_x² − (k_θ/k_y) |v_r| sin² e_θ  ≤ 0          for both signs of v_r.
// (Kanayama's v_r k_θ sin e_θ gives +(k_θ/k_y)|v_r| sin² e_θ for v_r < 0: unstable backward.)
// Convergence of e_y follows (Barbalat / invariance) while v_r stays away from 0.
// Linearised on a line: ė_y = v_r e_θ, ė_θ = −k_y v_r e_y − k_θ |v_r| e_θ, i.e.
// s² + k_θ|v_r| s + k_y v_r² — natural frequency √k_y |v_r|, damping k_θ / (2√k_y)
// (Kanayama's critical damping k_y = k_θ²/4). The gains are per metre travelled, so the
// time constants scale with |v_r|.
#include <ntrailer/sdk.hpp>
#include <ntrailer/tracking_error.hpp>

#include <cmath>

namespace ntrailer {

class Kanayama final : public TrackerPlugin<Kanayama> {
 public:
  static constexpr const char* kName = "kanayama";
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kDescription =
      "Kanayama's stable tracking law (robot-frame error), with |v_r| on the heading term for backward motion";
  static constexpr const char* kCitation =
      "Y. Kanayama, Y. Kimura, F. Miyazaki, T. Noguchi, A stable tracking control method for an autonomous "
      "mobile robot, Proc. IEEE Int. Conf. on Robotics and Automation (ICRA), Cincinnati, 1990, pp. 384-389; "
      "heading term k_theta*|v_r|*sin(e_theta) instead of v_r*k_theta*sin(e_theta) so that the Lyapunov "
      "function V = (e_x^2+e_y^2)/2 + (1-cos e_theta)/k_y decreases for v_r < 0 too";
  static std::vector<ParameterSpec> parameters() {
    return {ParameterSpec::real("k_x", 1.0, "longitudinal gain k_x: v = v_r cos e_theta + k_x e_x", "1/s").positive(),
            ParameterSpec::real("k_y", 25.0,
                                "lateral gain k_y: omega = omega_r + k_y v_r e_y + ...; natural frequency "
                                "sqrt(k_y)|v_r| on a line",
                                "1/m^2")
                .positive(),
            ParameterSpec::real("k_theta", 10.0,
                                "heading gain k_theta: ... + k_theta |v_r| sin e_theta; critical damping at "
                                "k_theta = 2 sqrt(k_y)",
                                "1/m")
                .positive()};
  }
  // Design capability (ntrailer design): on a line the loop is s² + k_θ|v_r| s + k_y v_r² (header),
  // the outer law ω = −c_θ θ − c_y y with k_θ = c_θ/|v|, k_y = c_y/v; k_x (longitudinal) stays 1.
  static OuterLawRealisation realise_outer_law(const OuterLaw& law) {
    OuterLawRealisation r;
    r.model = "s^2 + k_theta|v| s + k_y v^2";
    const double k_theta = law.c_theta / std::abs(law.v), k_y = law.c_y / law.v;
    r.values = {{"k_theta", k_theta}, {"k_y", k_y}};
    r.fixed = {{"k_x", 1.0}};
    if (!(k_theta > 0) || !(k_y > 0)) r.why_not = "it needs k_theta > 0 and k_y > 0";
    return r;
  }
  static std::vector<Capability> capabilities() { return {outer_law_capability<Kanayama>()}; }

  explicit Kanayama(const ParameterValues& p) : kx_(p.real("k_x")), ky_(p.real("k_y")), kth_(p.real("k_theta")) {}

  template <class T>
  TrackerOutput<T> law(const TrackerInput<T>& in, TrackerContext<T>&) const {
    using std::abs;
    const auto& r = in.ref;
    const FrameError<T> e = frame_error(in, false);
    const auto [s_th, c_th] = sin_cos(e.theta);
    const T v = r.v * c_th + kx_ * e.x;
    const T omega = r.omega + ky_ * r.v * e.y + kth_ * abs(r.v) * s_th;
    return {omega, v};
  }

 private:
  double kx_, ky_, kth_;
};

}  // namespace ntrailer

NTRAILER_TRACKER(ntrailer::Kanayama)
