#include "ntrailer/cascade_controller.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <typeinfo>

#include "ntrailer/error.hpp"
#include "ntrailer/path_clock.hpp"

namespace ntrailer {

Tracker::~Tracker() = default;
BetaDotEstimator::~BetaDotEstimator() = default;
void BetaDotEstimator::reset(std::span<double> state, double, double) const {
  for (double& x : state) x = 0.0;
}

/// Everything one run of the cascade keeps. discrete() = [x_c, ẋ_c, estimator states].
class CascadeController::State final : public ControllerState {
 public:
  State(std::size_t nx, std::size_t ne, std::size_t memories, int N)
      : ControllerState(2 * nx + ne),
        nx_(nx),
        tracker_memory(memories),
        chain_memory(N),
        omega_d(N + 1),
        v_d(N + 1),
        beta_d(N + 1),
        beta_dot_d(N + 1),
        jet_x(nx),
        jet_xdot(nx),
        jet_xm(nx) {}
  std::unique_ptr<ControllerState> clone() const override { return std::make_unique<State>(*this); }

  std::span<double> tracker_x() { return {discrete_.data(), nx_}; }
  std::span<double> tracker_xdot() { return {discrete_.data() + nx_, nx_}; }
  std::span<double> estimator(int begin, int end) { return {discrete_.data() + 2 * nx_ + begin, std::size_t(end - begin)}; }

  std::size_t nx_;
  long samples = 0;  // k: samples taken since reset (or since the gear changed)
  double sigma = 0.0;   // σ of the last sample (0: none yet)
  double lambda = 0.0;  // λ of the last sample on the path clock
  std::vector<Atan2cMemory> tracker_memory;
  std::vector<Atan2cMemory> chain_memory;  // one Atan2c per SCM_i
  // Outputs of the last sample (index i = segment i): ω_di, v_di for i = 0..N, β_di, β̇_di for i = 1..N.
  std::vector<double> omega_d, v_d, beta_d, beta_dot_d;
  // Workspace of the Lie derivative (jets along the desired flow), used only when an estimator asks.
  std::vector<Jet> jet_x, jet_xdot, jet_xm;
};

CascadeController::State& CascadeController::state_of(ControllerState& s) {
  // State is final: its typeid is the whole check, cheaper than a dynamic_cast at every step.
  if (typeid(s) != typeid(State)) throw std::invalid_argument("CascadeController: a state made by another controller");
  return static_cast<State&>(s);
}
const CascadeController::State& CascadeController::state_of(const ControllerState& s) {
  return state_of(const_cast<ControllerState&>(s));
}

CascadeController::~CascadeController() = default;

CascadeController::CascadeController(ControllerModel model, std::shared_ptr<const Tracker> tracker,
                                     std::vector<std::shared_ptr<const BetaDotEstimator>> estimators)
    : model_(std::move(model)), tracker_(std::move(tracker)), estimators_(std::move(estimators)) {
  if (!tracker_) throw ControllerError(0, "controller: no tracker");
  if (estimators_.size() != model_.modules.size())
    throw ControllerError(0, "controller: one β̇ estimator per SCM module required");
  if (!(model_.sample_period > 0.0)) throw ControllerError(0, "controller: the sample period must be > 0");
  if (model_.tracker_name.empty()) model_.tracker_name = "tracker";
  model_.estimator_names.resize(model_.modules.size());
  int off = 0;
  for (std::size_t i = 0; i < estimators_.size(); ++i) {
    if (!estimators_[i]) throw ControllerError(int(i) + 1, "controller: null estimator");
    if (model_.estimator_names[i].empty()) model_.estimator_names[i] = "estimator";
    estimator_offset_.push_back(off);
    off += estimators_[i]->state_size();
  }
  estimator_offset_.push_back(off);
  const int N = trailers();
  for (int j = N; j >= 1; --j)
    if (estimators_[j - 1]->needs_lie_derivative()) lie_lowest_ = j;
  if (lie_lowest_) {
    if (!tracker_->supports_jets())
      throw ControllerError(lie_lowest_, "the exact beta_dot of module " + std::to_string(lie_lowest_) +
                                             " needs a tracker that can be evaluated on jets; this tracker cannot");
    lie_order_ = N - lie_lowest_ + 1;
    if (lie_order_ + 2 > Jet::kMaxOrder)  // the reference needs two orders more (q̈_t)
      throw ControllerError(lie_lowest_, "the exact beta_dot of module " + std::to_string(lie_lowest_) +
                                             " needs Taylor order " + std::to_string(lie_order_) + " > " +
                                             std::to_string(Jet::kMaxOrder - 2));
  }
  const std::size_t nx = tracker_->state_size();
  layout_ = {{"tracker_x", 0, nx}, {"tracker_xdot", nx, nx}, {"estimator", 2 * nx, std::size_t(off)}};
  signal_names_ = {"omega_d_N", "v_d_N"};
  for (int i = 1; i <= N; ++i) signal_names_.push_back("beta_dot_d_" + std::to_string(i));
  signal_offset_.push_back(static_cast<int>(signal_names_.size()));
  for (const std::string& n : tracker_->signal_names()) signal_names_.push_back("tracker." + n);
  for (int i = 1; i <= N; ++i) {
    signal_offset_.push_back(static_cast<int>(signal_names_.size()));
    for (const std::string& n : estimators_[i - 1]->signal_names())
      signal_names_.push_back("estimator" + std::to_string(i) + "." + n);
  }
  signal_offset_.push_back(static_cast<int>(signal_names_.size()));
  path_clock_ = model_.path_speed > 0.0;
}

const std::string& CascadeController::estimator_name(int module) const { return model_.estimator_names[module - 1]; }

std::unique_ptr<ControllerState> CascadeController::make_state() const {
  return std::make_unique<State>(tracker_->state_size(), estimator_offset_.back(), tracker_->memory_size(),
                                 trailers());
}

void CascadeController::reset(ControllerState& s) const { state_of(s) = static_cast<const State&>(*make_state()); }

std::span<const double> CascadeController::beta_desired(const ControllerState& s) const {
  return std::span<const double>(state_of(s).beta_d).subspan(1);
}

std::span<const Atan2cMemory> CascadeController::tracker_memory(const ControllerState& s) const {
  return state_of(s).tracker_memory;
}

// The desired flow of the last trailer: θ̇_N = ω_dN, ẋ_N = v_dN cos θ_N, ẏ_N = v_dN sin θ_N (and
// ẋ_c for tracker states), expanded in s = τ − t by the Taylor method: with q̄ known to order m,
// the tracker on jets of order m gives q̄'s coefficient m+1. Order 0 is the sample's own tracker
// output `phi0`. The reference jets enter untruncated: a coefficient k of any result depends only on
// coefficients ≤ k, and the state's jets of order m bound every output to order m.
// Returns (ω_dN, v_dN) to lie_order_.
CascadeController::TrackerFlow CascadeController::tracker_flow(State& s, double t, std::span<const double> q,
                                                               const ReferenceSample<Jet>& rj,
                                                               const TrackerOutput<double>& phi0,
                                                               double sigma) const {
  const int N = trailers(), K = lie_order_, nx = tracker_->state_size();
  const std::span<double> xc = s.tracker_x(), xcdot = s.tracker_xdot();
  Jet th(q[N], K), x(q[N + 1], K), y(q[N + 2], K);
  for (int i = 0; i < nx; ++i) s.jet_x[i] = Jet(xc[i], K);
  auto advance = [&](int m, double omega_m, const Jet& dx, const Jet& dy) {  // coefficients m + 1
    th[m + 1] = omega_m / (m + 1);
    x[m + 1] = dx[m] / (m + 1);
    y[m + 1] = dy[m] / (m + 1);
    for (int i = 0; i < nx; ++i) s.jet_x[i][m + 1] = s.jet_xdot[i][m] / (m + 1);
  };
  {
    const double c = std::cos(q[N]), sn = std::sin(q[N]);
    for (int i = 0; i < nx; ++i) s.jet_xdot[i] = Jet(xcdot[i], 0);
    advance(0, phi0.omega, Jet(phi0.v * c, 0), Jet(phi0.v * sn, 0));
  }
  TrackerFlow out;
  TrackerInput<Jet> in{rj, {}, {}, sigma};
  for (int m = 1; m <= K; ++m) {
    in.q = {th.truncated(m), x.truncated(m), y.truncated(m)};
    in.t = Jet::variable(t, m);
    for (int i = 0; i < nx; ++i) s.jet_xm[i] = s.jet_x[i].truncated(m);
    TrackerContext<Jet> ctx(s.jet_xm, s.jet_xdot, s.tracker_memory, false);
    const TrackerOutput<Jet> phi = call_plugin(model_.tracker_name, 0, [&] { return tracker_->evaluate(in, ctx); });
    if (m == K) {
      out.omega = phi.omega.truncated(K);
      out.v = phi.v.truncated(K);
      break;
    }
    Jet sn, cs;
    sincos(th.truncated(m), sn, cs);
    advance(m, phi.omega[m], phi.v * cs, phi.v * sn);
  }
  return out;
}

ControlOutput CascadeController::step(ControllerState& base, const ControllerInput& in) const {
  State& s = state_of(base);
  const double sigma = in.sigma != 0.0 ? in.sigma : model_.sigma;
  if (s.sigma != 0.0 && sigma != s.sigma) reset(s);  // a gear change: re-seeded as before a first sample
  s.sigma = sigma;
  if (path_clock_) {
    path_step(s, in, sigma);
  } else {
    // h_k = t_k − t_{k−1} on the controller's own clock t_k = k h (as doubles: the held states stay
    // on the sample times to round-off); 0 on the first sample.
    const double h =
        s.samples == 0 ? 0.0 : double(s.samples) * model_.sample_period - double(s.samples - 1) * model_.sample_period;
    cascade(s, in, in.ref, sigma, h);
    ++s.samples;
  }
  publish(s, in);
  return {s.omega_d[0], s.v_d[0]};
}

void CascadeController::path_step(State& s, const ControllerInput& in, double sigma) const {
  const int N = trailers();
  const double lambda = path_clock_rate(in.ref, model_.path_speed);
  if (lambda <= kHaltRatio) {  // at rest: hold the vehicle, the controller's state untouched
    s.lambda = 0.0;
    std::fill(s.omega_d.begin(), s.omega_d.end(), 0.0);
    std::fill(s.v_d.begin(), s.v_d.end(), 0.0);
    std::fill(s.beta_dot_d.begin(), s.beta_dot_d.end(), 0.0);
    return;
  }
  // τ' advanced by ∫ λ dτ over [t_{k−1}, t_k] (trapezoid); 0 on a first sample.
  const double h = s.samples == 0 ? 0.0 : 0.5 * (s.lambda + lambda) * model_.sample_period;
  s.lambda = lambda;
  // (The exact β̇'s jets, if any, come on the path clock already: jets_on_path_clock().)
  if (lambda == 1.0) cascade(s, in, in.ref, sigma, h);  // cruising: the reference's own sample
  else cascade(s, in, on_path_clock(in.ref, lambda, model_.path_speed), sigma, h);
  ++s.samples;
  for (int i = 0; i <= N; ++i) {  // back to the real clock: u = λ u'
    s.omega_d[i] *= lambda;
    s.v_d[i] *= lambda;
    s.beta_dot_d[i] *= lambda;
  }
}

void CascadeController::publish(const State& s, const ControllerInput& in) const {
  if (in.signals.empty()) return;
  const int N = trailers();
  in.signals[0] = s.omega_d[N];
  in.signals[1] = s.v_d[N];
  for (int i = 1; i <= N; ++i) in.signals[1 + i] = s.beta_dot_d[i];
}

void CascadeController::cascade(State& s, const ControllerInput& in, const ReferenceSample<double>& ref, double sigma,
                                double h) const {
  const int N = trailers();
  const std::span<const double> q = in.q;
  const double t = in.t;
  TrackerInput<double> tin{ref, {q[N], q[N + 1], q[N + 2]}, t, sigma};
  const bool first = s.samples == 0;
  const std::span<double> xc = s.tracker_x(), xcdot = s.tracker_xdot();
  if (first) {
    call_plugin(model_.tracker_name, 0, [&] { tracker_->initial_state(tin, xc); });
  } else {
    for (std::size_t i = 0; i < xc.size(); ++i) xc[i] += h * xcdot[i];  // ZOH of ẋ_c
  }
  // An unwritten derivative stays NaN (and ends the run) instead of silently keeping the last one.
  std::fill(xcdot.begin(), xcdot.end(), std::numeric_limits<double>::quiet_NaN());
  const std::span<double> tsig =
      in.signals.empty() ? std::span<double>() : in.signals.subspan(signal_offset_[0], signal_offset_[1] - signal_offset_[0]);
  TrackerContext<double> ctx(xc, xcdot, s.tracker_memory, true, tsig);
  const TrackerOutput<double> phi = call_plugin(model_.tracker_name, 0, [&] { return tracker_->evaluate(tin, ctx); });  // (12)–(13)
  s.omega_d[N] = phi.omega;
  s.v_d[N] = phi.v;
  // Along the desired flow (when an estimator asks for the exact β̇_d): ω_di, v_di as jets.
  TrackerFlow flow;
  if (lie_order_) {
    if (!in.ref_jets || in.ref_jets->q.x.order() < lie_order_)
      throw std::invalid_argument("controller: the exact beta_dot needs reference jets of order " +
                                  std::to_string(lie_order_));
    flow = tracker_flow(s, t, q, *in.ref_jets, phi, sigma);
  }
  chain(s, in, lie_order_ ? &flow : nullptr, first, h, sigma);
}

void CascadeController::chain(State& s, const ControllerInput& in, TrackerFlow* flow, bool first, double h,
                              double sigma) const {
  const int N = trailers();
  const double t = in.t;
  for (int i = N; i >= 1; --i) {  // SCM_N … SCM_1
    const ScmParameters& p = model_.modules[i - 1];
    const double beta = in.q[i - 1];
    const ScmDesired<double> d =
        scm_desired(p, sigma, model_.folding_avoidance, s.omega_d[i], s.v_d[i], beta, s.chain_memory[i - 1]);
    const BetaDotEstimator& est = *estimators_[i - 1];
    const std::span<double> es = s.estimator(estimator_offset_[i - 1], estimator_offset_[i]);
    const bool jets = flow && i >= lie_lowest_;
    Jet beta_d_j;
    EstimatorInput ein{d.beta_d, t, h};
    if (!in.signals.empty()) ein.signals = in.signals.subspan(signal_offset_[i], signal_offset_[i + 1] - signal_offset_[i]);
    if (jets) {
      // β_di does not depend on β_i (the common factor of (8) cancels), so β_i enters as a constant.
      beta_d_j = scm_desired(p, sigma, model_.folding_avoidance, flow->omega, flow->v, beta, s.chain_memory[i - 1]).beta_d;
      ein.lie_derivative = beta_d_j[1];
    }
    if (first) call_plugin(estimator_name(i), i, [&] { est.reset(es, d.beta_d, t); });
    const EstimatorOutput out = call_plugin(estimator_name(i), i, [&] { return est.estimate(es, ein); });
    const double beta_dot = out.value;
    if (jets && i > lie_lowest_) {
      // Joint i along the desired flow: ė_di = −k_i e_di + (β̇_di − ε_i), ε_i the feed-forward used
      // (the jet itself for an exact estimate, the held estimate otherwise: saturated or filtered);
      // then (23) and (11) on jets.
      const Jet dbeta_d = beta_d_j.differentiated();
      const int n = beta_d_j.order();
      Jet eps = out.exact ? dbeta_d : Jet(beta_dot, n - 1);
      const Jet g = dbeta_d - eps;
      Jet e(d.beta_d - beta, n);
      for (int m = 0; m < n; ++m) e[m + 1] = (-p.k * e[m] + g[m]) / (m + 1);
      const Jet beta_j = beta_d_j - e;
      const Jet v_prev = scm_v_prev(p, sigma, model_.folding_avoidance, flow->omega, flow->v, beta_j);
      flow->omega = p.k * e.truncated(n - 1) + eps + flow->omega.truncated(n - 1);  // (11)
      flow->v = v_prev.truncated(n - 1);
    }
    s.beta_d[i] = d.beta_d;
    s.beta_dot_d[i] = beta_dot;
    s.v_d[i - 1] = d.v_prev;
    s.omega_d[i - 1] = scm_omega_prev(p, d.beta_d, beta, beta_dot, s.omega_d[i]);  // (11)
  }
}

}  // namespace ntrailer
