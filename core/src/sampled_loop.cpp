#include "ntrailer/sampled_loop.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ntrailer/error.hpp"
#include "ntrailer/random.hpp"
#include "ntrailer/step_clock.hpp"

namespace ntrailer {
namespace {

namespace odeint = boost::numeric::odeint;
using StateVector = std::vector<double>;
using Dopri5 = decltype(odeint::make_controlled(1.0, 1.0, odeint::runge_kutta_dopri5<StateVector>()));

LoopStop plugin_error(const std::string& what, double t) {
  LoopStop s{Termination::PluginError, {}, "plugin error: " + what + at_time(t)};
  s.detail.time = t;
  return s;
}

}  // namespace

LoopObserver::~LoopObserver() = default;

LoopSchedule::LoopSchedule(std::span<LoopObserver* const> observers, long last)
    : observers_(observers.begin(), observers.end()), last_(last) {
  bool at_last = false;
  for (const LoopObserver* o : observers_) {
    hooks_.push_back(o->hooks());
    for (const Cadence& c : {hooks_.back().sample, hooks_.back().control}) {
      if (c.every > 1 && std::find(periods_.begin(), periods_.end(), c.every) == periods_.end())
        periods_.push_back(c.every);
      at_last = at_last || c.last;
    }
  }
  if (!at_last) last_ = -1;  // no hook asks for the last sample: it is not special
  if (periods_.size() >= 8 * sizeof(unsigned) - 1)
    throw std::invalid_argument("sampled loop: more than 30 distinct observer cadences");
  due_.emplace_back(0u, make(0u));
}

LoopSchedule::Due LoopSchedule::make(unsigned mask) const {
  const unsigned last_bit = 1u << periods_.size();
  auto due = [&](const Cadence& c) {
    if (c.every == 1 || (c.last && (mask & last_bit))) return true;
    if (c.every <= 1) return false;
    const auto i = std::find(periods_.begin(), periods_.end(), c.every) - periods_.begin();
    return (mask >> i & 1u) != 0;
  };
  Due d;
  for (std::size_t i = 0; i < observers_.size(); ++i) {
    if (due(hooks_[i].sample)) d.sample.push_back(observers_[i]);
    if (due(hooks_[i].control)) {
      d.control.push_back(observers_[i]);
      d.signals = d.signals || hooks_[i].signals;
    }
  }
  return d;
}

const LoopSchedule::Due& LoopSchedule::at_special(long k) {
  unsigned mask = 0;
  next_ = std::numeric_limits<long>::max();
  for (std::size_t i = 0; i < periods_.size(); ++i) {
    const long p = periods_[i];
    if (k % p == 0) mask |= 1u << i;
    next_ = std::min(next_, (k / p + 1) * p);  // k >= 0
  }
  if (k == last_) mask |= 1u << periods_.size();
  if (last_ > k) next_ = std::min(next_, last_);
  from_ = k + 1;
  for (const auto& [m, d] : due_)
    if (m == mask) return d;
  return due_.emplace_back(mask, make(mask)).second;
}

SampledLoop::SampledLoop(const HeldInputPlant& plant, const Reference& reference, const Controller& controller,
                         LoopOptions options)
    : plant_(plant),
      reference_(reference),
      controller_(controller),
      o_(options),
      h_(controller.sample_period()),
      sd_beta_(std::sqrt(options.noise.var_beta)),
      sd_theta_(std::sqrt(options.noise.var_theta)),
      sd_x_(std::sqrt(options.noise.var_x)),
      sd_y_(std::sqrt(options.noise.var_y)) {
  if (controller.trailers() + 3 != plant.state_size())
    throw std::invalid_argument("sampled loop: the controller's N does not fit the plant's state");
  if (o_.substeps < 1) throw std::invalid_argument("sampled loop: substeps must be >= 1");
  if (o_.actuator) actuator_.emplace(*o_.actuator, h_);
  if (o_.governor) {
    if (!o_.actuator) throw std::invalid_argument("sampled loop: the time-scaling governor needs actuator bounds");
    if (!o_.reference_cursor) throw std::invalid_argument("sampled loop: the time-scaling governor samples forward only");
    governor_.emplace(*o_.governor, *o_.actuator, h_);
  }
}

LoopState SampledLoop::make_state(std::vector<double> q0) const {
  if (static_cast<int>(q0.size()) != plant_.state_size())
    throw std::invalid_argument("sampled loop: q0 must have N+3 entries");
  LoopState s;
  s.measured_.resize(q0.size());
  s.q_ = std::move(q0);
  s.controller_ = controller_.make_state();
  s.layout_ = &controller_.discrete_layout();
  s.signal_names_ = &controller_.signal_names();
  s.signals_.assign(s.signal_names_->size(), std::numeric_limits<double>::quiet_NaN());
  s.rng_.seed(o_.noise.seed);
  if (o_.integrator == Integrator::Dopri5)
    s.integrator_ = odeint::make_controlled(o_.abs_tol, o_.rel_tol, odeint::runge_kutta_dopri5<StateVector>());
  return s;
}

void SampledLoop::sample(LoopState& s) const {
  if (governor_) {  // the rate decided at t_{k−1} takes effect; the reference on the clock τ(t)
    ReferenceGovernor::begin_sample(s.governor_, s.t_);
    sample(s, TimeScaledReference(reference_, s.governor_.clock).sample(s.t_, s.cursor_));
    return;
  }
  sample(s, o_.reference_cursor ? reference_.sample(s.t_, s.cursor_) : reference_.sample(s.t_));
}

void SampledLoop::sample(LoopState& s, const ReferenceSample<double>& ref) const {
  const int N = controller_.trailers();
  s.ref_ = ref;
  const std::vector<double>& q = s.q_;
  s.e_ = {s.ref_.q.theta - q[N], s.ref_.q.x - q[N + 1], s.ref_.q.y - q[N + 2]};  // (5)
  s.e_norm_ = std::sqrt(s.e_.theta * s.e_.theta + s.e_.x * s.e_.x + s.e_.y * s.e_.y);
}

std::span<const double> SampledLoop::measure(LoopState& s) const {
  const int N = controller_.trailers();
  std::vector<double>& m = s.measured_;
  for (int i = 0; i < N + 3; ++i) m[i] = s.q_[i];
  if (o_.noise.enabled()) {  // Fig. 7
    for (int i = 0; i < N; ++i) m[i] += sd_beta_ * standard_normal(s.rng_);
    m[N] += sd_theta_ * standard_normal(s.rng_);
    m[N + 1] += sd_x_ * standard_normal(s.rng_);
    m[N + 2] += sd_y_ * standard_normal(s.rng_);
  }
  return m;
}

void SampledLoop::control(LoopState& s, bool signals) const {
  const std::span<const double> m = measure(s);
  const int order = controller_.jet_order();
  const std::optional<TimeScaledReference> timed =
      governor_ ? std::optional<TimeScaledReference>(std::in_place, reference_, s.governor_.clock) : std::nullopt;
  const Reference& r = timed ? static_cast<const Reference&>(*timed) : reference_;
  if (order) s.ref_jets_ = controller_.jets_on_path_clock() ? r.path_clock_jet(s.t_, order) : r.sample_jet(s.t_, order);
  const ControllerInput in{s.t_, m, s.ref_, order ? &s.ref_jets_ : nullptr,
                           signals ? std::span<double>(s.signals_) : std::span<double>(), r.sigma(s.t_)};
  const std::uint64_t t0 = step_clock_ticks();
  s.commanded_ = controller_.step(*s.controller_, in);
  s.step_ticks_ = step_clock_ticks() - t0;
  if (governor_) governor_->after_command(s.governor_, s.commanded_, s.t_);
  if (!actuator_) {
    s.u_ = s.commanded_;
    return;
  }
  const ActuatorOutput a = actuator_->apply(s.commanded_, s.k_ > 0 ? &s.u_ : nullptr);  // u_0 of t_{k−1}
  s.u_ = a.applied;
  s.saturated_ = a.saturated;
}

void SampledLoop::hold(LoopState& s) const {
  const double omega = s.u_.omega0, v = s.u_.v0;
  if (o_.integrator == Integrator::Rk4) {
    plant_.rk4(s.q_, omega, v, h_ / o_.substeps, o_.substeps);
  } else {
    auto system = [&](const StateVector& x, StateVector& dx, double) { plant_.derivative(x, omega, v, dx); };
    odeint::integrate_adaptive(std::any_cast<Dopri5&>(s.integrator_), system, s.q_, s.t_, s.t_ + h_, h_ / o_.substeps);
  }
  ++s.k_;
  s.t_ = s.k_ * h_;
}

void SampledLoop::advance(LoopState& s) const {
  sample(s);
  control(s);
  hold(s);
}

std::optional<LoopStop> SampledLoop::run(LoopState& s, long last, std::span<LoopObserver* const> observers) const {
  LoopSchedule schedule(observers, last);
  for (;;) {
    sample(s);
    const LoopSchedule::Due& due = schedule.at(s.k_);
    for (LoopObserver* o : due.sample)
      if (auto stop = o->on_sample(s)) return stop;
    try {
      control(s, due.signals);
    } catch (const PluginFailure& e) {
      LoopStop stop = plugin_error(e.what(), s.t_);
      stop.detail.plugin = e.plugin();
      if (e.module() > 0) stop.detail.module = e.module();
      return stop;
    } catch (const std::exception& e) {
      return plugin_error(e.what(), s.t_);
    } catch (...) {
      return plugin_error("the controller threw an exception that is not a std::exception", s.t_);
    }
    for (LoopObserver* o : due.control)
      if (auto stop = o->on_control(s)) return stop;
    if (s.k_ == last) return std::nullopt;
    hold(s);
  }
}

}  // namespace ntrailer
