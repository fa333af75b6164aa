// The floor for `ntrailer run configs/paper/sim1.yaml`: the plain Sim1 loop (plain_sim1.hpp) as a
// process of its own, with the config's values written in, no YAML, no plugins, no output files.
// Prints the run's outcome on one line (so the work cannot be optimised away, and
// tests/bench/end_to_end.py can check it against the framework's summary.json):
//   status e_norm_final e_norm_tail_max e_beta_norm_final max_abs_beta steps
#include <cstdio>
#include <numbers>

#include "plain_sim1.hpp"

int main() {
  using namespace ntrailer::plain;
  PlainParams p{};
  // configs/paper/sim1.yaml: L_i = 0.25 m, k = (50, 20, 5), VFO k_a = 2, k_p = 1, T_F = 0.05 s;
  // ω_t = 0.15 (1 + sin 0.3τ), v_t = −0.2 m/s from (π/2, −1, 0); the vehicle from (0, 0, 0, π/2, 0, 0).
  for (int i = 0; i < N; ++i) p.L[i] = 0.25;
  p.k[0] = 50, p.k[1] = 20, p.k[2] = 5;
  p.ka = 2, p.kp = 1, p.TF = 0.05;
  p.w_c = 0.15, p.w_a = 0.15, p.w_b = 0.3, p.w_phi = 0, p.v = -0.2;
  p.th0 = std::numbers::pi / 2, p.x0 = -1, p.y0 = 0;
  p.q0[N] = std::numbers::pi / 2;
  // simulation: h = 1 ms, 4 RK4 substeps, 60 s, the default jack-knife (2.8 rad) and divergence limits.
  p.h = 0.001, p.substeps = 4, p.horizon = 60, p.log_period = 0.01, p.jackknife = 2.8, p.divergence = 100;
  const Outcome o = plain_loop(p, NoRows{});
  std::printf("%s %.17g %.17g %.17g %.17g %ld\n", o.status.c_str(), o.e_norm_final, o.e_norm_tail_max,
              o.e_beta_norm_final, o.max_abs_beta, o.steps);
  return o.status == "ok" ? 0 : 1;
}
