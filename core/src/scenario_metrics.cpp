#include "ntrailer/scenario_metrics.hpp"

#include <cmath>

#include "ntrailer/plant_length.hpp"

namespace ntrailer {

PathMetrics::PathMetrics(const SampledSegments& segments, bool off_tracking) : segments_(segments) {
  if (off_tracking) off_.emplace(segments.plant());
}

std::optional<LoopStop> PathMetrics::on_sample(const LoopState& s) {
  if (!segments_.sampled(s.k())) return std::nullopt;
  const Posture<double>& e = s.error();
  const double th = s.reference().q.theta;
  const double d = std::sin(th) * e.x - std::cos(th) * e.y;
  cross_max_ = std::max(cross_max_, std::abs(d));
  cross_sq_ += d * d;
  ++samples_;
  return std::nullopt;
}

std::optional<LoopStop> PathMetrics::on_control(const LoopState& s) {
  if (off_ && segments_.sampled(s.k())) off_->add(segments_.latest(), s.input().v0);
  return std::nullopt;
}

void PathMetrics::finish(RunSummary& out, double jackknife_limit, const Posture<double>& e_end) const {
  out.cross_track_max = cross_max_;
  out.cross_track_rms = std::sqrt(cross_sq_ / static_cast<double>(std::max(1L, samples_)));
  out.off_tracking_max = off_ ? off_->max() : std::nullopt;
  out.jack_knife_margin = jackknife_limit - out.max_abs_beta;
  out.completed = out.ok() && std::hypot(e_end.x, e_end.y) <= 0.1 * total_length(segments_.plant());
  out.time_lost = 0.0;
}

}  // namespace ntrailer
