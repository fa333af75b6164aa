// The off-tracking of a run (PathMetrics, scenario_metrics.hpp): the distance from the following
// end's axle midpoint (the last trailer when the applied v_0 ≥ 0, else the tractor) to the polyline
// traced by the leading end's, where the follower is abreast of that path, maximised over the
// samples it is given. Fed the segments' postures (Plant::segments) and the applied v_0 of every
// `every`-th sample, by the loop (PathMetrics) or, with the rows of timeseries.csv on a writer
// thread (row_thread.hpp), by that thread from the logged rows: the same values in the same order,
// so the same maximum to the bit.
#pragma once

#include <optional>
#include <span>

#include "ntrailer/plant.hpp"
#include "ntrailer/posture.hpp"
#include "ntrailer/traced_path.hpp"

namespace ntrailer {

class OffTracking {
 public:
  /// The traced paths thinned to chords within 2·10⁻⁵ Σ L_i of `plant` (traced_path.hpp): the
  /// off-tracking is that close to the one of the polyline through every sample.
  explicit OffTracking(const Plant& plant);
  /// One sample: `segments` tractor first … last trailer (Plant::segments), `v0` the applied v_0.
  /// A gear change (v_0 changes sign; v_0 = 0 keeps the gear) starts both traced paths again, so
  /// after a cusp the new leader is not compared with the path it drove before it.
  void add(std::span<const Posture<double>> segments, double v0);
  /// The maximum so far; none while the follower was never abreast of the leader's path.
  std::optional<double> max() const { return max_; }

 private:
  double tolerance_;
  TracedPath tractor_, trailer_;  // since the last gear change; the follower's only before a first gear
  int gear_ = 0;                  // sign of the last nonzero applied v_0 (0: none yet)
  std::optional<double> max_;
};

}  // namespace ntrailer
