#include "nmpc/nmpc.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ntrailer::baselines {

NmpcController::NmpcController(FullModel model, NmpcParameters p, RunNotices* notices)
    : ocp_(std::move(model), p.ocp), p_(p), notices_(notices) {
  if (!(p_.update_period > 0.0)) throw std::invalid_argument("nmpc: update_period must be > 0");
}

namespace {

/// The horizon an update starts from, as its failure reports it.
struct HorizonSize {
  double beta = 0.0, nodes = 0.0, omega = 0.0, v = 0.0;
};

HorizonSize size_of(const Trajectory& z, int N) {
  return {z.s.topRows(N).cwiseAbs().maxCoeff(), z.s.cwiseAbs().maxCoeff(), z.u.row(0).cwiseAbs().maxCoeff(),
          z.u.row(1).cwiseAbs().maxCoeff()};
}

/// An update that cannot produce a plan ends the run with the reason and the horizon it started
/// from. A converged QP keeps |β| ≤ β_max < π at the nodes; after a QP stopped at its iteration limit
/// they can leave the chain's range, and with unbounded inputs the next plans sit where the
/// prediction's RK4 step is unstable and the nodes grow until the QP's arithmetic overflows
/// (docs/baselines.md §5, "limits off"): then the prediction diverged.
[[noreturn]] void update_failed(const HorizonSize& h, const IterationStats& previous, const std::string& cause) {
  char what[400];
  std::snprintf(what, sizeof what,
                "nmpc: %s: %s (the horizon before the update: max|beta| %.3g rad and max|s| %.3g over the nodes, plan "
                "max|omega_0| %.3g rad/s, max|v_0| %.3g m/s; the previous QP %s after %d iterations)",
                h.beta > std::numbers::pi || !std::isfinite(h.nodes) ? "the prediction diverged" : "the update failed",
                cause.c_str(), h.beta, h.nodes, h.omega, h.v, previous.qp_converged ? "converged" : "not converged",
                previous.qp_iterations);
  throw std::runtime_error(what);
}

}  // namespace

/// The robust start's line search found no α (sqp.hpp): the update went on with the steps before
/// it. Counted in the state; the first of a run is a notice (one key: later ones are dropped).
void NmpcController::note_line_search_failure(State& s, double t) const {
  ++s.line_search_failures;
  if (notices_ == nullptr) return;
  char text[300];
  std::snprintf(text, sizeof text,
                "nmpc: the robust start's line search found no step at the update of t = %.6g s (no alpha >= 2^-10 "
                "met Armijo's condition on the l1 merit; the update kept the steps before it); noted once per run "
                "(docs/baselines.md section 3, the robust start)",
                t);
  notices_->emit("nmpc.line_search_failed", text);
}

Input NmpcController::step(State& s, double t, const Vector& q, const FullReference& ref) const {
  if (s.started && t < s.next_update - 1e-9 * p_.update_period) return s.held;
  const double dt_prev = s.started ? t - s.t_applied : std::numeric_limits<double>::infinity();
  s.z = s.started ? ocp_.shifted(s.z, t, ref, s.terminal) : ocp_.initial_guess(t, q, ref, s.terminal);
  const HorizonSize before = size_of(s.z, model().trailers());
  const IterationStats previous = s.last;
  try {
    s.last = p_.solver ? p_.solver->solve(ocp_, s.z, q, s.held, dt_prev, s.solver_memory)
                       : ocp_.iterate(s.z, q, s.held, dt_prev, p_.qp);
  } catch (const std::runtime_error& e) {
    update_failed(before, previous, e.what());
  }
  if (!s.z.u.col(0).allFinite())
    update_failed(before, previous, "the plan's first input is not finite (its QP " +
                                        std::string(s.last.qp_converged ? "converged" : "not converged") + " after " +
                                        std::to_string(s.last.qp_iterations) + " iterations)");
  if (s.last.line_search_failed) note_line_search_failure(s, t);
  s.held = s.z.u.col(0);
  s.t_applied = t;
  s.next_update = t + p_.update_period;
  s.started = true;
  ++s.updates;
  s.qp_iterations += s.last.qp_iterations;
  return s.held;
}

}  // namespace ntrailer::baselines
