// The controller plugins wired into runs: a config's `controller: {plugin, params}` loads the
// plugin of kind `controller`, the run is driven by its Controller, the resolved config reads back,
// and the cascade's keys are refused beside it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <utility>

#include "config.hpp"
#include "ntrailer/error.hpp"

namespace ntrailer {
namespace {

const std::string kSim2Nmpc = std::string(NTRAILER_SOURCE_DIR) + "/configs/baselines/sim2-nmpc.yaml";
const std::string kSim2Tvlqr = std::string(NTRAILER_SOURCE_DIR) + "/configs/baselines/sim2-tvlqr-near.yaml";

TEST(ControllerPlugins, NmpcDrivesTheRun) {
  const Config c = load_config(kSim2Nmpc, {"horizon=2"}, {});
  ASSERT_TRUE(c.controller_plugin.plugin);
  EXPECT_EQ(c.controller_plugin.plugin->descriptor->name, "nmpc");
  EXPECT_EQ(c.controller_plugin.params.real("update_period"), 0.02);
  const RunSetup s = instantiate(c);
  EXPECT_FALSE(s.controller);  // no cascade
  ASSERT_TRUE(s.whole_vehicle);
  EXPECT_EQ(&s.active(), s.whole_vehicle.get());
  const RunSummary r = simulate(s.loop());
  EXPECT_TRUE(r.ok()) << r.status;
  EXPECT_LE(r.max_abs_omega0, 2.0 * (1 + 1e-12));  // the plugin's bounds hold in the run
  EXPECT_LE(r.max_abs_v0, 1.0 * (1 + 1e-12));
  EXPECT_LT(r.e_norm_final, 1.8);                   // 1.8 at the start: it is tracking
}

TEST(ControllerPlugins, ResolvedConfigReadsBack) {
  const Config c = load_config(kSim2Tvlqr, {"horizon=1", "controller.params={stages: 50}"}, {});
  const std::string yaml = to_yaml(c);
  EXPECT_NE(yaml.find("plugin: tvlqr"), std::string::npos);
  EXPECT_EQ(yaml.find("gains"), std::string::npos);
  const std::string file = testing::TempDir() + "/resolved_tvlqr_" + std::to_string(::getpid()) + ".yaml";
  std::FILE* f = std::fopen(file.c_str(), "w");
  std::fputs(yaml.c_str(), f);
  std::fclose(f);
  const Config back = load_config(file, {}, {});
  EXPECT_EQ(back.controller_plugin.params.integer("stages"), 50);
  EXPECT_EQ(to_yaml(back), yaml);
}

TEST(ControllerPlugins, CascadeKeysAreRefusedBesideAPlugin) {
  try {
    load_config(kSim2Nmpc, {"controller.gains=[1, 2, 3]"}, {});
    FAIL() << "accepted gains beside controller.plugin";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.gains: a key of the cascade"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_config(kSim2Nmpc, {"controller.params={stages: 0}"}, {}), InputError);
}

/// The off-axle plant's hitch offsets reach the NMPC through its context: on Sim2's off-axle plant
/// (30 s, an RTI every 0.1 s to keep it short) the off-axle NMPC (the default) is 100× closer than
/// with `off_axle: false` (the standard model on the same plant keeps the O(b) posture error of
/// docs/baselines.md §3a; measured 1.3e-5 against 1.2e-2).
/// Runs `config` (configs/baselines/) with `sets`, then with controller.params.off_axle=false too:
/// both final ‖ē‖ (off-axle model, standard model).
std::pair<double, double> off_axle_and_standard(const char* config, std::vector<std::string> sets) {
  const std::string cfg = std::string(NTRAILER_SOURCE_DIR) + "/configs/baselines/" + config;
  const RunSummary off = simulate(instantiate(load_config(cfg, sets, {})).loop());
  sets.push_back("controller.params.off_axle=false");
  const RunSummary standard = simulate(instantiate(load_config(cfg, sets, {})).loop());
  EXPECT_TRUE(off.ok() && standard.ok()) << off.status << " " << standard.status;
  std::printf("[%s, 30 s] e_norm_final: off-axle model %.3g, standard model %.3g\n", config, off.e_norm_final,
              standard.e_norm_final);
  return {off.e_norm_final, standard.e_norm_final};
}

TEST(ControllerPlugins, NmpcPredictsWithThePlantsHitchOffsets) {
  const auto [off, standard] =
      off_axle_and_standard("sim2-offaxle-nmpc.yaml", {"horizon=30", "controller.params.update_period=0.1"});
  EXPECT_LT(100.0 * off, standard);
}

/// The same for the TV-LQR (linearised along the off-axle chain's reference by default), from
/// sim2-offaxle-tvlqr.yaml's near start: measured 5.3e-7 against 1.2e-2 (docs/baselines.md §3a).
TEST(ControllerPlugins, TvlqrLinearisesThePlantsHitchOffsets) {
  const auto [off, standard] = off_axle_and_standard("sim2-offaxle-tvlqr.yaml", {"horizon=30"});
  EXPECT_LT(100.0 * off, standard);
}

/// On the standard plant the model is the standard one already: off_axle: false would change nothing,
/// so it is refused at its key (exit 2) as nmpc's is (off_axle_parameter.hpp), not accepted silently.
TEST(ControllerPlugins, TvlqrRefusesOffAxleFalseOnAStandardPlant) {
  std::string e = "accepted";
  try {
    instantiate(load_config(kSim2Tvlqr, {"horizon=1", "controller.params.off_axle=false"}, {}));
  } catch (const InputError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("--set controller.params.off_axle"), std::string::npos) << e;
  EXPECT_NE(e.find("controller.params.off_axle: applies only to an off-axle plant (plant.hitch_offsets): on the "
                   "standard plant the linearisation is the standard model already"),
            std::string::npos) << e;
  EXPECT_NE(e.find("(controller 'tvlqr')"), std::string::npos) << e;
  EXPECT_NO_THROW(instantiate(load_config(kSim2Tvlqr, {"horizon=1", "controller.params.off_axle=true"}, {})));
}

TEST(ControllerPlugins, StepTimesAreInTheSummary) {
  // The loop times every step of a plugin: an NMPC update (every 20 ms) costs more than a held sample.
  const RunSetup s = instantiate(load_config(kSim2Nmpc, {"horizon=0.2"}, {}));
  const RunSummary r = simulate(s.loop());
  ASSERT_TRUE(r.controller_step_median_s && r.controller_step_max_s);
  EXPECT_GT(*r.controller_step_median_s, 0.0);
  EXPECT_GT(*r.controller_step_max_s, 10.0 * *r.controller_step_median_s);
}

}  // namespace
}  // namespace ntrailer
