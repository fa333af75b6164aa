// A tracker evaluated on kLaneWidth runs at once (SIMD lanes, issue 14): its law<T> on T = Lane4.
// The context of a lane evaluation keeps one Atan2c memory per instance and lane (Atan2cLanes):
// lane l's branch is the one nearest lane l's previous output, as in lane l's scalar run. Lane
// evaluations publish no signals (runs in lanes write no time series) and have no continuous
// states (a tracker with x_c runs scalar). A plugin opts in by deriving from
// LaneTrackerPlugin<T> (kinds/tracker.hpp) instead of TrackerPlugin<T>; its law must then compile
// on Lane4 (no branches on values: lane_scalar.hpp has value(), abs(), sin_cos() and Atan2c).
#pragma once

#include <boost/config.hpp>
#include <span>

#include "ntrailer/lane_scalar.hpp"
#include "ntrailer/tracker.hpp"

namespace ntrailer {

/// The memory of one Atan2c instance in every lane. All lanes start together (one flag).
struct Atan2cLanes {
  Lane4 last{};
  bool initialized = false;
};

namespace lanes {
/// Atan2c (atan2c.hpp) in every lane: out = the branch of atan2(y, x) nearest the lane's last
/// output (on the first call: `first_anchor`); (0, 0) holds it. Updates m.
void atan2c(const Lane4& y, const Lane4& x, Atan2cLanes& m, const Lane4& first_anchor, Lane4& out);
}  // namespace lanes

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // always inlined: see lane_scalar.hpp
/// Atan2c of every lane, for laws written over the scalar (scm.hpp: found through Atan2cLanes).
[[gnu::always_inline]] inline Lane4 atan2c(const Lane4& y, const Lane4& x, Atan2cLanes& m, const Lane4& first_anchor) {
  Lane4 out;
  lanes::atan2c(y, x, m, first_anchor, out);
  return out;
}

template <>
class TrackerContext<Lane4> {
 public:
  explicit TrackerContext(std::span<Atan2cLanes> memory) : mem_(memory) {}
  bool logging() const { return false; }
  void signal(int, const Lane4&) {}
  /// Atan2c instance `slot` in every lane (first call nearest `anchor`).
  [[gnu::always_inline]] Lane4 atan2c(int slot, const Lane4& y, const Lane4& x, const Lane4& anchor) {
    return ntrailer::atan2c(y, x, mem_[slot], anchor);
  }

 private:
  std::span<Atan2cLanes> mem_;
};

#pragma GCC diagnostic pop

/// The lane evaluation a tracker plugin may provide besides Tracker (found by dynamic_cast).
class BOOST_SYMBOL_VISIBLE LaneTracker {
 public:
  virtual ~LaneTracker();
  virtual void evaluate_lanes(const TrackerInput<Lane4>& in, TrackerContext<Lane4>& ctx,
                              TrackerOutput<Lane4>& out) const = 0;
};

}  // namespace ntrailer
