// The NMPC plugin's parameters are validated with the config: a bad value of the robust start's
// (nmpc/sqp.hpp), or a parameter set away from its default that the chosen solver does not read, is
// an InputError (exit 2) naming file:line:col and the key path; the robust start's failed line
// search is a notice of the run (summary.json's notices).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "config.hpp"
#include "ntrailer/error.hpp"

namespace ntrailer {
namespace {

/// A file of this test process under gtest's temp folder: ctest runs each test in its own process,
/// several at once, so a name shared by two tests would let one read the other's config.
std::string own_file(const std::string& stem) {
  return testing::TempDir() + "/" + stem + "_" + std::to_string(::getpid()) + ".yaml";
}

/// sim2-nmpc.yaml with `params` as the controller's parameters, written to a temporary file.
std::string nmpc_config_with(const std::string& params) {
  const std::string file = own_file("nmpc_start_params");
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

/// The InputError's message when the config (with `sets`) is loaded and its run built, else "accepted".
std::string refusal(const std::string& params, const std::vector<std::string>& sets = {}) {
  const std::string file = nmpc_config_with(params);
  try {
    instantiate(load_config(file, sets, {}));
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(NmpcStartParameters, BadValuesAreRefusedWithTheirKeyPath) {
  const std::string file = own_file("nmpc_start_params");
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
  EXPECT_TRUE(r.notices.empty());  // every line search found its step
}

/// The robust start's failed line search reaches the run's result (summary.json's notices): with
/// start_tolerance 0 the first update iterates until φ_μ no longer decreases (nmpc/sqp.hpp).
TEST(NmpcStartParameters, AFailedLineSearchIsInTheRunsNotices) {
  const Config c = load_config(nmpc_config_with("start_iterations: 100, start_tolerance: 0, line_search: true"),
                               {"horizon=0.04"}, {});
  const RunSummary r = simulate(instantiate(c).loop());
  ASSERT_TRUE(r.ok()) << r.status;
  ASSERT_EQ(r.notices.size(), 1u);
  EXPECT_EQ(r.notices[0].rfind("nmpc: the robust start's line search found no step at the update of t = 0 s", 0), 0u)
      << r.notices[0];
}

/// A parameter the chosen solver does not read, set away from its default, is refused at its key
/// with the solver it applies to (nmpc/plugin.cpp, not_applying; docs/baselines.md §3).
TEST(NmpcParameters, ParametersTheSolverDoesNotReadAreRefusedAtTheirKey) {
  const std::string file = own_file("nmpc_start_params");
  const std::string rti_only = "applies to solver: rti only", ipopt_only = "applies to solver: ipopt only";
  for (const auto& [params, message] :
       {std::pair{"solver: ipopt, line_search: true", "controller.params.line_search: " + rti_only},
        std::pair{"solver: ipopt, start_iterations: 10", "controller.params.start_iterations: " + rti_only},
        std::pair{"solver: ipopt, start_tolerance: 0.5", "controller.params.start_tolerance: " + rti_only},
        std::pair{"solver: ipopt, qp: condensed", "controller.params.qp: " + rti_only},
        std::pair{"solver: ipopt, qp_tolerance: 1e-8", "controller.params.qp_tolerance: " + rti_only},
        std::pair{"solver: ipopt, qp_centring_floor: 0", "controller.params.qp_centring_floor: " + rti_only},
        std::pair{"ipopt_hessian: limited-memory", "controller.params.ipopt_hessian: " + ipopt_only},
        std::pair{"solver: rti, ipopt_hessian: limited-memory", "controller.params.ipopt_hessian: " + ipopt_only},
        std::pair{"start_tolerance: 0.001",
                  std::string("controller.params.start_tolerance: applies only with start_iterations > 1")},
        std::pair{"off_axle: false", std::string("controller.params.off_axle: applies only to an off-axle plant")}}) {
    const std::string e = refusal(params);
    EXPECT_NE(e.find(file + ":13:"), std::string::npos) << e;  // the params line and the value's column
    EXPECT_NE(e.find(message), std::string::npos) << e;
    EXPECT_NE(e.find("(controller 'nmpc')"), std::string::npos) << e;
  }
  const std::string set = refusal("solver: ipopt", {"controller.params.line_search=true"});
  EXPECT_NE(set.find("--set controller.params.line_search: controller.params.line_search: " + rti_only),
            std::string::npos) << set;
  EXPECT_EQ(refusal("solver: ipopt", {"controller.params.line_search=false"}), "accepted");
}

/// Their defaults are accepted (what the solver does anyway), so the resolved config.yaml, which
/// lists every parameter, reruns: the same resolved text and the same run bit for bit.
TEST(NmpcParameters, DefaultsOfTheOtherSolverAreAcceptedAndTheResolvedConfigReruns) {
  EXPECT_EQ(refusal("solver: ipopt, line_search: false, start_iterations: 1, qp: riccati"), "accepted");
  EXPECT_EQ(refusal("ipopt_hessian: exact, start_iterations: 1, start_tolerance: 0.01"), "accepted");
  for (const std::string params : {"solver: ipopt, ipopt_hessian: limited-memory",
                                   "start_iterations: 10, start_tolerance: 0.001, line_search: true, qp: condensed"}) {
    const Config first = load_config(nmpc_config_with(params), {"horizon=0.04"}, {});
    const std::string resolved = own_file("nmpc_resolved");
    std::ofstream(resolved) << to_yaml(first);
    const Config again = load_config(resolved, {}, {});
    EXPECT_EQ(to_yaml(again), to_yaml(first)) << params;
    const RunSummary a = simulate(instantiate(first).loop()), b = simulate(instantiate(again).loop());
    ASSERT_TRUE(a.ok()) << a.status;
    EXPECT_EQ(a.e_norm_final, b.e_norm_final) << params;  // bit for bit
    EXPECT_EQ(a.beta_final, b.beta_final) << params;
  }
}

}  // namespace
}  // namespace ntrailer
