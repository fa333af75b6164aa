// A toy third plugin kind, "greeter", defined entirely in the test tree: what adding a kind takes.
// 1. an interface class (here Greeter);
// 2. PluginKindTraits<Greeter>: the file-name kind, the interface name and version, the layout of
//    what crosses the boundary (the kind's handshake entry), and a check of a new object;
// 3. a one-line macro for plugin authors, on top of NTRAILER_PLUGIN.
// Nothing in plugins/, core/ or the tracker and estimator kinds changes.
#pragma once

#include <boost/config.hpp>
#include <string>

#include "ntrailer/error.hpp"
#include "ntrailer/plugin_sdk.hpp"

namespace toy {

class BOOST_SYMBOL_VISIBLE Greeter {
 public:
  virtual ~Greeter() = default;
  virtual std::string greet(const std::string& who) const = 0;
};

}  // namespace toy

template <>
struct ntrailer::PluginKindTraits<toy::Greeter> {
  static constexpr const char* kKind = "greeter";
  static constexpr const char* kInterface = "ntrailer.test.greeter/1";
  static InterfaceLayout layout() { return {sizeof(std::string)}; }
  static void check(const toy::Greeter& g, const std::string& name) {
    if (g.greet("").empty()) throw PluginError("greeter '" + name + "' greets nobody with nothing");
  }
};

#define TOY_GREETER(Class) NTRAILER_PLUGIN(::toy::Greeter, Class)
