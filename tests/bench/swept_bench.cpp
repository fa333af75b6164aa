// The swept path's parts on the postures of a recorded run (docs/performance.md, "Scenario
// metrics"): what the metrics' most expensive part costs, without the simulation around it, so
// that a change to it is timed to a fraction of a percent where `tests/bench/metrics_cost.py`
// sees it among a run's noise. Each run is simulated once (outside the timing), its segments'
// postures and q̄_t at the metrics' samples kept, and replayed:
//
//   Swept/Path/<run>     SweptPath: every sample added, then finish() (the union's levels above
//                        the first and the width): what a run pays for swept_area and
//                        swept_width_max.
//   Swept/Regions/<run>  the segments' SweptRegion alone: the rings, not united.
//   Swept/Union/<run>    SweptUnion alone over those rings, in SweptPath's order (its first level
//                        as they come, then finish()).
//
// The runs: headland-turn and figure-eight as shipped, s-turn with the study's robot limits
// (configs/studies/scenarios.yaml), Sim1 with the robot's footprint (tests/bench/metrics_cost.py).
// Before the first timing, the replayed SweptPath must give the run's own swept_area and
// swept_width_max to the bit (it aborts with a message if not).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "config.hpp"
#include "ntrailer/simulator.hpp"
#include "ntrailer/swept_path.hpp"
#include "ntrailer/swept_region.hpp"
#include "ntrailer/swept_union.hpp"

#ifndef NTRAILER_CONFIGS_DIR
#error "NTRAILER_CONFIGS_DIR must name configs/"
#endif

namespace {

using namespace ntrailer;

/// A run's sampled postures (segments tractor first, and q̄_t), its plant and footprint.
struct Recorded {
  RunSetup setup;
  std::vector<std::vector<Posture<double>>> segments;
  std::vector<Posture<double>> reference;
  std::vector<Ring> rings;  // the segments' rings in SweptPath's order
};

constexpr const char* kLimits = "plant.actuator={v_max: 1, omega_max: 10, v_rate_max: 5, omega_rate_max: 100}";
constexpr const char* kRobot =
    "plant.footprint={width: [0.15, 0.15, 0.15, 0.15], front: [0.2, 0.2, 0.2, 0.2], rear: [0.05, 0.05, 0.05, 0.05]}";

/// (name, config under configs/, --set overrides) of the replayed runs.
const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>>& runs() {
  static const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> r = {
      {"headland-turn", "scenarios/headland-turn.yaml", {}},
      {"figure-eight", "scenarios/figure-eight.yaml", {}},
      {"s-turn-limits", "scenarios/s-turn.yaml", {kLimits}},
      {"sim1-robot", "paper/sim1.yaml", {kRobot}},
  };
  return r;
}

/// The segments' rings in SweptPath::add's order: at each sample the closed pieces of the tractor,
/// then of each trailer; at the end each region's last pieces.
std::vector<Ring> rings_of(const Recorded& run) {
  const Footprint& f = *run.setup.footprint;
  std::vector<SweptRegion> regions;
  for (int i = 0; i < f.segments(); ++i) regions.emplace_back(f, i, f.outline_tolerance());
  std::vector<Ring> out, closed;
  for (const auto& sample : run.segments)
    for (int i = 0; i < f.segments(); ++i) {
      regions[i].add(sample[i]);
      regions[i].take(closed);
      for (Ring& r : closed) out.push_back(std::move(r));
    }
  for (SweptRegion& region : regions)
    for (Ring& r : region.finish()) out.push_back(std::move(r));
  return out;
}

/// The swept path of the recorded samples.
RunSummary replay(const Recorded& run) {
  SweptPath path(*run.setup.plant, *run.setup.footprint);
  for (std::size_t k = 0; k < run.segments.size(); ++k) path.add(run.segments[k], run.reference[k]);
  RunSummary s;
  path.finish(s);
  return s;
}

/// The run simulated once, its samples recorded and checked against its own summary.
const Recorded& recorded(const std::string& name) {
  static std::map<std::string, Recorded> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  const auto& [_, file, sets] = *std::find_if(runs().begin(), runs().end(), [&](const auto& r) { return std::get<0>(r) == name; });
  Recorded run{instantiate(load_config(std::string(NTRAILER_CONFIGS_DIR) + "/" + file, sets, {})), {}, {}, {}};
  const RunSummary s = simulate(run.setup.loop(), [&](const LogRecord& r) {
    if (!r.sampled) return;
    run.segments.push_back(run.setup.plant->segments(r.q));
    run.reference.push_back(r.ref);
  });
  const RunSummary again = replay(run);
  if (again.swept_area != s.swept_area || again.swept_width_max != s.swept_width_max) {
    std::fprintf(stderr, "swept_bench: %s replayed gives swept_area %.17g, swept_width_max %.17g; the run %.17g, %.17g\n",
                 name.c_str(), again.swept_area.value_or(-1), again.swept_width_max.value_or(-1), s.swept_area.value_or(-1),
                 s.swept_width_max.value_or(-1));
    std::abort();
  }
  run.rings = rings_of(run);
  return cache.emplace(name, std::move(run)).first->second;
}

void path(benchmark::State& state, const std::string& name) {
  const Recorded& run = recorded(name);
  for (auto _ : state) benchmark::DoNotOptimize(replay(run).swept_area);
  state.counters["samples"] = static_cast<double>(run.segments.size());
}

void regions(benchmark::State& state, const std::string& name) {
  const Recorded& run = recorded(name);
  for (auto _ : state) benchmark::DoNotOptimize(rings_of(run).size());
  state.counters["rings"] = static_cast<double>(run.rings.size());
}

void unite(benchmark::State& state, const std::string& name) {
  const Recorded& run = recorded(name);
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<Ring> rings = run.rings;
    state.ResumeTiming();
    SweptUnion u;
    for (Ring& r : rings) u.add(std::move(r));
    benchmark::DoNotOptimize(u.finish().size());
  }
}

const bool registered = [] {
  for (const auto& [name, file, sets] : runs()) {
    benchmark::RegisterBenchmark(("Swept/Path/" + name).c_str(), [n = name](benchmark::State& s) { path(s, n); })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Swept/Regions/" + name).c_str(), [n = name](benchmark::State& s) { regions(s, n); })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Swept/Union/" + name).c_str(), [n = name](benchmark::State& s) { unite(s, n); })->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
