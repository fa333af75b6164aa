// Compiled with -mavx2 where the compiler targets x86-64 (core/CMakeLists.txt); the callers only
// reach it after lanes::available() has checked the CPU.
#include "ntrailer/lane_cascade.hpp"

#include <cstring>
#include <stdexcept>

namespace ntrailer {
namespace {

Lane4 broadcast(double x) { return Lane4{x, x, x, x}; }

Lane4 load(const double* p) {
  Lane4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

Posture<Lane4> broadcast(const Posture<double>& p) { return {broadcast(p.theta), broadcast(p.x), broadcast(p.y)}; }

}  // namespace

LaneTracker::~LaneTracker() = default;
LaneEstimator::~LaneEstimator() = default;

std::string LaneCascade::obstacle(const CascadeController& c) {
  const std::string& tracker = c.model().tracker_name;
  if (!dynamic_cast<const LaneTracker*>(&c.tracker())) return "tracker '" + tracker + "' has no lane version";
  if (c.tracker().state_size() > 0) return "tracker '" + tracker + "' has continuous states (no lane version)";
  if (c.lie_order() > 0) return "the exact beta_dot (Lie derivative on jets) has no lane version";
  for (int i = 1; i <= c.trailers(); ++i)
    if (!dynamic_cast<const LaneEstimator*>(&c.estimator(i)))
      return "estimator '" + c.model().estimator_names[i - 1] + "' of module " + std::to_string(i) +
             " has no lane version";
  return "";
}

LaneCascade::LaneCascade(const CascadeController& c) : c_(c), tracker_(dynamic_cast<const LaneTracker*>(&c.tracker())) {
  if (const std::string why = obstacle(c); !why.empty()) throw std::invalid_argument("lanes: " + why);
  offset_.push_back(0);
  for (int i = 1; i <= c.trailers(); ++i) {
    estimators_.push_back(dynamic_cast<const LaneEstimator*>(&c.estimator(i)));
    offset_.push_back(offset_.back() + c.estimator(i).state_size());
  }
}

LaneCascade::State LaneCascade::make_state() const {
  const int N = c_.trailers();
  State s;
  s.tracker_memory.resize(c_.tracker().memory_size());
  s.chain_memory.resize(N);
  s.omega_d.resize(N + 1);
  s.v_d.resize(N + 1);
  s.estimator.resize(offset_.back());
  return s;
}

void LaneCascade::step(State& s, double t, std::span<const double> q, const ReferenceSample<double>& ref,
                       Lane4& omega0, Lane4& v0) const {
  const ControllerModel& m = c_.model();
  const int N = c_.trailers();
  const bool first = s.samples == 0;
  // h_k on the controller's clock, as CascadeController::step.
  const double h = first ? 0.0 : double(s.samples) * m.sample_period - double(s.samples - 1) * m.sample_period;
  const ReferenceSample<Lane4> r{broadcast(ref.q), broadcast(ref.dq), broadcast(ref.ddq), broadcast(ref.v),
                                 broadcast(ref.omega)};
  const TrackerInput<Lane4> tin{r, {load(&q[N * kLaneWidth]), load(&q[(N + 1) * kLaneWidth]), load(&q[(N + 2) * kLaneWidth])},
                                broadcast(t), m.sigma};
  TrackerContext<Lane4> ctx(s.tracker_memory);
  TrackerOutput<Lane4> phi;
  tracker_->evaluate_lanes(tin, ctx, phi);  // (12)–(13)
  s.omega_d[N] = phi.omega;
  s.v_d[N] = phi.v;
  for (int i = N; i >= 1; --i) {  // SCM_N … SCM_1
    const ScmParameters& p = m.modules[i - 1];
    const Lane4 beta = load(&q[(i - 1) * kLaneWidth]);
    const ScmDesired<Lane4> d =
        scm_desired(p, m.sigma, m.folding_avoidance, s.omega_d[i], s.v_d[i], beta, s.chain_memory[i - 1]);  // (7)/(23), (8)
    const std::span<Lane4> es(s.estimator.data() + offset_[i - 1], std::size_t(offset_[i] - offset_[i - 1]));
    if (first) estimators_[i - 1]->reset_lanes(es, d.beta_d);
    Lane4 beta_dot;
    estimators_[i - 1]->estimate_lanes(es, d.beta_d, h, beta_dot);
    s.v_d[i - 1] = d.v_prev;
    s.omega_d[i - 1] = scm_omega_prev(p, d.beta_d, beta, beta_dot, s.omega_d[i]);  // (11)
  }
  ++s.samples;
  omega0 = s.omega_d[0];
  v0 = s.v_d[0];
}

}  // namespace ntrailer
