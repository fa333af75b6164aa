#include "ntrailer/off_tracking.hpp"

#include <algorithm>

#include "ntrailer/plant_length.hpp"

namespace ntrailer {

OffTracking::OffTracking(const Plant& plant)
    : tolerance_(2e-5 * total_length(plant)),
      tractor_(tolerance_),
      trailer_(tolerance_) {}

void OffTracking::add(std::span<const Posture<double>> segments, double v0) {
  const Posture<double>&tractor = segments.front(), &trailer = segments.back();
  const int gear = v0 > 0.0 ? 1 : v0 < 0.0 ? -1 : gear_;
  if (gear_ != 0 && gear != gear_) {  // a gear change: the leader's trace starts again
    tractor_ = TracedPath(tolerance_);
    trailer_ = TracedPath(tolerance_);
  }
  gear_ = gear;
  // Only the leader's path is asked; the other one is started again at the next gear change before
  // it is asked, so it is traced only while no gear has been engaged yet (v_0 = 0 so far), for the
  // case that the first gear makes it the leader (no restart then).
  if (gear_ >= 0) tractor_.append(tractor.x, tractor.y);
  if (gear_ <= 0) trailer_.append(trailer.x, trailer.y);
  // Once there is a maximum, only a distance beyond it can change it: the others are not searched.
  TracedPath& leader = gear_ >= 0 ? tractor_ : trailer_;
  const Posture<double>& follower = gear_ >= 0 ? trailer : tractor;
  const std::optional<double> d = max_ ? leader.abreast_distance_beyond(follower.x, follower.y, *max_)
                                       : leader.abreast_distance(follower.x, follower.y);
  if (d) max_ = std::max(max_.value_or(0.0), *d);
}

}  // namespace ntrailer
