// The plugin author's header. A tracker author writes one class with
//   static constexpr const char* kName, kVersion, kDescription, kCitation;
//   static std::vector<ParameterSpec> parameters();
//   explicit MyTracker(const ParameterValues&);
//   template <class T> TrackerOutput<T> law(const TrackerInput<T>&, TrackerContext<T>&) const;
// derives from TrackerPlugin<MyTracker>, and ends the file with NTRAILER_TRACKER(MyTracker).
// The CRTP base turns the single templated law into the double and Jet virtuals.
// Estimators likewise: EstimatorPlugin<E>,
// `EstimatorOutput estimate(std::span<double>, const EstimatorInput&) const` (the value and whether it
// is the exact Lie derivative), and NTRAILER_ESTIMATOR(E). Either kind may override signal_names()
// and publish them (TrackerContext::signal, EstimatorInput::signals) for the time series.
#pragma once

#include <boost/dll/alias.hpp>
#include <memory>
#include <type_traits>

#include "ntrailer/plugin_api.hpp"

namespace ntrailer {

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

template <class Derived>
class EstimatorPlugin : public BetaDotEstimator {};

template <class P>
PluginDescriptor describe_plugin() {
  PluginDescriptor d;
  d.kind = std::is_base_of_v<Tracker, P> ? PluginKind::Tracker : PluginKind::Estimator;
  d.name = P::kName;
  d.version = P::kVersion;
  d.description = P::kDescription;
  d.citation = P::kCitation;
  d.parameters = P::parameters();
  if constexpr (std::is_base_of_v<Tracker, P>)
    d.make_tracker = [](const ParameterValues& v) -> std::unique_ptr<Tracker> { return std::make_unique<P>(v); };
  else
    d.make_estimator = [](const ParameterValues& v) -> std::unique_ptr<BetaDotEstimator> { return std::make_unique<P>(v); };
  return d;
}

}  // namespace ntrailer

#define NTRAILER_DETAIL_PLUGIN(Class)                                                         \
  namespace ntrailer_plugin_entry {                                                                 \
  ::ntrailer::PluginAbi abi() { return ::ntrailer::current_abi(); }                                 \
  const ::ntrailer::PluginDescriptor& descriptor() {                                                \
    static const ::ntrailer::PluginDescriptor d = ::ntrailer::describe_plugin<Class>();         \
    return d;                                                                                       \
  }                                                                                                 \
  }                                                                                                 \
  BOOST_DLL_ALIAS_SECTIONED(ntrailer_plugin_entry::abi, ntrailer_plugin_abi, ntrailer)              \
  BOOST_DLL_ALIAS_SECTIONED(ntrailer_plugin_entry::descriptor, ntrailer_plugin_descriptor, ntrailer)

#define NTRAILER_TRACKER(Class)                                                            \
  static_assert(std::is_base_of_v<::ntrailer::Tracker, Class>, "NTRAILER_TRACKER needs a Tracker"); \
  NTRAILER_DETAIL_PLUGIN(Class)
#define NTRAILER_ESTIMATOR(Class)                                                                             \
  static_assert(std::is_base_of_v<::ntrailer::BetaDotEstimator, Class>, "NTRAILER_ESTIMATOR needs an estimator"); \
  NTRAILER_DETAIL_PLUGIN(Class)
