#include "ntrailer/loop_observers.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "ntrailer/atan2c.hpp"

namespace ntrailer {
namespace {

LoopStop stop(Termination why, std::string status, double t) {
  LoopStop s{why, {}, std::move(status)};
  s.detail.time = t;
  return s;
}

}  // namespace

std::optional<LoopStop> NonFiniteGuard::on_sample(const LoopState& s) {
  bool finite = std::isfinite(s.error_norm());
  for (double x : s.continuous()) finite = finite && std::isfinite(x);
  if (finite) return std::nullopt;
  return stop(Termination::NonFinite, "non-finite state" + at_time(s.t()), s.t());
}

std::optional<LoopStop> NonFiniteGuard::on_control(const LoopState& s) {
  if (std::isfinite(s.input().omega0) && std::isfinite(s.input().v0)) return std::nullopt;
  return stop(Termination::NonFinite, "non-finite control input" + at_time(s.t()), s.t());
}

std::optional<LoopStop> JackKnifeGuard::on_sample(const LoopState& s) {
  const std::span<const double> q = s.continuous();
  for (int i = 0; i < N_; ++i)
    if (std::abs(q[i]) > limit_) {
      std::ostringstream os;
      os << "jack-knife: |beta_" << i + 1 << "| = " << std::abs(q[i]) << " rad > limit " << limit_ << at_time(s.t());
      LoopStop r = stop(Termination::JackKnife, os.str(), s.t());
      r.detail.joint = i + 1;
      r.detail.value = std::abs(q[i]);
      return r;
    }
  return std::nullopt;
}

std::optional<LoopStop> DivergenceGuard::on_sample(const LoopState& s) {
  if (!(s.error_norm() > limit_)) return std::nullopt;
  std::ostringstream os;
  os << "diverged: |e| = " << s.error_norm() << " > limit " << limit_ << at_time(s.t());
  LoopStop r = stop(Termination::Divergence, os.str(), s.t());
  r.detail.value = s.error_norm();
  return r;
}

WallClockLimit::WallClockLimit(double seconds, long every)
    : seconds_(seconds), every_(every), start_(std::chrono::steady_clock::now()) {}

std::optional<LoopStop> WallClockLimit::on_sample(const LoopState& s) {
  if (!(seconds_ > 0.0) || s.k() == 0 || s.k() % every_ != 0) return std::nullopt;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed <= seconds_) return std::nullopt;
  std::ostringstream os;
  os << "time limit: wall-clock time " << elapsed << " s > limit " << seconds_ << " s" << at_time(s.t());
  LoopStop r = stop(Termination::TimeLimit, os.str(), s.t());
  r.detail.value = elapsed;
  return r;
}

double wrapped_error_norm(const Posture<double>& e) {
  const double th = wrap_angle(e.theta);
  return std::sqrt(th * th + e.x * e.x + e.y * e.y);
}

std::optional<long> heading_turns(double e_theta) {
  if (!std::isfinite(e_theta)) return std::nullopt;
  return std::lround((e_theta - wrap_angle(e_theta)) / (2.0 * std::numbers::pi));
}

std::optional<LoopStop> RunMetrics::on_sample(const LoopState& s) {
  const std::span<const double> q = s.continuous();
  const double t = s.t(), e = s.error_norm();
  for (int i = 0; i < N_; ++i) r_.max_abs_beta = std::max(r_.max_abs_beta, std::abs(q[i]));
  if (t >= tail_from_ - 1e-12) {
    r_.e_norm_tail_max = std::max(r_.e_norm_tail_max.value_or(0.0), e);
    r_.e_norm_wrapped_tail_max = std::max(r_.e_norm_wrapped_tail_max.value_or(0.0), wrapped_error_norm(s.error()));
  }
  if (e >= 1e-2) last_above_ = t;
  if (s.k() > 0) r_.e_norm_integral += h_ * e;
  return std::nullopt;
}

std::optional<LoopStop> RunMetrics::on_control(const LoopState& s) {
  r_.max_abs_omega0 = std::max(r_.max_abs_omega0, std::abs(s.input().omega0));
  r_.max_abs_v0 = std::max(r_.max_abs_v0, std::abs(s.input().v0));
  if (inputs_) inputs_->add(s.input(), s.saturated());
  return std::nullopt;
}

void RunMetrics::finish(double e_norm_final) {
  if (r_.ok() && e_norm_final < 1e-2) r_.settle_time_1e2 = last_above_ < 0 ? 0.0 : last_above_ + h_;
}

std::optional<LoopStop> SampleLog::on_control(const LoopState& s) {
  if (!logged(s.k())) return std::nullopt;
  const double tau = s.reference_time();  // τ_k: = t_k without the governor
  std::span<const double> beta_t;
  if (by_ == LogBetaT::InRecord) beta_t = beta_t_.beta(tau);
  else beta_t_.pass(tau);
  std::span<const double> beta_d = controller_.beta_desired(s.controller());
  if (beta_d.empty() && controller_.trailers() > 0) {  // a controller without joint set-points
    nan_beta_d_.assign(controller_.trailers(), std::numeric_limits<double>::quiet_NaN());
    beta_d = nan_beta_d_;
  }
  const ReferenceSample<double>& ref = s.reference();
  sink_(LogRecord{s.t(), s.continuous(), ref.q, beta_t, s.error(), s.input().omega0, s.input().v0, beta_d,
                  s.signal_names(), s.signals(),
                  commanded_ ? std::optional<ControlOutput>(s.commanded()) : std::nullopt,
                  clock_ ? std::optional<LogRecord::Clock>({tau, s.clock_rate()}) : std::nullopt, tau,
                  s.k() % every_ == 0});
  return std::nullopt;
}

}  // namespace ntrailer
