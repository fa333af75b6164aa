// What makes a shared library an ntrailer plugin, for every kind of plugin alike. Two exported
// entries found by Boost.DLL alias, placed in the "ntrailer" section:
//  - ntrailer_plugin_abi:        PluginAbi() — the general handshake, read before anything else;
//  - ntrailer_plugin_descriptor: const PluginDescriptor&() — self-description and factory.
// Nothing here names a kind. A kind (tracker, estimator, ...) is an interface class I with a
// specialisation of PluginKindTraits<I> (ntrailer/kinds/*.hpp): its interface name
// ("ntrailer.tracker/2"), its file-name kind ("tracker") and its own handshake entry (the layout
// of what crosses the boundary for that kind). The descriptor carries the kind's interface name
// and layout as the plugin was built, and an opaque factory whose objects are I*: adding a kind
// adds a header, it changes neither this file nor the other kinds.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ntrailer/parameters.hpp"

namespace ntrailer {

/// Bumped whenever PluginDescriptor, ParameterSpec or Capability change layout (3: table parameters),
/// not when a kind changes: a kind has its own version in its interface name and its own layout
/// handshake.
inline constexpr std::uint32_t kPluginApiVersion = 3;

struct PluginAbi {
  std::uint32_t api_version;
  std::uint32_t descriptor_size;
  std::uint32_t descriptor_align;
};

/// The layout of what one interface passes across the library boundary (sizes of its argument
/// types, Jet order, ...), compared by the loader before any object of the kind is made.
using InterfaceLayout = std::vector<std::uint32_t>;

/// An optional capability of a plugin, found by its interface name (e.g. the design command's
/// "ntrailer.tracker.outer_law/1"): `entry` points to a static table of the capability's type.
struct Capability {
  std::string interface;
  InterfaceLayout layout;
  const void* entry = nullptr;
};

/// The capability entry of a static table `t` of capability type C (C::kInterface, C::layout()).
template <class C>
Capability provide_capability(const C& t) {
  return {C::kInterface, C::layout(), &t};
}

struct PluginDescriptor {
  // Identity, the same for every kind.
  std::string name;         // as written in YAML: tracker: {plugin: vfo}
  std::string version;      // the plugin's own version
  std::string description;  // one line
  std::string citation;     // where the law comes from
  std::vector<ParameterSpec> parameters;
  // The kind: what the factory's objects implement.
  std::string kind;               // "tracker": the file is libntrailer_<kind>_<name>.so
  std::string interface;          // "ntrailer.tracker/2"
  InterfaceLayout interface_layout;  // PluginKindTraits<I>::layout() as the plugin was compiled
  /// Opaque factory: a new I* (I the kind's interface) cast to void*, owned by the caller.
  std::function<void*(const ParameterValues&)> make;
  std::vector<Capability> capabilities;
};

/// The handshake values of the code being compiled (core and plugin compare theirs).
constexpr PluginAbi current_abi() {
  return {kPluginApiVersion, static_cast<std::uint32_t>(sizeof(PluginDescriptor)),
          static_cast<std::uint32_t>(alignof(PluginDescriptor))};
}

/// Every plugin kind specialises this for its interface class (see ntrailer/kinds/tracker.hpp):
///   static constexpr const char* kKind;       // file-name kind, [a-z0-9_]
///   static constexpr const char* kInterface;  // "ntrailer.<kind>/<version>"
///   static InterfaceLayout layout();          // the kind's handshake entry
///   static void check(const I&, const std::string& name);  // throws PluginError on a bad object
template <class Interface>
struct PluginKindTraits;

/// A kind as the loader sees it (no type).
struct PluginKindId {
  std::string kind;       // "tracker"
  std::string interface;  // "ntrailer.tracker/2"
};
template <class Interface>
PluginKindId kind_of() {
  return {PluginKindTraits<Interface>::kKind, PluginKindTraits<Interface>::kInterface};
}
inline const char* to_string(const PluginKindId& k) { return k.kind.c_str(); }

/// True if `name` is a plugin (or kind) name: non-empty, only a-z, 0-9 and '_'.
bool valid_plugin_name(const std::string& name);

/// File name of a plugin library: libntrailer_<kind>_<name>.so
std::string plugin_file_name(const std::string& kind, const std::string& name);
inline std::string plugin_file_name(const PluginKindId& kind, const std::string& name) {
  return plugin_file_name(kind.kind, name);
}

}  // namespace ntrailer
