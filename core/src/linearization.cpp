#include "ntrailer/linearization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ntrailer/feasible_reference.hpp"

namespace ntrailer {
namespace {

/// The loop's state at a sample: plant configuration and controller state.
struct Snapshot {
  std::vector<double> q;
  CascadeController::State cs;
};

class SampledMap {
 public:
  SampledMap(const Plant& plant, const CascadeController& c, const UnicycleReference& ref, std::vector<double> beta_t,
             const SimulationOptions& o)
      : plant_(plant), c_(c), ref_(ref), beta_t_(std::move(beta_t)), o_(o), N_(plant.trailers()) {}

  /// One controller sample at t, then the plant over [t, t + h] with zero-order hold.
  void advance(Snapshot& s, double t) const {
    const ReferenceSample<double> r = ref_.sample(t);
    if (c_.lie_order()) {
      const ReferenceSample<Jet> rj = ref_.sample_jet(t, c_.lie_order());
      c_.step(s.cs, t, s.q, r, &rj);
    } else {
      c_.step(s.cs, t, s.q, r);
    }
    plant_.rk4(s.q, s.cs.omega_d[0], s.cs.v_d[0], o_.sample_period / o_.substeps, o_.substeps);
  }

  /// Deviations from the steady motion at t: β − β_t, θ − θ_t, (x, y) − (x_t, y_t) in the reference
  /// frame, then the controller's continuous states as they are.
  Eigen::VectorXd deviation(const Snapshot& s, double t) const {
    const Posture<double> p = ref_.posture(t);
    Eigen::VectorXd X(size(s));
    for (int i = 0; i < N_; ++i) X[i] = s.q[i] - beta_t_[i];
    const double c = std::cos(p.theta), sn = std::sin(p.theta), dx = s.q[N_ + 1] - p.x, dy = s.q[N_ + 2] - p.y;
    X[N_] = s.q[N_] - p.theta;
    X[N_ + 1] = c * dx + sn * dy;
    X[N_ + 2] = -sn * dx + c * dy;
    int k = N_ + 3;
    for (double v : s.cs.tracker_x) X[k++] = v;
    for (double v : s.cs.tracker_xdot) X[k++] = v;
    for (double v : s.cs.estimator_state) X[k++] = v;
    return X;
  }

  /// Adds δ to coordinate j of `deviation`.
  void perturb(Snapshot& s, double t, int j, double d) const {
    if (j < N_ + 1) {
      s.q[j] += d;
      return;
    }
    if (j < N_ + 3) {
      const double th = ref_.posture(t).theta, c = std::cos(th), sn = std::sin(th);
      const double ex = j == N_ + 1 ? d : 0.0, ey = j == N_ + 2 ? d : 0.0;
      s.q[N_ + 1] += c * ex - sn * ey;
      s.q[N_ + 2] += sn * ex + c * ey;
      return;
    }
    int k = j - (N_ + 3);
    for (auto* v : {&s.cs.tracker_x, &s.cs.tracker_xdot, &s.cs.estimator_state}) {
      if (k < static_cast<int>(v->size())) {
        (*v)[k] += d;
        return;
      }
      k -= static_cast<int>(v->size());
    }
  }

  int size(const Snapshot& s) const {
    return N_ + 3 + static_cast<int>(s.cs.tracker_x.size() + s.cs.tracker_xdot.size() + s.cs.estimator_state.size());
  }

 private:
  const Plant& plant_;
  const CascadeController& c_;
  const UnicycleReference& ref_;
  std::vector<double> beta_t_;
  const SimulationOptions& o_;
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
  const double h = options.sample_period;
  constexpr int kWarmup = 3;  // samples on the steady motion before linearising (estimators started)
  const UnicycleReference ref(Profile{omega_t}, Profile{v_t}, Posture<double>{0.0, 0.0, 0.0}, (kWarmup + 2) * h);
  const std::vector<double> beta_t = feasible_configuration(ref, plant.lengths(), 0.0).beta;
  const SampledMap map(plant, controller, ref, beta_t, options);

  Snapshot base{beta_t, controller.make_state()};
  base.q.insert(base.q.end(), {0.0, 0.0, 0.0});
  for (int k = 0; k < kWarmup; ++k) map.advance(base, k * h);
  const double t = kWarmup * h;

  const int n = map.size(base);
  SampledLinearization L;
  L.omega_t = omega_t;
  L.v_t = v_t;
  auto jacobian = [&](double delta) {  // central differences of the real one-sample map
    Eigen::MatrixXd A(n, n);
    for (int j = 0; j < n; ++j) {
      Snapshot plus = base, minus = base;
      map.perturb(plus, t, j, delta);
      map.perturb(minus, t, j, -delta);
      map.advance(plus, t);
      map.advance(minus, t);
      A.col(j) = (map.deviation(plus, t + h) - map.deviation(minus, t + h)) / (2 * delta);
    }
    return A;
  };
  L.A = jacobian(1e-6);
  L.inconsistency = (L.A - jacobian(1e-7)).cwiseAbs().maxCoeff() / std::max(1.0, L.A.cwiseAbs().maxCoeff());
  for (int i = 1; i <= N; ++i) L.coordinates.push_back("beta_" + std::to_string(i));
  for (const char* s : {"theta", "x_r", "y_r"}) L.coordinates.push_back(s);
  for (std::size_t i = 0; i < base.cs.tracker_x.size(); ++i) L.coordinates.push_back("tracker_x_" + std::to_string(i));
  for (std::size_t i = 0; i < base.cs.tracker_xdot.size(); ++i)
    L.coordinates.push_back("tracker_xdot_" + std::to_string(i));
  for (std::size_t i = 0; i < base.cs.estimator_state.size(); ++i)
    L.coordinates.push_back("estimator_" + std::to_string(i));

  Eigen::EigenSolver<Eigen::MatrixXd> es(L.A, false);
  L.eigenvalues = es.eigenvalues();
  std::sort(L.eigenvalues.data(), L.eigenvalues.data() + n,
            [](const std::complex<double>& a, const std::complex<double>& b) { return std::abs(a) > std::abs(b); });
  L.spectral_radius = n ? std::abs(L.eigenvalues[0]) : 0.0;
  L.rate = std::log(L.spectral_radius) / h;
  return L;
}

}  // namespace ntrailer
