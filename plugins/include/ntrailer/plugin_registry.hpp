// Finds, checks (file, then handshake), loads (Boost.DLL, RTLD_NOW) and instantiates plugins of
// any kind. Search order: extra paths given by the caller (CLI --plugin-path, config plugin_path),
// then the NTRAILER_PLUGIN_PATH environment variable, then the plugin folder next to the core
// library (build tree or install tree). A folder that cannot be searched is skipped with a warning.
// Every object handed out keeps its library loaded.
// A registry is an ordinary object (no global state): one per application or per test.
//
//   auto p = registry.load<Tracker>("vfo");                       // libntrailer_tracker_vfo.so
//   std::shared_ptr<Tracker> t = PluginRegistry::make<Tracker>(p, resolve_parameters(...));
//   if (auto* c = PluginRegistry::capability<OuterLawCapability>(*p)) c->realise(law);
#pragma once

#include <boost/dll/shared_library.hpp>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ntrailer/error.hpp"
#include "ntrailer/kinds/estimator.hpp"  // the built-in kinds, for convenience
#include "ntrailer/kinds/tracker.hpp"
#include "ntrailer/plugin_api.hpp"

namespace ntrailer {

struct LoadedPlugin {
  std::filesystem::path file;
  boost::dll::shared_library library;
  const PluginDescriptor* descriptor = nullptr;
};

/// A file on the search path that is not a usable plugin, and why.
struct PluginProblem {
  std::filesystem::path file;
  std::string reason;
};

/// What discover() found: the good plugins (first one wins per kind and name), and every
/// problem (bad files, folders that cannot be read), in search order.
struct PluginDiscovery {
  std::vector<std::shared_ptr<const LoadedPlugin>> plugins;
  std::vector<PluginProblem> problems;
};

class PluginRegistry {
 public:
  using Warn = std::function<void(const std::string&)>;
  /// `warn` receives "skipped folder ..." messages (default: "ntrailer: warning: ..." on stderr).
  explicit PluginRegistry(std::vector<std::filesystem::path> extra_paths = {}, Warn warn = {});

  /// The folders searched, in order.
  const std::vector<std::filesystem::path>& search_path() const { return path_; }
  /// The plugin folder of this build/installation (next to libntrailer_core).
  static std::filesystem::path builtin_folder();

  /// Loads (once) the plugin of kind I named `name`; throws PluginError listing every path tried.
  /// The search path is searched once per kind and name: later calls return the same plugin.
  template <class I>
  std::shared_ptr<const LoadedPlugin> load(const std::string& name) {
    return load(kind_of<I>(), name);
  }
  std::shared_ptr<const LoadedPlugin> load(const PluginKindId& kind, const std::string& name);
  /// Loads a library by explicit file path (conformance tests); any kind.
  std::shared_ptr<const LoadedPlugin> load_file(const std::filesystem::path& file);
  /// Every plugin library found on the search path, and every file or folder that failed.
  PluginDiscovery discover();

  /// A new object of kind I from plugin `p` (its library stays loaded while the object lives).
  template <class I>
  static std::shared_ptr<I> make(const std::shared_ptr<const LoadedPlugin>& p, const ParameterValues& v) {
    using Kind = PluginKindTraits<I>;
    check_kind(*p, kind_of<I>(), Kind::layout());
    I* raw = static_cast<I*>(p->descriptor->make(v));
    std::shared_ptr<I> obj(raw, [keep = p](I* x) { delete x; });  // library outlives object
    Kind::check(*obj, p->descriptor->name);
    return obj;
  }
  /// The plugin's capability C (by C::kInterface), or nullptr if it declares none; throws
  /// PluginError if it declares C with another layout.
  template <class C>
  static const C* capability(const LoadedPlugin& p) {
    const Capability* c = find_capability(p, C::kInterface, C::layout());
    return c ? static_cast<const C*>(c->entry) : nullptr;
  }

  /// Throws PluginError unless `p` implements `kind` with `layout`.
  static void check_kind(const LoadedPlugin& p, const PluginKindId& kind, const InterfaceLayout& layout);

 private:
  static const Capability* find_capability(const LoadedPlugin& p, const std::string& interface,
                                           const InterfaceLayout& layout);
  std::vector<std::filesystem::path> path_;
  Warn warn_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const LoadedPlugin>> loaded_;  // by canonical file
  std::map<std::string, std::shared_ptr<const LoadedPlugin>> found_;   // by plugin file name: load()'s result
};

}  // namespace ntrailer
