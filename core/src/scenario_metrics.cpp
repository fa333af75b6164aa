#include "ntrailer/scenario_metrics.hpp"

#include <cmath>

namespace ntrailer {

std::optional<LoopStop> InputMetrics::on_control(const LoopState& s) {
  const double w = s.input().omega0, v = s.input().v0;
  omega_peak_ = std::max(omega_peak_, std::abs(w));
  v_peak_ = std::max(v_peak_, std::abs(v));
  omega_sq_ += w * w;
  v_sq_ += v * v;
  ++samples_;
  if (s.saturated()) ++saturated_;
  return std::nullopt;
}

void InputMetrics::finish(RunSummary& out) const {
  out.omega0_peak = omega_peak_;
  out.v0_peak = v_peak_;
  const double n = static_cast<double>(std::max(1L, samples_));
  out.omega0_rms = std::sqrt(omega_sq_ / n);
  out.v0_rms = std::sqrt(v_sq_ / n);
  out.saturated_fraction = static_cast<double>(saturated_) / n;
}

namespace {
double total_length(const Plant& plant) {
  double length = 0.0;
  for (double L : plant.lengths()) length += L;
  return length;
}
}  // namespace

PathMetrics::PathMetrics(const SampledSegments& segments)
    : segments_(segments), tolerance_(2e-5 * total_length(segments.plant())), tractor_(tolerance_), trailer_(tolerance_) {}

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
  if (!segments_.sampled(s.k())) return std::nullopt;
  const std::vector<Posture<double>>& seg = segments_.latest();
  const Posture<double>&tractor = seg.front(), &trailer = seg.back();
  const double v0 = s.input().v0;
  const int gear = v0 > 0.0 ? 1 : v0 < 0.0 ? -1 : gear_;
  if (gear_ != 0 && gear != gear_) {  // a gear change: the leader's trace starts again
    tractor_ = TracedPath(tolerance_);
    trailer_ = TracedPath(tolerance_);
  }
  gear_ = gear;
  tractor_.append(tractor.x, tractor.y);
  trailer_.append(trailer.x, trailer.y);
  const std::optional<double> d = gear_ >= 0 ? tractor_.abreast_distance(trailer.x, trailer.y)
                                             : trailer_.abreast_distance(tractor.x, tractor.y);
  if (d) off_max_ = std::max(off_max_.value_or(0.0), *d);
  return std::nullopt;
}

void PathMetrics::finish(RunSummary& out, double jackknife_limit, const Posture<double>& e_end) const {
  out.cross_track_max = cross_max_;
  out.cross_track_rms = std::sqrt(cross_sq_ / static_cast<double>(std::max(1L, samples_)));
  out.off_tracking_max = off_max_;
  out.jack_knife_margin = jackknife_limit - out.max_abs_beta;
  out.completed = out.ok() && std::hypot(e_end.x, e_end.y) <= 0.1 * total_length(segments_.plant());
  out.time_lost = 0.0;
}

}  // namespace ntrailer
