#include "ntrailer/cascade_controller.hpp"

#include <stdexcept>

namespace ntrailer {

Tracker::~Tracker() = default;
BetaDotEstimator::~BetaDotEstimator() = default;
void BetaDotEstimator::reset(std::span<double> state, double, double) const {
  for (double& x : state) x = 0.0;
}

CascadeController::CascadeController(ControllerModel model, std::shared_ptr<const Tracker> tracker,
                                     std::vector<std::shared_ptr<const BetaDotEstimator>> estimators)
    : model_(std::move(model)), tracker_(std::move(tracker)), estimators_(std::move(estimators)) {
  if (model_.modules.empty()) throw std::invalid_argument("controller: N >= 1 modules required");
  if (!tracker_) throw std::invalid_argument("controller: no tracker");
  if (estimators_.size() != model_.modules.size())
    throw std::invalid_argument("controller: one β̇ estimator per SCM module required");
  int off = 0;
  for (const auto& e : estimators_) {
    if (!e) throw std::invalid_argument("controller: null estimator");
    estimator_offset_.push_back(off);
    off += e->state_size();
  }
  estimator_offset_.push_back(off);
  const int N = trailers();
  for (int j = N; j >= 1; --j)
    if (estimators_[j - 1]->needs_lie_derivative()) lie_lowest_ = j;
  if (lie_lowest_) {
    if (!tracker_->supports_jets())
      throw std::invalid_argument("controller.estimators." + std::to_string(lie_lowest_ - 1) +
                                  ": the exact beta_dot of module " + std::to_string(lie_lowest_) +
                                  " needs a tracker that can be evaluated on jets; this tracker cannot");
    lie_order_ = N - lie_lowest_ + 1;
    if (lie_order_ + 2 > Jet::kMaxOrder)  // the reference needs two orders more (q̈_t)
      throw std::invalid_argument("controller.estimators." + std::to_string(lie_lowest_ - 1) +
                                  ": the exact beta_dot of module " + std::to_string(lie_lowest_) +
                                  " needs Taylor order " + std::to_string(lie_order_) + " > " +
                                  std::to_string(Jet::kMaxOrder - 2));
  }
}

CascadeController::State CascadeController::make_state() const {
  State s;
  const int N = trailers();
  s.tracker_x.resize(tracker_->state_size());
  s.tracker_xdot.resize(tracker_->state_size());
  s.tracker_memory.resize(tracker_->memory_size());
  s.chain_memory.resize(N);
  s.estimator_state.resize(estimator_offset_.back());
  s.omega_d.resize(N + 1);
  s.v_d.resize(N + 1);
  s.beta_d.resize(N + 1);
  s.beta_dot_d.resize(N + 1);
  s.jet_x.resize(tracker_->state_size());
  s.jet_xdot.resize(tracker_->state_size());
  s.jet_xm.resize(tracker_->state_size());
  return s;
}

// The desired flow of the last trailer: θ̇_N = ω_dN, ẋ_N = v_dN cos θ_N, ẏ_N = v_dN sin θ_N (and
// ẋ_c for tracker states), expanded in s = τ − t by the Taylor method: with q̄ known to order m,
// the tracker on jets of order m gives q̄'s coefficient m+1. Order 0 is the sample's own tracker
// output `phi0`. The reference jets enter untruncated: a coefficient k of any result depends only on
// coefficients ≤ k, and the state's jets of order m bound every output to order m.
// Returns (ω_dN, v_dN) to lie_order_.
CascadeController::TrackerFlow CascadeController::tracker_flow(State& s, double t, std::span<const double> q,
                                                               const ReferenceSample<Jet>& rj,
                                                               const TrackerOutput<double>& phi0) const {
  const int N = trailers(), K = lie_order_, nx = tracker_->state_size();
  Jet th(q[N], K), x(q[N + 1], K), y(q[N + 2], K);
  for (int i = 0; i < nx; ++i) s.jet_x[i] = Jet(s.tracker_x[i], K);
  auto advance = [&](int m, double omega_m, const Jet& dx, const Jet& dy) {  // coefficients m + 1
    th[m + 1] = omega_m / (m + 1);
    x[m + 1] = dx[m] / (m + 1);
    y[m + 1] = dy[m] / (m + 1);
    for (int i = 0; i < nx; ++i) s.jet_x[i][m + 1] = s.jet_xdot[i][m] / (m + 1);
  };
  {
    const double c = std::cos(q[N]), sn = std::sin(q[N]);
    for (int i = 0; i < nx; ++i) s.jet_xdot[i] = Jet(s.tracker_xdot[i], 0);
    advance(0, phi0.omega, Jet(phi0.v * c, 0), Jet(phi0.v * sn, 0));
  }
  TrackerFlow out;
  TrackerInput<Jet> in{rj, {}, {}, model_.sigma};
  for (int m = 1; m <= K; ++m) {
    in.q = {th.truncated(m), x.truncated(m), y.truncated(m)};
    in.t = Jet::variable(t, m);
    for (int i = 0; i < nx; ++i) s.jet_xm[i] = s.jet_x[i].truncated(m);
    TrackerContext<Jet> ctx(s.jet_xm, s.jet_xdot, s.tracker_memory, false);
    const TrackerOutput<Jet> phi = tracker_->evaluate(in, ctx);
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

void CascadeController::reset(State& s) const { s = make_state(); }

void CascadeController::step(State& s, double t, std::span<const double> q, const ReferenceSample<double>& ref,
                             const ReferenceSample<Jet>* ref_jets) const {
  const int N = trailers();
  TrackerInput<double> in{ref, {q[N], q[N + 1], q[N + 2]}, t, model_.sigma};
  const bool first = !s.started;
  const double h = first ? 0.0 : t - s.t_prev;
  if (first) {
    tracker_->initial_state(in, s.tracker_x);
  } else {
    for (std::size_t i = 0; i < s.tracker_x.size(); ++i) s.tracker_x[i] += h * s.tracker_xdot[i];  // ZOH of ẋ_c
  }
  TrackerContext<double> ctx(s.tracker_x, s.tracker_xdot, s.tracker_memory, true);
  const TrackerOutput<double> phi = tracker_->evaluate(in, ctx);  // (12)–(13)
  s.omega_d[N] = phi.omega;
  s.v_d[N] = phi.v;
  // Along the desired flow (when an estimator asks for the exact β̇_d): ω_di, v_di as jets.
  TrackerFlow flow;
  if (lie_order_) {
    if (!ref_jets || ref_jets->q.x.order() < lie_order_)
      throw std::invalid_argument("controller: the exact beta_dot needs reference jets of order " +
                                  std::to_string(lie_order_));
    flow = tracker_flow(s, t, q, *ref_jets, phi);
  }
  Jet& omega_j = flow.omega;
  Jet& v_j = flow.v;
  for (int i = N; i >= 1; --i) {  // SCM_N … SCM_1
    const ScmParameters& p = model_.modules[i - 1];
    const double beta = q[i - 1];
    const ScmDesired<double> d =
        scm_desired(p, model_.sigma, model_.folding_avoidance, s.omega_d[i], s.v_d[i], beta, s.chain_memory[i - 1]);
    const BetaDotEstimator& est = *estimators_[i - 1];
    std::span<double> es(s.estimator_state.data() + estimator_offset_[i - 1],
                         estimator_offset_[i] - estimator_offset_[i - 1]);
    const bool jets = lie_order_ && i >= lie_lowest_;
    Jet beta_d_j;
    EstimatorInput ein{d.beta_d, t, h};
    if (jets) {
      // β_di does not depend on β_i (the common factor of (8) cancels), so β_i enters as a constant.
      beta_d_j = scm_desired(p, model_.sigma, model_.folding_avoidance, omega_j, v_j, beta, s.chain_memory[i - 1]).beta_d;
      ein.lie_derivative = beta_d_j[1];
    }
    if (first) est.reset(es, d.beta_d, t);
    const double beta_dot = est.estimate(es, ein);
    if (jets && i > lie_lowest_) {
      // Joint i along the desired flow: ė_di = −k_i e_di + (β̇_di − ε_i), ε_i the feed-forward used
      // (the jet itself for an exact estimator, the held estimate otherwise); then (23) and (11) on jets.
      const Jet dbeta_d = beta_d_j.differentiated();
      const int n = beta_d_j.order();
      const bool exact_ff = est.needs_lie_derivative() && beta_dot == ein.lie_derivative;  // not saturated/filtered
      Jet eps = exact_ff ? dbeta_d : Jet(beta_dot, n - 1);
      const Jet g = dbeta_d - eps;
      Jet e(d.beta_d - beta, n);
      for (int m = 0; m < n; ++m) e[m + 1] = (-p.k * e[m] + g[m]) / (m + 1);
      const Jet beta_j = beta_d_j - e;
      const Jet v_prev = scm_v_prev(p, model_.sigma, model_.folding_avoidance, omega_j, v_j, beta_j);
      omega_j = p.k * e.truncated(n - 1) + eps + omega_j.truncated(n - 1);  // (11)
      v_j = v_prev.truncated(n - 1);
    }
    s.beta_d[i] = d.beta_d;
    s.beta_dot_d[i] = beta_dot;
    s.v_d[i - 1] = d.v_prev;
    s.omega_d[i - 1] = scm_omega_prev(p, d.beta_d, beta, beta_dot, s.omega_d[i]);  // (11)
  }
  s.started = true;
  s.t_prev = t;
}

}  // namespace ntrailer
