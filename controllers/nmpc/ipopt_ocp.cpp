#include "nmpc/ipopt_ocp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <cmath>
#include <stdexcept>

#include "nmpc/ipopt_nlp.hpp"

namespace ntrailer::baselines {

IpoptMultipliers shifted(const IpoptMultipliers& m, int n, int H, int by) {
  IpoptMultipliers r = m;
  auto move = [&](Vector& v, const Vector& old, int offset, int width, int blocks) {
    for (int k = 0; k < blocks; ++k)
      v.segment(offset + width * k, width) = old.segment(offset + width * std::min(k + by, blocks - 1), width);
  };
  for (Vector* v : {&r.zl, &r.zu}) {
    const Vector old = *v;
    move(*v, old, 0, n, H + 1);
    move(*v, old, n * (H + 1), 2, H);
  }
  move(r.lambda, m.lambda, 0, n, H);
  if (m.lambda.size() > n * H) move(r.lambda, m.lambda, n * H, 2, H - 1);  // the rate rows
  return r;
}

IpoptSolution solve_with_ipopt(const Ocp& ocp, const Trajectory& guess, const Vector& q, const IpoptOptions& o,
                               const IpoptMultipliers* warm, const PreviousInput& previous) {
  Ipopt::SmartPtr<detail::OcpNlp> nlp = new detail::OcpNlp(ocp, guess, q, previous, warm, o);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetNumericValue("tol", o.tolerance);
  app->Options()->SetIntegerValue("max_iter", o.max_iterations);
  app->Options()->SetIntegerValue("print_level", o.print_level);
  app->Options()->SetStringValue("hessian_approximation",
                                 o.hessian == IpoptHessian::exact ? "exact" : "limited-memory");
  app->Options()->SetStringValue("sb", "yes");  // no banner
  if (warm != nullptr) {
    app->Options()->SetStringValue("warm_start_init_point", "yes");
    for (const char* push : {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
                             "warm_start_slack_bound_frac", "warm_start_mult_bound_push"})
      app->Options()->SetNumericValue(push, 1e-6);
    app->Options()->SetNumericValue("mu_init", 1e-4);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("nmpc ipopt path: Ipopt failed to initialise");
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  IpoptSolution s = nlp->solution;
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  s.iterations = IsValid(stats) ? stats->IterationCount() : -1;
  s.status = std::to_string(static_cast<int>(st));
  return s;
}

IterationStats IpoptHorizonSolver::solve(const Ocp& ocp, Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                                         std::any& memory) const {
  const OcpParameters& p = ocp.parameters();
  const auto* prev = std::any_cast<IpoptMultipliers>(&memory);
  IpoptMultipliers warm;
  if (prev != nullptr) {
    const int by = std::isfinite(dt_prev) ? static_cast<int>(std::lround(dt_prev / p.stage_dt)) : 0;
    warm = shifted(*prev, ocp.state_size(), p.stages, by);
  }
  const double gap = ocp.infeasibility(z, q);
  const IpoptSolution s = solve_with_ipopt(ocp, z, q, o_, prev != nullptr ? &warm : nullptr, {u_prev, dt_prev});
  const double step = (s.z.u - z.u).cwiseAbs().maxCoeff();
  z = s.z;
  memory = s.multipliers;
  return {s.iterations, s.solved, gap, step};
}

}  // namespace ntrailer::baselines
