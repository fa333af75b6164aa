#include "ntrailer/lane_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "ntrailer/lane_cascade.hpp"
#include "ntrailer/plant_lanes.hpp"
#include "ntrailer/step_clock.hpp"

namespace ntrailer {

std::string lane_obstacle(const ClosedLoop& loop) {
  if (!lanes::available()) return "the CPU has no AVX2 (or the library was built without the lane kernels)";
  if (!dynamic_cast<const StandardNTrailer*>(&loop.plant)) return "only the standard plant runs in lanes";
  if (loop.options.integrator != Integrator::Rk4) return "only the rk4 integrator runs in lanes";
  if (loop.actuator) return "plant.actuator has no lane version";
  const auto* cascade = dynamic_cast<const CascadeController*>(&loop.controller);
  if (!cascade) return "only the cascade controller runs in lanes";
  return LaneCascade::obstacle(*cascade);
}

/// The group of lanes: one LoopState and RunRecorder per lane (each lane's scalar view, which its
/// observers read), the lanes' interleaved configuration and the cascade's lane state.
class LaneLoop {
 public:
  explicit LaneLoop(std::span<const ClosedLoop> loops);
  std::vector<RunSummary> run();

 private:
  void observe_sample();
  void control();
  void hold();

  std::span<const ClosedLoop> loops_;
  const ClosedLoop& base_;
  const StandardNTrailer& plant_;
  const NTrailerDynamics dynamics_;
  const LaneCascade cascade_;
  std::vector<SampledLoop> sampled_;  // per lane: its noise
  double h_;
  long steps_;
  long k_ = 0;  // the lanes' sample (a stopped lane's LoopState keeps its own)
  std::vector<std::unique_ptr<RunRecorder>> recorders_;
  std::vector<LoopState> states_;
  std::vector<std::optional<LoopStop>> stops_;
  std::vector<bool> active_;
  std::vector<double> q_, measured_;  // lane-interleaved, (N + 3) · kLaneWidth
  LaneCascade::State cs_;
  ReferenceCursor cursor_;
  ReferenceSample<double> ref_;
  Lane4 omega0_{}, v0_{};
};

LaneLoop::LaneLoop(std::span<const ClosedLoop> loops)
    : loops_(loops),
      base_(loops.front()),
      plant_(dynamic_cast<const StandardNTrailer&>(base_.plant)),
      dynamics_(base_.plant),
      cascade_(dynamic_cast<const CascadeController&>(base_.controller)),
      h_(base_.controller.sample_period()),
      steps_(std::lround(base_.options.horizon / h_)) {
  const SimulationOptions& o = base_.options;
  const int n = plant_.state_size();
  q_.resize(std::size_t(n) * kLaneWidth);
  measured_.resize(q_.size());
  for (int l = 0; l < kLaneWidth; ++l) {  // lanes beyond the runs repeat run 0 (results dropped)
    const ClosedLoop& run = loops[l < int(loops.size()) ? l : 0];
    if (int(run.q0.size()) != n) throw std::invalid_argument("simulate_lanes: q0 must have N+3 entries");
    for (int j = 0; j < n; ++j) q_[j * kLaneWidth + l] = run.q0[j];
    if (l >= int(loops.size())) continue;
    sampled_.emplace_back(dynamics_, base_.reference, base_.controller,
                          LoopOptions{o.integrator, o.substeps, o.abs_tol, o.rel_tol, true, run.noise, std::nullopt});
    recorders_.push_back(std::make_unique<RunRecorder>(run, LogSink{}, h_, steps_));
    states_.push_back(sampled_.back().make_state(run.q0));
  }
  stops_.resize(loops.size());
  active_.assign(loops.size(), true);
  cs_ = cascade_.make_state();
}

void LaneLoop::observe_sample() {
  ref_ = base_.reference.sample(k_ * h_, cursor_);  // every lane's (the same clock)
  for (std::size_t l = 0; l < states_.size(); ++l) {
    if (!active_[l]) continue;
    sampled_[l].sample(states_[l], ref_);
    for (LoopObserver* o : recorders_[l]->observers())
      if ((stops_[l] = o->on_sample(states_[l]))) break;
    active_[l] = !stops_[l];
  }
}

void LaneLoop::control() {
  const int n = plant_.state_size();
  measured_ = q_;
  for (std::size_t l = 0; l < states_.size(); ++l) {
    if (!active_[l]) continue;
    const std::span<const double> m = sampled_[l].measure(states_[l]);
    for (int j = 0; j < n; ++j) measured_[j * kLaneWidth + l] = m[j];
  }
  const double t = k_ * h_;
  const std::uint64_t t0 = step_clock_ticks();
  try {
    cascade_.step(cs_, t, measured_, ref_, omega0_, v0_);
  } catch (const std::exception& e) {  // as SampledLoop::run: the run ends with the plugin's error
    LoopStop stop{Termination::PluginError, {}, "plugin error: " + std::string(e.what()) + at_time(t)};
    stop.detail.time = t;
    for (std::size_t l = 0; l < states_.size(); ++l)
      if (active_[l]) stops_[l] = stop;
    std::fill(active_.begin(), active_.end(), false);
    return;
  }
  const std::uint64_t ticks = step_clock_ticks() - t0;
  for (std::size_t l = 0; l < states_.size(); ++l) {
    if (!active_[l]) continue;
    LoopState& s = states_[l];
    s.commanded_ = s.u_ = {omega0_[l], v0_[l]};
    s.step_ticks_ = ticks;
    for (LoopObserver* o : recorders_[l]->observers())
      if ((stops_[l] = o->on_control(s))) break;
    active_[l] = !stops_[l];
  }
}

void LaneLoop::hold() {
  const int n = plant_.state_size();
  const double om[kLaneWidth] = {omega0_[0], omega0_[1], omega0_[2], omega0_[3]};
  const double v[kLaneWidth] = {v0_[0], v0_[1], v0_[2], v0_[3]};
  const int substeps = base_.options.substeps;
  lanes::rk4(plant_, q_, om, v, h_ / substeps, substeps);
  for (std::size_t l = 0; l < states_.size(); ++l) {
    LoopState& s = states_[l];
    if (!active_[l]) continue;
    for (int j = 0; j < n; ++j) s.q_[j] = q_[j * kLaneWidth + l];
    ++s.k_;
    s.t_ = s.k_ * h_;
  }
}

std::vector<RunSummary> LaneLoop::run() {
  // A stopped lane's LoopState stays at its last sample; the lanes move on while any is active.
  for (;; ++k_) {
    observe_sample();
    if (std::find(active_.begin(), active_.end(), true) == active_.end()) break;
    control();
    if (k_ == steps_ || std::find(active_.begin(), active_.end(), true) == active_.end()) break;
    hold();
  }
  std::vector<RunSummary> out;
  for (std::size_t l = 0; l < states_.size(); ++l) out.push_back(recorders_[l]->finish(states_[l], stops_[l]));
  return out;
}

std::vector<RunSummary> simulate_lanes(std::span<const ClosedLoop> loops) {
  if (loops.empty() || loops.size() > std::size_t(kLaneWidth))
    throw std::invalid_argument("simulate_lanes: 1 to " + std::to_string(kLaneWidth) + " runs expected");
  if (const std::string why = lane_obstacle(loops.front()); !why.empty())
    throw std::invalid_argument("simulate_lanes: " + why);
  const SimulationOptions& o = loops.front().options;
  if (o.sample_period != loops.front().controller.sample_period())
    throw std::invalid_argument("simulate: the options' sample period is not the controller's");
  return LaneLoop(loops).run();
}

}  // namespace ntrailer
