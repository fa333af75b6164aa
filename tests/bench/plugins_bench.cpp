// Per-step cost of every tracker plugin on doubles and on jets (issue: trackers beyond VFO), and
// the exact β̇ (analytic) controller step against the filtered one at N = 1, 3, 5, 10.
#include <benchmark/benchmark.h>

#include <cmath>

#include "ntrailer/cascade_controller.hpp"
#include "ntrailer/plugin_registry.hpp"
#include "ntrailer/unicycle_reference.hpp"

namespace {

using namespace ntrailer;

const UnicycleReference& sim1_reference() {
  static const UnicycleReference r(Profile{0.15, 0.15, 0.3, 0.0}, Profile{-0.2, 0, 0, 0}, {M_PI / 2, -1.0, 0.0}, 60.0);
  return r;
}

std::shared_ptr<const Tracker> tracker(const std::string& name) {
  static PluginRegistry reg;
  auto p = reg.load<Tracker>(name);
  return PluginRegistry::make<Tracker>(p, resolve_parameters(p->descriptor->parameters, {}, name));
}

std::shared_ptr<const BetaDotEstimator> estimator(const std::string& name) {
  static PluginRegistry reg;
  auto p = reg.load<BetaDotEstimator>(name);
  return PluginRegistry::make<BetaDotEstimator>(p, resolve_parameters(p->descriptor->parameters, {}, name));
}

template <class T>
void tracker_step(benchmark::State& state, const std::string& name, int order) {
  const auto t = tracker(name);
  const double t0 = 12.3;
  const UnicycleReference& ref = sim1_reference();
  const Posture<double> r = ref.posture(t0);
  std::vector<double> x(t->state_size(), -0.2);
  std::vector<double> xd(t->state_size());
  std::vector<Atan2cMemory> mem(t->memory_size());
  if constexpr (std::is_same_v<T, double>) {
    const ReferenceSample<double> rs = ref.sample(t0);
    TrackerInput<double> in{rs, {r.theta + 0.05, r.x - 0.03, r.y + 0.02}, t0, -1.0};
    for (auto _ : state) {
      TrackerContext<double> ctx(x, xd, mem, true);
      benchmark::DoNotOptimize(t->evaluate(in, ctx));
    }
  } else {
    const ReferenceSample<Jet> rs = ref.sample_jet(t0, order);
    TrackerInput<Jet> in{rs, {Jet::variable(r.theta + 0.05, order), Jet(r.x - 0.03, order), Jet(r.y + 0.02, order)},
                         Jet::variable(t0, order), -1.0};
    std::vector<Jet> xj(t->state_size(), Jet(-0.2, order)), xdj(t->state_size());
    for (auto _ : state) {
      TrackerContext<Jet> ctx(xj, xdj, mem, false);
      benchmark::DoNotOptimize(t->evaluate(in, ctx));
    }
  }
}

void register_trackers() {
  for (const char* name : {"vfo", "kanayama", "samson", "morin_samson", "dfl", "tangent"}) {
    benchmark::RegisterBenchmark((std::string("Tracker/double/") + name).c_str(),
                                 [n = std::string(name)](benchmark::State& s) { tracker_step<double>(s, n, 0); });
    for (int order : {3, 10})
      benchmark::RegisterBenchmark((std::string("Tracker/jet") + std::to_string(order) + "/" + name).c_str(),
                                   [n = std::string(name), order](benchmark::State& s) { tracker_step<Jet>(s, n, order); });
  }
}

/// One controller step, all modules analytic or all filtered, at N trailers.
void controller_step(benchmark::State& state, const std::string& est) {
  const int N = static_cast<int>(state.range(0));
  ControllerModel m;
  for (int i = 0; i < N; ++i) m.modules.push_back({0.25, 5.0 * (N - i)});
  m.sigma = -1.0;
  std::vector<std::shared_ptr<const BetaDotEstimator>> e(N, estimator(est));
  CascadeController c(m, tracker("vfo"), e);
  const UnicycleReference& ref = sim1_reference();
  const double t0 = 12.3;
  const Posture<double> r = ref.posture(t0);
  std::vector<double> q(N + 3, 0.02);
  q[N] = r.theta + 0.02;
  q[N + 1] = r.x - 0.01;
  q[N + 2] = r.y;
  const auto s = c.make_state();
  const ReferenceSample<double> rs = ref.sample(t0);
  const ReferenceSample<Jet> rj = ref.sample_jet(t0, std::max(c.lie_order(), 0));
  c.step(*s, {t0, q, rs, &rj});
  double t = t0;
  for (auto _ : state) {
    t += 1e-3;
    ControlOutput u = c.step(*s, {t, q, rs, &rj});
    benchmark::DoNotOptimize(u.omega0);
  }
  state.SetItemsProcessed(state.iterations());
}

const bool registered = [] {
  register_trackers();
  benchmark::RegisterBenchmark("ControllerStep/filtered", [](benchmark::State& s) { controller_step(s, "filtered"); })
      ->Arg(1)->Arg(3)->Arg(5)->Arg(10);
  benchmark::RegisterBenchmark("ControllerStep/analytic", [](benchmark::State& s) { controller_step(s, "analytic"); })
      ->Arg(1)->Arg(3)->Arg(5)->Arg(10);
  return true;
}();

}  // namespace
