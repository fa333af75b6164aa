// Monte Carlo runs in SIMD lanes (issue 14, goal 4): up to kLaneWidth closed loops of one shape —
// the same plant, reference, controller and options, each with its own initial configuration q0
// and measurement noise (variances, seed) — simulated together: the plant (plant_lanes.hpp) and
// the cascade (lane_cascade.hpp) in the lanes of Lane4, the reference sampled once for all, and
// each lane's observers (RunRecorder: early ends, metrics) as in its scalar run. A lane that ends
// (jack-knife, divergence, ...) keeps its summary from that sample on; the others go on. Each
// summary equals simulate()'s of that run to rounding (libmvec's sin/cos/atan2; docs/performance.md
// "SIMD lanes" states the bounds). Runs in lanes write no time series; their controller_step_* and
// wall_s are those of the whole group of lanes.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "ntrailer/simulator.hpp"

namespace ntrailer {

/// Why `loop` cannot run in lanes ("" when it can): the lanes need the standard plant, RK4, no
/// actuator limits, the cascade controller with lane versions of its tracker and estimators
/// (LaneCascade::obstacle), and a CPU with AVX2 (lanes::available()).
std::string lane_obstacle(const ClosedLoop& loop);

/// Simulates 1 … kLaneWidth runs of one shape in the lanes of one simulation; summary l is run l's.
/// The plant, reference, controller and options are loops[0]'s (the caller groups runs by shape);
/// q0 and the noise are each run's. Throws std::invalid_argument when lane_obstacle(loops[0]) is
/// not empty or the number of runs is not 1 … kLaneWidth.
std::vector<RunSummary> simulate_lanes(std::span<const ClosedLoop> loops);

}  // namespace ntrailer
