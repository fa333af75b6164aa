// The NMPC baseline as a sampled controller: a real-time iteration (one Gauss–Newton SQP step of
// the Ocp, warm-started from the previous horizon shifted in time) every update period, its first
// input held in between (multi-rate: e.g. 20 ms updates inside the 1 ms loop). The object is
// immutable; a run's horizon, held input and counters live in NmpcController::State. What the user
// should know but that does not end the run (the robust start's failed line search) goes to the
// run's notices (ntrailer/run_notices.hpp), when the controller was given them.
#pragma once

#include <any>
#include <memory>

#include "nmpc/ocp.hpp"
#include "ntrailer/run_notices.hpp"

namespace ntrailer::baselines {

/// What one update does to the shifted horizon: by default one real-time iteration; the Ipopt
/// path (ipopt_ocp.hpp) solves it to convergence. `memory`: the solver's per-run state (e.g. the
/// multipliers it warm-starts from).
class HorizonSolver {
 public:
  virtual ~HorizonSolver() = default;
  virtual IterationStats solve(const Ocp& ocp, Trajectory& z, const Vector& q, const Input& u_prev, double dt_prev,
                               std::any& memory) const = 0;
};

struct NmpcParameters {
  OcpParameters ocp;
  double update_period = 0.02;  // [s]: the RTI runs every 20 ms inside the 1 ms loop, its input held
  QpOptions qp;
  std::shared_ptr<const HorizonSolver> solver;  // none: the real-time iteration
};

class NmpcController {
 public:
  /// `model`: the prediction model (from the lengths alone: the standard N-trailer). `notices`: the
  /// run's notice channel (ControllerContext::notices; it outlives the controller; null: none).
  NmpcController(FullModel model, NmpcParameters p, RunNotices* notices = nullptr);

  struct State {
    bool started = false;
    double next_update = 0.0;
    double t_applied = 0.0;  // when `held` was computed
    Trajectory z;            // the current horizon (after the last iteration)
    StageCache terminal;     // the terminal LQ recursion's stages
    Input held = Input::Zero();
    long updates = 0;
    long qp_iterations = 0;  // summed over the updates
    long line_search_failures = 0;  // updates whose line search found no step (the first is a notice)
    IterationStats last;
    std::any solver_memory;
  };
  State make_state() const { return {}; }
  void reset(State& s) const { s = State{}; }

  Input step(State& s, double t, const Vector& q, const FullReference& ref) const;

  const Ocp& ocp() const { return ocp_; }
  const FullModel& model() const { return ocp_.model(); }
  const NmpcParameters& parameters() const { return p_; }

 private:
  void note_line_search_failure(State& s, double t) const;

  Ocp ocp_;
  NmpcParameters p_;
  RunNotices* notices_ = nullptr;
};

}  // namespace ntrailer::baselines
