// The closed-loop table of docs/baselines.md: every baseline on Sim1, Sim2 and N = 10 on the
// Sim1 reference in the local loop (core's StandardNTrailer, h = 1 ms, 4 RK4 substeps, 60 s),
// one markdown row each: ‖ē‖ tail max over [45, 60] s, settle time (‖ē‖ < 1e-2 for good), input
// peaks, jack-knife margin 2.8 − max|β|, and the controller's compute time (median and max over
// the 1 ms steps; mean per update for NMPC); a controller that throws gets a "failed: why" row and
// the table goes on. Usage: baselines_table [row-filter]
#include <cstdio>
#include <exception>
#include <functional>
#include <string>

#include "nmpc/ipopt_ocp.hpp"
#include "nmpc/nmpc.hpp"
#include "ntrailer/baselines/local_loop.hpp"
#include "tvlqr/tvlqr.hpp"
#include "ntrailer/unicycle_reference.hpp"

using namespace ntrailer;
using namespace ntrailer::baselines;

namespace {

struct Case {
  std::string name;
  bool sim1;
  int N;
  bool near;  // start 2 cm / 0.02 rad beside the feasible reference, else the paper's start
};

using Law = std::function<Input(double, const Vector&)>;
using Factory = std::function<std::pair<Law, std::function<long()>>(const std::vector<double>&, const FullReference&)>;

void row(const std::string& controller, const Case& c, const Factory& make) {
  const std::vector<double> L(c.N, 0.25);
  const Profile omega = c.sim1 ? Profile{0.15, 0.15, 0.3, 0.0} : Profile{0.15, 0.0, 0.0, 0.0};
  const UnicycleReference ref(omega, Profile{-0.2, 0.0, 0.0, 0.0}, {1.5707963267948966, -1.0, 0.0}, 100.0);
  const FullReference full(ref, L);
  const StandardNTrailer plant(L);
  std::vector<double> q0(c.N + 3, 0.0);
  if (c.near) {
    const Vector qt = full.at(0.0).q;
    q0.assign(qt.data(), qt.data() + qt.size());
    q0[c.N] += 0.02;
    q0[c.N + 1] -= 0.02;
  } else {
    q0[c.N] = c.sim1 ? 1.5707963267948966 : 3.141592653589793;
  }
  auto [law, updates] = make(L, full);
  const LoopMetrics m = run_local_loop(plant, full, q0, LoopOptions{}, law);
  const long u = updates();
  char settle[32], tail[32];
  std::snprintf(settle, sizeof settle, m.settle_time_1e2 ? "%.1f" : "—", m.settle_time_1e2.value_or(0));
  std::snprintf(tail, sizeof tail, m.jackknifed ? "jack-knife %.1f s" : "%.2g", m.jackknifed ? m.t_end : m.e_norm_tail_max);
  std::printf("| %s | %s | %s | %s | %.3f | %.3f | %.3f | %.3g / %.3g ms | %s |\n", controller.c_str(), c.name.c_str(),
              tail, settle, m.max_abs_omega0, m.max_abs_v0, 2.8 - m.max_abs_beta, 1e3 * m.compute.median_s,
              1e3 * m.compute.max_s,
              u > 0 ? (std::to_string(u) + " updates, " + std::to_string(1e3 * m.compute.total_s / u).substr(0, 5) + " ms each").c_str() : "");
  std::fflush(stdout);
}

Factory tvlqr(TvlqrParameters p) {
  return [p](const std::vector<double>& L, const FullReference& full) {
    auto c = std::make_shared<TvlqrController>(L, p);
    auto s = std::make_shared<TvlqrController::State>(c->make_state());
    return std::pair{Law([c, s, &full](double t, const Vector& q) { return c->step(*s, t, q, full); }),
                     std::function<long()>([s] { return s->gain_updates; })};
  };
}

Factory nmpc(NmpcParameters p) {
  return [p](const std::vector<double>& L, const FullReference& full) {
    auto c = std::make_shared<NmpcController>(L, p);
    auto s = std::make_shared<NmpcController::State>(c->make_state());
    return std::pair{Law([c, s, &full](double t, const Vector& q) { return c->step(*s, t, q, full); }),
                     std::function<long()>([s] { return s->updates; })};
  };
}

}  // namespace

int main(int argc, char** argv) {
  const std::string filter = argc > 1 ? argv[1] : "";
  const Case sim1{"Sim1", true, 3, false}, sim2{"Sim2", false, 3, false}, sim1n{"Sim1 near", true, 3, true},
      sim2n{"Sim2 near", false, 3, true}, n10{"N=10 Sim1 near", true, 10, true};
  TvlqrParameters t10;
  t10.stage_dt = t10.gain_period = 0.04;
  t10.stages = 250;
  NmpcParameters ip;
  ip.update_period = 0.1;
  ip.solver = std::make_shared<IpoptHorizonSolver>();
  NmpcParameters wide;  // actuator limits off (far beyond anything asked)
  wide.ocp.omega_max = wide.ocp.v_max = 1e3;
  std::printf("| controller | case | ‖ē‖ tail | settle [s] | max\\|ω_0\\| | max\\|v_0\\| | 2.8 − max\\|β\\| | step median / max | updates |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  const std::vector<std::tuple<std::string, Case, Factory>> rows = {
      {"TV-LQR", sim1, tvlqr({})},          {"TV-LQR", sim2, tvlqr({})},       {"TV-LQR", sim1n, tvlqr({})},
      {"TV-LQR", sim2n, tvlqr({})},         {"TV-LQR (Δ 0.04)", n10, tvlqr(t10)},
      {"NMPC RTI 20 ms", sim1, nmpc({})},   {"NMPC RTI 20 ms", sim2, nmpc({})},
      {"NMPC RTI 20 ms", sim1n, nmpc({})},  {"NMPC RTI 20 ms", sim2n, nmpc({})},
      {"NMPC RTI 20 ms", n10, nmpc({})},    {"NMPC RTI, limits off", sim2, nmpc(wide)},
      {"NMPC RTI, limits off", sim2n, nmpc(wide)},
      {"NMPC Ipopt 100 ms", sim2, nmpc(ip)}, {"NMPC Ipopt 100 ms", sim1, nmpc(ip)}};
  for (const auto& [name, c, f] : rows) {
    if (!filter.empty() && (name + " " + c.name).find(filter) == std::string::npos) continue;
    try {
      row(name, c, f);
    } catch (const std::exception& e) {  // a controller that fails (e.g. a non-finite QP block) is its row's result
      std::printf("| %s | %s | failed: %s | — | — | — | — | — | |\n", name.c_str(), c.name.c_str(), e.what());
      std::fflush(stdout);
    }
  }
}
