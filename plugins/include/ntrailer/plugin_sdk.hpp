// The kind-independent half of the plugin author's SDK: the descriptor of a plugin class and the
// macro that exports the two entry points. Each kind's header (ntrailer/kinds/*.hpp) builds its
// CRTP base and its one-line macro on this; a plugin author includes <ntrailer/sdk.hpp>.
//
// A plugin class P of kind I (an interface with PluginKindTraits<I>) declares
//   static constexpr const char* kName, kVersion, kDescription, kCitation;
//   static std::vector<ParameterSpec> parameters();
//   explicit P(const ParameterValues&);
// and optionally
//   static std::vector<Capability> capabilities();   // e.g. {outer_law_capability<P>()}
// and ends its file with NTRAILER_PLUGIN(I, P) (or the kind's own macro, e.g. NTRAILER_TRACKER(P)).
#pragma once

#include <boost/dll/alias.hpp>
#include <memory>
#include <type_traits>

#include "ntrailer/plugin_api.hpp"

namespace ntrailer {

template <class Interface, class P>
PluginDescriptor describe_plugin() {
  static_assert(std::is_base_of_v<Interface, P>, "the plugin class must implement the kind's interface");
  using Kind = PluginKindTraits<Interface>;
  PluginDescriptor d;
  d.name = P::kName;
  d.version = P::kVersion;
  d.description = P::kDescription;
  d.citation = P::kCitation;
  d.parameters = P::parameters();
  d.kind = Kind::kKind;
  d.interface = Kind::kInterface;
  d.interface_layout = Kind::layout();
  d.make = [](const ParameterValues& v) -> void* { return static_cast<Interface*>(new P(v)); };
  if constexpr (requires { P::capabilities(); }) d.capabilities = P::capabilities();
  return d;
}

}  // namespace ntrailer

/// Exports the handshake and the descriptor of plugin class `Class` of kind `Interface`.
#define NTRAILER_PLUGIN(Interface, Class)                                                          \
  namespace ntrailer_plugin_entry {                                                                \
  ::ntrailer::PluginAbi abi() { return ::ntrailer::current_abi(); }                                \
  const ::ntrailer::PluginDescriptor& descriptor() {                                               \
    static const ::ntrailer::PluginDescriptor d = ::ntrailer::describe_plugin<Interface, Class>(); \
    return d;                                                                                      \
  }                                                                                                \
  }                                                                                                \
  BOOST_DLL_ALIAS_SECTIONED(ntrailer_plugin_entry::abi, ntrailer_plugin_abi, ntrailer)             \
  BOOST_DLL_ALIAS_SECTIONED(ntrailer_plugin_entry::descriptor, ntrailer_plugin_descriptor, ntrailer)
