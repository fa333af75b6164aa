// The kind-independent conformance checks (tests/conformance/common_checks.hpp) run on the toy
// kind: a new kind's suite starts from them and adds its own checks, here one.
#include <cstdio>

#include "common_checks.hpp"
#include "greeter.hpp"

namespace {
void exercise(const toy::Greeter& g) {
  if (g.greet("you").find("you") == std::string::npos) throw std::runtime_error("the greeting forgets whom it greets");
}
}  // namespace

TEST(Greeter, GreetsWhomItIsAskedTo) {
  REQUIRE_PLUGIN();
  const auto g = ntrailer::PluginRegistry::make<toy::Greeter>(
      ntrailer::conformance::plugin(), ntrailer::resolve_parameters(ntrailer::conformance::specs(), {}, "greeter"));
  EXPECT_NE(g->greet("ada").find("ada"), std::string::npos);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (!ntrailer::conformance::parse_common_argument(a, [&] { return std::string(i + 1 < argc ? argv[++i] : ""); })) {
      std::fprintf(stderr, "toy_conformance: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (!ntrailer::conformance::load_subject(ntrailer::conformance::subject_of<toy::Greeter>(exercise), argv[0])) return 2;
  return RUN_ALL_TESTS();
}
