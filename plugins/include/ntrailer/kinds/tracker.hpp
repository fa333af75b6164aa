// Plugin kind "tracker" (the LTPT, core/include/ntrailer/tracker.hpp), interface
// "ntrailer.tracker/2". A tracker author writes one class with
//   static constexpr const char* kName, kVersion, kDescription, kCitation;
//   static std::vector<ParameterSpec> parameters();
//   explicit MyTracker(const ParameterValues&);
//   template <class T> TrackerOutput<T> law(const TrackerInput<T>&, TrackerContext<T>&) const;
// derives from TrackerPlugin<MyTracker>, and ends the file with NTRAILER_TRACKER(MyTracker).
// The CRTP base turns the single templated law into the double and Jet virtuals.
#pragma once

#include <string>

#include "ntrailer/error.hpp"
#include "ntrailer/lane_tracker.hpp"
#include "ntrailer/plugin_sdk.hpp"
#include "ntrailer/tracker.hpp"

namespace ntrailer {

template <>
struct PluginKindTraits<Tracker> {
  static constexpr const char* kKind = "tracker";
  /// Bump the number when Tracker's virtual functions change (2: signal_names, TrackerContext signals).
  static constexpr const char* kInterface = "ntrailer.tracker/2";
  /// What crosses the boundary: the inputs, outputs and contexts on double and Jet.
  static InterfaceLayout layout() {
    return {sizeof(TrackerInput<double>),  sizeof(TrackerInput<Jet>),   sizeof(TrackerOutput<double>),
            sizeof(TrackerOutput<Jet>),    sizeof(TrackerContext<double>), sizeof(TrackerContext<Jet>),
            sizeof(Atan2cMemory),          sizeof(Jet),                  static_cast<std::uint32_t>(Jet::kMaxOrder)};
  }
  /// Sizes the controller allocates from: a negative one is a broken plugin.
  static void check(const Tracker& t, const std::string& name) {
    if (t.state_size() < 0 || t.memory_size() < 0)
      throw PluginError("tracker '" + name + "' declares state_size " + std::to_string(t.state_size()) +
                        " and memory_size " + std::to_string(t.memory_size()) + ": sizes must be >= 0");
  }
};

template <class Derived>
class TrackerPlugin : public Tracker {
 public:
  TrackerOutput<double> evaluate(const TrackerInput<double>& in, TrackerContext<double>& ctx) const final {
    return static_cast<const Derived&>(*this).law(in, ctx);
  }
  TrackerOutput<Jet> evaluate(const TrackerInput<Jet>& in, TrackerContext<Jet>& ctx) const final {
    return static_cast<const Derived&>(*this).law(in, ctx);
  }
};

/// TrackerPlugin with the lane evaluation (lane_tracker.hpp): for a law that compiles on Lane4.
template <class Derived>
class LaneTrackerPlugin : public TrackerPlugin<Derived>, public LaneTracker {
 public:
  void evaluate_lanes(const TrackerInput<Lane4>& in, TrackerContext<Lane4>& ctx, TrackerOutput<Lane4>& out) const final {
    out = static_cast<const Derived&>(*this).law(in, ctx);
  }
};

}  // namespace ntrailer

#define NTRAILER_TRACKER(Class) NTRAILER_PLUGIN(::ntrailer::Tracker, Class)
