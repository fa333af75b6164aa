// The robust start's parameters (nmpc/sqp.hpp) are validated with the config: a bad value is an
// InputError (exit 2) naming file:line:col and the key path.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "config.hpp"
#include "ntrailer/error.hpp"

namespace ntrailer {
namespace {

/// sim2-nmpc.yaml with `params` as the controller's parameters, written to a temporary file.
std::string nmpc_config_with(const std::string& params) {
  const std::string file = testing::TempDir() + "/nmpc_start_params.yaml";
  std::FILE* f = std::fopen(file.c_str(), "w");
  std::fprintf(f,
               "horizon: 1\nplant:\n  model: standard\n  lengths: [0.25, 0.25, 0.25]\n"
               "  initial: {beta: [0, 0, 0], theta: pi, x: 0, y: 0}\n"
               "reference:\n  omega: 0.15\n  v: -0.2\n  initial: {theta: pi/2, x: -1, y: 0}\n"
               "controller:\n  plugin: nmpc\n  sample_period: 0.001\n  params: {%s}\n",
               params.c_str());
  std::fclose(f);
  return file;
}

std::string refusal(const std::string& params) {
  const std::string file = nmpc_config_with(params);
  try {
    load_config(file, {}, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(NmpcStartParameters, BadValuesAreRefusedWithTheirKeyPath) {
  const std::string file = testing::TempDir() + "/nmpc_start_params.yaml";
  for (const auto& [params, message] :
       {std::pair{"start_iterations: 0", "controller.params.start_iterations: must be >= 1"},
        std::pair{"start_iterations: 101", "controller.params.start_iterations: must be <= 100"},
        std::pair{"start_tolerance: -1", "controller.params.start_tolerance: must be >= 0"},
        std::pair{"line_search: maybe", "controller.params.line_search: must be true or false"}}) {
    const std::string e = refusal(params);
    EXPECT_NE(e.find(file + ":13:"), std::string::npos) << e;  // file:the params line (13) and the value's column
    EXPECT_NE(e.find(message), std::string::npos) << e;
  }
}

TEST(NmpcStartParameters, TheRobustStartRuns) {
  const Config c = load_config(nmpc_config_with("start_iterations: 10, start_tolerance: 0.001, line_search: true"), {"horizon=0.2"}, {});
  EXPECT_EQ(c.controller_plugin.params.integer("start_iterations"), 10);
  EXPECT_TRUE(c.controller_plugin.params.boolean("line_search"));
  const RunSummary r = simulate(instantiate(c).loop());
  EXPECT_TRUE(r.ok()) << r.status;
  EXPECT_LE(r.max_abs_omega0, 2.0 * (1 + 1e-12));
}

}  // namespace
}  // namespace ntrailer
