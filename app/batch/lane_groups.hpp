// Runs of a batch in SIMD lanes (`sweep --lanes`, issue 14 goal 4): which runs share the lanes of
// one simulation, and that simulation (core/include/ntrailer/lane_simulation.hpp). Runs of one
// shape — the same config file and the same overrides except those under the lane keys
// (plant.initial and the seed key: what each lane has of its own) — that follow each other in the
// batch form a group of up to `lanes` runs, which one worker runs together. Each run keeps its id,
// resume key and results row; a group that cannot run in lanes (a plugin without a lane version,
// dopri5, actuator limits, ...) runs its runs one by one, and the worker says why (a notice).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch.hpp"
#include "config.hpp"

namespace ntrailer {

/// The groups of `runs` (indexes, in order): every run alone when lanes <= 1.
std::vector<std::vector<long>> lane_groups(const std::vector<BatchRun>& runs, int lanes,
                                           const std::vector<std::string>& lane_keys);

/// Simulates loaded configs of one shape in lanes (kLaneWidth at a time): their summary objects, in
/// order. Empty, with the reason in `notice`, when they cannot run in lanes.
std::vector<nlohmann::ordered_json> simulate_in_lanes(const std::vector<Config>& configs, std::string& notice);

}  // namespace ntrailer
