// The adapter from a baseline law (tvlqr, nmpc: `Law::State`, `make_state()`, `reset()`,
// `step(State&, t, q, FullReference&) -> (ω_0, v_0)`) to the sampled Controller interface: the
// law's per-run state inside a ControllerState, the reference previewed from an owned copy over
// the run's horizon plus the law's look-ahead, the joint set-points β_t logged as β_d, and the
// wall time of every step kept for controller_step_median_s / controller_step_max_s.
#pragma once

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "ntrailer/baselines/full_reference.hpp"
#include "ntrailer/baselines/local_loop.hpp"
#include "ntrailer/controller.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/kinds/controller.hpp"

namespace ntrailer::baselines {

template <class Law>
class BaselineController final : public Controller {
 public:
  /// `name`: the plugin's (named by its failures); `lookahead`: how far beyond t the law queries
  /// the reference [s].
  BaselineController(const char* name, Law law, const ControllerContext& c, double lookahead)
      : name_(name),
        law_(std::move(law)),
        h_(c.sample_period),
        ref_(FullReference::extended(*c.reference, c.lengths, c.horizon + lookahead + 1.0,
                                     law_.model().hitch_offsets())) {
    notify_jumps(c);
  }

  struct State final : ControllerState {
    State(typename Law::State s, int N) : ControllerState(0), law(std::move(s)), beta_t(N) {}
    std::unique_ptr<ControllerState> clone() const override { return std::make_unique<State>(*this); }
    typename Law::State law;
    std::vector<double> beta_t;  // β_t at the last sample (the joint set-points)
  };

  int trailers() const override { return law_.model().trailers(); }
  double sample_period() const override { return h_; }
  const StateLayout& discrete_layout() const override { return layout_; }
  std::unique_ptr<ControllerState> make_state() const override {
    return std::make_unique<State>(law_.make_state(), trailers());
  }
  void reset(ControllerState& s) const override {
    auto& st = static_cast<State&>(s);
    law_.reset(st.law);
  }
  /// Throws PluginFailure (the plugin's name, the reason) on a measurement of the wrong size or
  /// with a non-finite entry, and when the law throws.
  ControlOutput step(ControllerState& s, const ControllerInput& in) const override {
    auto& st = static_cast<State&>(s);
    const Input u = call_plugin(name_, 0, [&] {
      if (static_cast<int>(in.q.size()) != trailers() + 3)
        throw std::invalid_argument("the measurement has " + std::to_string(in.q.size()) + " entries, not N + 3 = " +
                                    std::to_string(trailers() + 3));
      const Vector q = Eigen::Map<const Vector>(in.q.data(), static_cast<Eigen::Index>(in.q.size()));
      if (!q.allFinite()) throw std::invalid_argument("the measurement is not finite");
      return law_.step(st.law, in.t, q, ref_);
    });
    const ReferencePoint r = ref_.at(in.t);
    for (int i = 0; i < trailers(); ++i) st.beta_t[i] = r.q[i];
    return {u[0], u[1]};
  }
  std::span<const double> beta_desired(const ControllerState& s) const override {
    return static_cast<const State&>(s).beta_t;
  }

  const Law& law() const { return law_; }

 private:
  /// One notice per cusp where the off-axle β_t jumps between two gear segments (each segment is
  /// integrated in its own stable direction, off_axle_reference.hpp).
  void notify_jumps(const ControllerContext& c) const {
    if (!ref_.chain()) return;
    for (const OffAxleChainReference::Jump& j : ref_.chain()->jumps()) {
      char text[200], key[64];
      std::snprintf(text, sizeof text, "off-axle reference: beta_t jumps by %.3g rad at the cusp t = %.6f s (each gear "
                    "segment integrated in its own stable direction)", j.size(), j.t);
      std::snprintf(key, sizeof key, "off_axle_reference.jump@%.6f", j.t);
      notify(c, key, text);
    }
  }

  std::string name_;
  Law law_;
  double h_;
  FullReference ref_;
  StateLayout layout_;
};

/// The context checks every baseline shares.
inline void check_context(const ControllerContext& c, const char* name) {
  if (c.reference == nullptr || c.lengths.empty() || !(c.sample_period > 0.0))
    throw std::invalid_argument(std::string(name) + ": a reference, N >= 1 lengths and a sample period > 0 are needed");
}

}  // namespace ntrailer::baselines
