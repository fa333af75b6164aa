#include "ntrailer/linearization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/sampled_loop.hpp"
#include "ntrailer/unicycle_reference.hpp"

namespace ntrailer {
namespace {

/// The one-sample map of the sampled loop in the coordinates of the deviation from steady motion.
class SampledMap {
 public:
  SampledMap(const SampledLoop& loop, const Reference& ref, std::vector<double> beta_t, int trailers)
      : loop_(loop), ref_(ref), beta_t_(std::move(beta_t)), N_(trailers) {}

  /// Deviations from the steady motion at t: β − β_t, θ − θ_t, (x, y) − (x_t, y_t) in the
  /// reference frame, then the controller's discrete state as it is.
  Eigen::VectorXd deviation(const LoopState& s, double t) const {
    const Posture<double> p = ref_.posture(t);
    const std::span<const double> q = s.continuous(), xd = s.discrete();
    Eigen::VectorXd X(size(s));
    for (int i = 0; i < N_; ++i) X[i] = q[i] - beta_t_[i];
    const double c = std::cos(p.theta), sn = std::sin(p.theta), dx = q[N_ + 1] - p.x, dy = q[N_ + 2] - p.y;
    X[N_] = q[N_] - p.theta;
    X[N_ + 1] = c * dx + sn * dy;
    X[N_ + 2] = -sn * dx + c * dy;
    for (std::size_t i = 0; i < xd.size(); ++i) X[N_ + 3 + i] = xd[i];
    return X;
  }

  /// Adds δ to coordinate j of `deviation`.
  void perturb(LoopState& s, int j, double d) const {
    const std::span<double> q = s.continuous();
    if (j < N_ + 1) {
      q[j] += d;
      return;
    }
    if (j < N_ + 3) {
      const double th = ref_.posture(s.t()).theta, c = std::cos(th), sn = std::sin(th);
      const double ex = j == N_ + 1 ? d : 0.0, ey = j == N_ + 2 ? d : 0.0;
      q[N_ + 1] += c * ex - sn * ey;
      q[N_ + 2] += sn * ex + c * ey;
      return;
    }
    s.discrete()[j - (N_ + 3)] += d;
  }

  int size(const LoopState& s) const { return N_ + 3 + static_cast<int>(s.discrete().size()); }
  /// The names of the deviation's coordinates: beta_i, theta, x_r, y_r, then <part>_<i>.
  std::vector<std::string> coordinates(const LoopState& s) const {
    std::vector<std::string> c;
    for (int i = 1; i <= N_; ++i) c.push_back("beta_" + std::to_string(i));
    for (const char* n : {"theta", "x_r", "y_r"}) c.push_back(n);
    for (const StatePart& p : s.discrete_layout())
      for (std::size_t i = 0; i < p.size; ++i) c.push_back(p.name + "_" + std::to_string(i));
    return c;
  }
  void advance(LoopState& s) const { loop_.advance(s); }

 private:
  const SampledLoop& loop_;
  const Reference& ref_;
  std::vector<double> beta_t_;
  int N_;
};

}  // namespace

SampledLinearization linearize_sampled(const Plant& plant, const CascadeController& controller, double omega_t,
                                       double v_t, const SimulationOptions& options) {
  const int N = plant.trailers();
  if (controller.trailers() != N) throw std::invalid_argument("linearize: controller and plant differ in N");
  for (int i = 1; i <= N; ++i) {
    if (plant.hitch_offset(i) != 0.0)
      throw std::invalid_argument("linearize: the plant has hitch offsets; the steady motion is not the flatness one");
    if (controller.model().modules[i - 1].L != plant.lengths()[i - 1])
      throw std::invalid_argument("linearize: the controller's lengths differ from the plant's; the steady motion "
                                  "is not the flatness one");
  }
  if (v_t == 0.0) throw std::invalid_argument("linearize: v_t = 0 has no steady motion to track");
  if (options.sample_period != controller.sample_period())
    throw std::invalid_argument("linearize: the options' sample period is not the controller's");
  const double h = controller.sample_period();
  constexpr int kWarmup = 3;  // samples on the steady motion before linearising (estimators started)
  const UnicycleReference ref(Profile{omega_t}, Profile{v_t}, Posture<double>{0.0, 0.0, 0.0}, (kWarmup + 2) * h);
  const std::vector<double> beta_t = feasible_configuration(ref, plant.lengths(), 0.0).beta;
  const NTrailerDynamics dynamics(plant);
  // The map by RK4 with the configured substeps, every sample of the reference afresh.
  const SampledLoop loop(dynamics, ref, controller, LoopOptions{Integrator::Rk4, options.substeps, 0.0, 0.0, false, {}, {}});
  const SampledMap map(loop, ref, beta_t, N);

  std::vector<double> q0 = beta_t;
  q0.insert(q0.end(), {0.0, 0.0, 0.0});
  LoopState base = loop.make_state(std::move(q0));
  for (int k = 0; k < kWarmup; ++k) map.advance(base);
  const double t = base.t();

  const int n = map.size(base);
  SampledLinearization L;
  L.omega_t = omega_t;
  L.v_t = v_t;
  auto jacobian = [&](double delta) {  // central differences of the real one-sample map
    Eigen::MatrixXd A(n, n);
    for (int j = 0; j < n; ++j) {
      LoopState plus = base, minus = base;
      map.perturb(plus, j, delta);
      map.perturb(minus, j, -delta);
      map.advance(plus);
      map.advance(minus);
      A.col(j) = (map.deviation(plus, t + h) - map.deviation(minus, t + h)) / (2 * delta);
    }
    return A;
  };
  L.A = jacobian(1e-6);
  L.inconsistency = (L.A - jacobian(1e-7)).cwiseAbs().maxCoeff() / std::max(1.0, L.A.cwiseAbs().maxCoeff());
  L.coordinates = map.coordinates(base);

  Eigen::EigenSolver<Eigen::MatrixXd> es(L.A, false);
  L.eigenvalues = es.eigenvalues();
  std::sort(L.eigenvalues.data(), L.eigenvalues.data() + n,
            [](const std::complex<double>& a, const std::complex<double>& b) { return std::abs(a) > std::abs(b); });
  L.spectral_radius = n ? std::abs(L.eigenvalues[0]) : 0.0;
  L.rate = std::log(L.spectral_radius) / h;
  return L;
}

}  // namespace ntrailer
