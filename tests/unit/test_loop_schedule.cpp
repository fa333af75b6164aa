// The observers' declared hooks (LoopObserver::hooks()): LoopSchedule's lists at every sample
// against each cadence's own rule, and SampledLoop::run calling each hook exactly at its declared
// samples, in the observers' order (the signals at the log's samples: test_sampled_loop.cpp's
// Signals.LoggedWithNamesAndComputedOnlyWhenLogged).
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "config.hpp"
#include "ntrailer/sampled_loop.hpp"
#include "ntrailer/simulator.hpp"

using namespace ntrailer;

namespace {

const std::string kScheduleSim2 = std::string(NTRAILER_SOURCE_DIR) + "/configs/paper/sim2.yaml";

/// One hook call: the observer's id, 's' (on_sample) or 'c' (on_control), the sample.
using Call = std::tuple<int, char, long>;

/// Records its calls into a shared list; ends the run at sample `stop_at` (on_sample) if >= 0.
class ScheduleProbe final : public LoopObserver {
 public:
  ScheduleProbe(int id, LoopHooks hooks, std::vector<Call>& calls, long stop_at = -1)
      : id_(id), hooks_(hooks), calls_(calls), stop_at_(stop_at) {}
  LoopHooks hooks() const override { return hooks_; }
  std::optional<LoopStop> on_sample(const LoopState& s) override {
    calls_.emplace_back(id_, 's', s.k());
    if (s.k() == stop_at_) return LoopStop{Termination::Divergence, {}, "probe"};
    return std::nullopt;
  }
  std::optional<LoopStop> on_control(const LoopState& s) override {
    calls_.emplace_back(id_, 'c', s.k());
    return std::nullopt;
  }

 private:
  int id_;
  LoopHooks hooks_;
  std::vector<Call>& calls_;
  long stop_at_;
};

/// Cadences with two periods (4, 10), one that is also due at the last sample, one never.
std::vector<LoopHooks> mixed_hooks() {
  return {
      {},                                                                          // both at every sample
      {.sample = Cadence::every_nth(10), .control = Cadence::never()},             // a sampled metric
      {.sample = Cadence::never(), .control = Cadence::every_nth(4, true), .signals = true},  // a log
      {.sample = Cadence::every_nth(4), .control = Cadence::every_nth(10)},
      {.sample = Cadence::never(), .control = Cadence::never()},
  };
}

}  // namespace

TEST(LoopSchedule, ListsEachHookAtItsCadenceInOrder) {
  std::vector<Call> unused;
  std::vector<ScheduleProbe> probes;
  const std::vector<LoopHooks> hooks = mixed_hooks();
  for (std::size_t i = 0; i < hooks.size(); ++i) probes.emplace_back(int(i), hooks[i], unused);
  std::vector<LoopObserver*> observers;
  for (ScheduleProbe& p : probes) observers.push_back(&p);
  const long last = 23;  // not a multiple of 4 or 10: the log's extra sample
  LoopSchedule schedule(observers, last);
  for (long k = 0; k <= last; ++k) {
    const LoopSchedule::Due& due = schedule.at(k);
    std::vector<LoopObserver*> sample, control;
    bool signals = false;
    for (std::size_t i = 0; i < hooks.size(); ++i) {
      if (hooks[i].sample.due(k, last)) sample.push_back(observers[i]);
      if (hooks[i].control.due(k, last)) {
        control.push_back(observers[i]);
        signals = signals || hooks[i].signals;
      }
    }
    EXPECT_EQ(due.sample, sample) << "k = " << k;
    EXPECT_EQ(due.control, control) << "k = " << k;
    EXPECT_EQ(due.signals, signals) << "k = " << k;
  }
  EXPECT_EQ(schedule.at(last).control.size(), 2u);  // the log and the every-sample observer
  EXPECT_EQ(schedule.at(last + 2).control.size(), 1u);  // 25: neither a multiple of 4 nor of 10
}

TEST(LoopSchedule, RunCallsTheDeclaredHooksOnlyAndStops) {
  const Config c = load_config(kScheduleSim2, {"horizon=0.2"}, {});
  const RunSetup setup = instantiate(c);
  const NTrailerDynamics plant(*setup.plant);
  const SampledLoop loop(plant, *setup.reference, *setup.controller, LoopOptions{});
  const std::vector<LoopHooks> hooks = mixed_hooks();
  for (const long stop_at : {-1L, 20L}) {  // to the last sample 23; ended by observer 3 at 20
    std::vector<Call> calls;
    std::vector<ScheduleProbe> probes;
    for (std::size_t i = 0; i < hooks.size(); ++i)
      probes.emplace_back(int(i), hooks[i], calls, i == 3 ? stop_at : -1);
    std::vector<LoopObserver*> observers;
    for (ScheduleProbe& p : probes) observers.push_back(&p);
    LoopState s = loop.make_state(setup.q0);
    const long last = 23;
    const std::optional<LoopStop> stop = loop.run(s, last, observers);
    EXPECT_EQ(stop.has_value(), stop_at >= 0);
    std::vector<Call> want;  // every observer at every sample, in order, filtered by its cadence
    for (long k = 0; k <= (stop_at >= 0 ? stop_at : last); ++k) {
      for (std::size_t i = 0; i < hooks.size(); ++i)
        if (hooks[i].sample.due(k, last)) want.emplace_back(int(i), 's', k);
      if (k == stop_at) break;  // observer 3 ends it after its on_sample; observer 4 has none
      for (std::size_t i = 0; i < hooks.size(); ++i)
        if (hooks[i].control.due(k, last)) want.emplace_back(int(i), 'c', k);
    }
    EXPECT_EQ(calls, want) << "stop_at = " << stop_at;
  }
}
