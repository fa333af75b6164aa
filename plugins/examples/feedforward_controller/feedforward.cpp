// The feed-forward of the feasible reference alone — an example of an out-of-tree whole-vehicle
// controller (kind `controller`, ntrailer/kinds/controller.hpp), the smallest that passes the
// controller conformance suite. By flatness (docs/mathematics.md §7) the tractor inputs that keep
// the vehicle on q_t are u_t = (ω_t0, v_t0) of feasible_configuration; held over a sample, their
// mean over [t, t + h) is u_t(t + h/2) to O(h²). No feedback: off the reference it does not
// converge (a template, not a tracker).
#include <cmath>
#include <memory>
#include <ntrailer/error.hpp>
#include <ntrailer/feasible_reference.hpp>
#include <ntrailer/kinds/controller.hpp>
#include <ntrailer/sdk.hpp>
#include <stdexcept>
#include <string>

namespace {

using namespace ntrailer;

struct NoState final : ControllerState {
  NoState() : ControllerState(0) {}
  std::unique_ptr<ControllerState> clone() const override { return std::make_unique<NoState>(*this); }
};

class FeedForwardController final : public Controller {
 public:
  FeedForwardController(const ControllerContext& c) : lengths_(c.lengths), h_(c.sample_period), ref_(*c.reference) {}
  int trailers() const override { return static_cast<int>(lengths_.size()); }
  double sample_period() const override { return h_; }
  const StateLayout& discrete_layout() const override { return layout_; }
  std::unique_ptr<ControllerState> make_state() const override { return std::make_unique<NoState>(); }
  void reset(ControllerState&) const override {}
  ControlOutput step(ControllerState&, const ControllerInput& in) const override {
    return call_plugin("feedforward", 0, [&] {
      if (static_cast<int>(in.q.size()) != trailers() + 3) throw std::invalid_argument("the measurement is not N + 3 long");
      for (double x : in.q)
        if (!std::isfinite(x)) throw std::invalid_argument("the measurement is not finite");
      const FeasibleConfiguration f = feasible_configuration(ref_, lengths_, in.t + h_ / 2);
      return ControlOutput{f.omega[0], f.v[0]};
    });
  }

 private:
  std::vector<double> lengths_;
  double h_;
  const Reference& ref_;
  StateLayout layout_;
};

class FeedForward final : public ControllerFactory {
 public:
  static constexpr const char* kName = "feedforward";
  static constexpr const char* kVersion = "0.1.0";
  static constexpr const char* kDescription = "the feasible reference's tractor inputs, no feedback (example)";
  static constexpr const char* kCitation = "docs/mathematics.md §7 (flatness)";
  static std::vector<ParameterSpec> parameters() { return {}; }
  explicit FeedForward(const ParameterValues&) {}
  std::unique_ptr<Controller> make(const ControllerContext& c) const override {
    if (c.reference == nullptr || c.lengths.empty() || !(c.sample_period > 0.0))
      throw std::invalid_argument("feedforward: a reference, N >= 1 lengths and a sample period > 0 are needed");
    return std::make_unique<FeedForwardController>(c);
  }
};

}  // namespace

NTRAILER_CONTROLLER(FeedForward)
