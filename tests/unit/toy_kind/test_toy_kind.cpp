// The toy kind "greeter" (greeter.hpp) loaded through the same registry as trackers and
// estimators, beside them, without any change to their code.
#include <gtest/gtest.h>

#include <algorithm>

#include "greeter.hpp"
#include "ntrailer/plugin_registry.hpp"

using namespace ntrailer;

TEST(ToyKind, LoadsAndMakesThroughTheRegistry) {
  PluginRegistry reg({NTRAILER_TOY_PLUGIN_DIR});
  const auto p = reg.load<toy::Greeter>("hello");
  EXPECT_EQ(p->file.filename(), "libntrailer_greeter_hello.so");
  EXPECT_EQ(p->descriptor->interface, "ntrailer.test.greeter/1");
  EXPECT_EQ(p->descriptor->kind, "greeter");
  const auto g = PluginRegistry::make<toy::Greeter>(p, resolve_parameters(p->descriptor->parameters,
                                                                          {{"language", std::string("fr")},
                                                                           {"repeat", 2L}}, "greeter.hello"));
  EXPECT_EQ(g->greet("monde"), "bonjour bonjour monde");
  // The built-in kinds are untouched and found on the same search path.
  EXPECT_EQ(reg.load<Tracker>("vfo")->descriptor->kind, "tracker");
}

TEST(ToyKind, KindsDoNotMix) {
  PluginRegistry reg({NTRAILER_TOY_PLUGIN_DIR});
  EXPECT_THROW(reg.load<Tracker>("hello"), PluginError);  // no libntrailer_tracker_hello.so
  EXPECT_THROW(PluginRegistry::make<toy::Greeter>(reg.load<Tracker>("vfo"), {}), PluginError);
  EXPECT_THROW(PluginRegistry::make<Tracker>(reg.load<toy::Greeter>("hello"), {}), PluginError);
}

TEST(ToyKind, DiscoveredBesideTheBuiltInKinds) {
  PluginRegistry reg({NTRAILER_TOY_PLUGIN_DIR});
  const PluginDiscovery d = reg.discover();
  EXPECT_TRUE(d.problems.empty());
  std::vector<std::string> kinds;
  for (const auto& p : d.plugins) kinds.push_back(p->descriptor->kind + "/" + p->descriptor->name);
  for (const std::string k : {"greeter/hello", "tracker/vfo", "estimator/levant"})
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), k), kinds.end()) << k;
}
