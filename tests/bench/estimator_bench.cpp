// Per-sample cost of each β̇ estimator configuration: one BetaDotEstimator::estimate call.
//
// The plugins are loaded as `ntrailer run` loads them (PluginRegistry() with no extra path finds
// build/lib/ntrailer/plugins next to libntrailer_plugins). The input is a ring of samples of
// sin t plus 1e-4 of uniform noise, exactly one period long (6283 samples, h = 2π/6283 ≈ 1 ms), so
// the signal wraps without a jump and the differentiators stay in their steady regime; the state
// is reset and run over one period before timing. Items/s = estimates per second.
//
// Benchmarks: Estimator/<plugin>/<parameters>, e.g. Estimator/levant/order=3,discretisation=implicit.
// A configuration whose plugin is not built is reported as skipped (state.SkipWithError).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "ntrailer/plugin_registry.hpp"

namespace {

using namespace ntrailer;

constexpr int kRing = 6283;
const double kH = 2.0 * std::numbers::pi / kRing;

const std::vector<double>& ring() {
  static const std::vector<double> r = [] {
    std::vector<double> v(kRing);
    std::mt19937_64 rng(1);
    for (int k = 0; k < kRing; ++k) v[k] = std::sin(k * kH) + 1e-4 * (2.0 * double(rng() >> 11) * 0x1.0p-53 - 1.0);
    return v;
  }();
  return r;
}

PluginRegistry& registry() {
  static PluginRegistry r;
  return r;
}

struct Config {
  std::string plugin;
  std::map<std::string, ParameterValue> params;
};

std::string label(const Config& c) {
  std::string s = "Estimator/" + c.plugin + "/";
  bool first = true;
  for (const auto& [k, v] : c.params) {
    std::string text;
    if (const double* d = std::get_if<double>(&v)) {
      char b[32];
      std::snprintf(b, sizeof b, "%g", *d);
      text = b;
    } else {
      text = to_string(v);
    }
    s += (first ? "" : ",") + k + "=" + text;
    first = false;
  }
  return first ? s + "defaults" : s;
}

void bm_estimate(benchmark::State& state, const Config& c) {
  std::shared_ptr<BetaDotEstimator> e;
  try {
    auto p = registry().load<BetaDotEstimator>(c.plugin);
    e = PluginRegistry::make<BetaDotEstimator>(p, resolve_parameters(p->descriptor->parameters, c.params, c.plugin));
  } catch (const std::exception& ex) {
    state.SkipWithError(ex.what());
    return;
  }
  const auto& u = ring();
  std::vector<double> st(e->state_size());
  e->reset(st, u[0], 0.0);
  double t = 0.0;
  for (int k = 1; k < kRing; ++k) e->estimate(st, EstimatorInput{u[k], t += kH, kH});  // warm-up: one period
  int k = 0;
  for (auto _ : state) {
    EstimatorInput in;
    in.beta_d = u[k];
    in.t = t += kH;
    in.h = kH;
    benchmark::DoNotOptimize(e->estimate(st, in).value);
    if (++k == kRing) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

const bool registered = [] {
  std::vector<Config> configs;
  configs.push_back({"zero", {}});
  for (const char* d : {"exact", "tustin", "backward_euler"})
    for (long order : {1L, 2L})
      configs.push_back({"filtered", {{"T_F", 0.05}, {"discretisation", std::string(d)}, {"order", order}}});
  for (const char* d : {"explicit_euler", "implicit", "homogeneous"})
    for (long n = 1; n <= 5; ++n)
      configs.push_back({"levant", {{"order", n}, {"L", 1.0}, {"discretisation", std::string(d)}}});
  for (const auto& c : configs)
    benchmark::RegisterBenchmark(label(c).c_str(), [c](benchmark::State& s) { bm_estimate(s, c); });
  return true;
}();

}  // namespace
