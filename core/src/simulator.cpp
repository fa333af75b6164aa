#include "ntrailer/simulator.hpp"

#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/random.hpp"

namespace ntrailer {
namespace {

namespace odeint = boost::numeric::odeint;
using StateVector = std::vector<double>;

std::string at_time(double t) {
  std::ostringstream os;
  os.precision(6);
  os << " at t = " << t << " s";
  return os.str();
}

}  // namespace

RunSummary simulate(const ClosedLoop& loop, const LogSink& log) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Plant& plant = loop.plant;
  const SimulationOptions& o = loop.options;
  const int N = plant.trailers();
  if (static_cast<int>(loop.q0.size()) != N + 3) throw std::invalid_argument("simulate: q0 must have N+3 entries");
  if (loop.controller.trailers() != N) throw std::invalid_argument("simulate: controller and plant differ in N");

  RunSummary r;
  StateVector q = loop.q0, meas(N + 3);
  CascadeController::State cs = loop.controller.make_state();
  std::mt19937_64 rng(loop.noise.seed);
  const double sd_beta = std::sqrt(loop.noise.var_beta), sd_th = std::sqrt(loop.noise.var_theta),
               sd_x = std::sqrt(loop.noise.var_x), sd_y = std::sqrt(loop.noise.var_y);

  const double h = o.sample_period;
  const long steps = std::lround(o.horizon / h);
  const long log_every = std::max(1L, std::lround(o.log_period / h));
  const double tail_from = 0.75 * o.horizon;
  double last_above = -1.0;  // last sample time with ‖ē‖ ≥ 1e-2

  double u_omega = 0.0, u_v = 0.0;
  auto system = [&](const StateVector& x, StateVector& dx, double) { plant.derivative(x, u_omega, u_v, dx); };
  auto dopri = odeint::make_controlled(o.abs_tol, o.rel_tol, odeint::runge_kutta_dopri5<StateVector>());

  std::vector<double> beta_t(N);
  const std::vector<double>& L = plant.lengths();
  auto emit = [&](double t, const ReferenceSample<double>& ref, const Posture<double>& e) {
    if (!log) return;
    beta_t = feasible_configuration(loop.reference, L, t).beta;
    log(LogRecord{t, q, ref.q, beta_t, e, cs.omega_d[0], cs.v_d[0],
                  std::span<const double>(cs.beta_d.data() + 1, N)});
  };

  const int lie_order = loop.controller.lie_order();
  ReferenceSample<Jet> ref_jets;
  ReferenceCursor cursor;  // samples go forward: each integrates the reference from the previous one
  double t = 0.0, e_norm = 0.0;
  for (long k = 0;; ++k) {
    t = k * h;
    const ReferenceSample<double> ref = loop.reference.sample(t, cursor);
    const Posture<double> e{ref.q.theta - q[N], ref.q.x - q[N + 1], ref.q.y - q[N + 2]};  // (5)
    e_norm = std::sqrt(e.theta * e.theta + e.x * e.x + e.y * e.y);

    bool finite = std::isfinite(e_norm);
    for (double x : q) finite = finite && std::isfinite(x);
    if (!finite) {
      r.status = "non-finite state" + at_time(t);
      r.termination = Termination::NonFinite;
      r.detail.time = t;
      break;
    }
    for (int i = 0; i < N; ++i) r.max_abs_beta = std::max(r.max_abs_beta, std::abs(q[i]));
    if (t >= tail_from - 1e-12) r.e_norm_tail_max = std::max(r.e_norm_tail_max.value_or(0.0), e_norm);
    if (e_norm >= 1e-2) last_above = t;
    if (k > 0) r.e_norm_integral += h * e_norm;

    bool stop = false;
    for (int i = 0; i < N; ++i)
      if (std::abs(q[i]) > o.jackknife_limit) {
        std::ostringstream os;
        os << "jack-knife: |beta_" << i + 1 << "| = " << std::abs(q[i]) << " rad > limit " << o.jackknife_limit
           << at_time(t);
        r.status = os.str();
        r.termination = Termination::JackKnife;
        r.detail = {t, i + 1, std::nullopt, std::abs(q[i])};
        stop = true;
        break;
      }
    if (!stop && e_norm > o.divergence_limit) {
      std::ostringstream os;
      os << "diverged: |e| = " << e_norm << " > limit " << o.divergence_limit << at_time(t);
      r.status = os.str();
      r.termination = Termination::Divergence;
      r.detail = {t, std::nullopt, std::nullopt, e_norm};
      stop = true;
    }
    if (stop) break;

    // Measurement (Fig. 7 noise), then the controller sample.
    for (int i = 0; i < N + 3; ++i) meas[i] = q[i];
    if (loop.noise.enabled()) {
      for (int i = 0; i < N; ++i) meas[i] += sd_beta * standard_normal(rng);
      meas[N] += sd_th * standard_normal(rng);
      meas[N + 1] += sd_x * standard_normal(rng);
      meas[N + 2] += sd_y * standard_normal(rng);
    }
    try {
      if (lie_order) {
        ref_jets = loop.reference.sample_jet(t, lie_order);
        loop.controller.step(cs, t, meas, ref, &ref_jets);
      } else {
        loop.controller.step(cs, t, meas, ref);
      }
    } catch (const std::exception& ex) {
      r.status = std::string("plugin error: ") + ex.what() + at_time(t);
      r.termination = Termination::PluginError;
      r.detail.time = t;
      break;
    }
    u_omega = cs.omega_d[0];
    u_v = cs.v_d[0];
    if (!std::isfinite(u_omega) || !std::isfinite(u_v)) {
      r.status = "non-finite control input" + at_time(t);
      r.termination = Termination::NonFinite;
      r.detail.time = t;
      break;
    }
    r.max_abs_omega0 = std::max(r.max_abs_omega0, std::abs(u_omega));
    r.max_abs_v0 = std::max(r.max_abs_v0, std::abs(u_v));
    if (k % log_every == 0 || k == steps) emit(t, ref, e);
    if (k == steps) break;

    // Plant between samples, zero-order hold on u_0.
    if (o.integrator == Integrator::Rk4) {
      plant.rk4(q, u_omega, u_v, h / o.substeps, o.substeps);
    } else {
      odeint::integrate_adaptive(dopri, system, q, t, t + h, h / o.substeps);
    }
    ++r.steps;
  }

  r.t_end = t;
  r.e_norm_final = e_norm;
  r.beta_final.assign(q.begin(), q.begin() + N);
  if (std::isfinite(e_norm)) {
    const FeasibleConfiguration f = feasible_configuration(loop.reference, L, t);
    double s = 0.0;
    for (int i = 0; i < N; ++i) s += (f.beta[i] - q[i]) * (f.beta[i] - q[i]);
    r.e_beta_norm_final = std::sqrt(s);
  } else {
    r.e_beta_norm_final = std::numeric_limits<double>::quiet_NaN();
  }
  if (r.ok() && e_norm < 1e-2) r.settle_time_1e2 = last_above < 0 ? 0.0 : last_above + h;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace ntrailer
