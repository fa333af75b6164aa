// Config rejection: every bad input names the file, the line and the key path.
#include "config_test_support.hpp"

using namespace ntrailer;
using namespace ntrailer::test;

namespace {

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST(Config, GoodConfigLoadsWithDefaultsFilled) {
  const Config c = load_config(write(kGood), {}, {});
  EXPECT_EQ(c.trailers(), 2);
  EXPECT_DOUBLE_EQ(c.q0[2], M_PI / 2);
  EXPECT_EQ(c.model_lengths, c.lengths);  // controller lengths default to the plant's
  EXPECT_EQ(c.simulation.sample_period, 1e-3);
  EXPECT_EQ(c.estimators[1].plugin->descriptor->name, "zero");
  EXPECT_EQ(c.estimators[0].params.text("discretisation"), "exact");  // default reported back
  const std::string y = to_yaml(c);
  EXPECT_CONTAINS(y, "discretisation: exact");
  EXPECT_CONTAINS(y, "version: ");
  EXPECT_CONTAINS(y, "jackknife_limit: 2.8");
  // The resolved config is itself a valid config that resolves to the same text.
  EXPECT_EQ(to_yaml(load_config(write(y), {}, {})), y);
  // A pinned plugin version that differs from the installed one is refused.
  EXPECT_CONTAINS(error_of(replace(kGood, "plugin: vfo,", "plugin: vfo, version: 0.0.9,")),
                  "controller.tracker.version: this config was resolved with vfo 0.0.9, but");
}

TEST(Config, UnknownKeyNamesFileLineAndPath) {
  std::string f;
  const std::string m = error_of(replace(kGood, "  gains: [50, 20]", "  gains: [50, 20]\n  gain_k1: 3"), {}, &f);
  EXPECT_CONTAINS(m, f + ":12:3: controller.gain_k1: unknown key 'gain_k1'; allowed: lengths gains");
}

TEST(Config, DuplicateKeyIsRejected) {
  const std::string m = error_of(replace(kGood, "horizon: 5", "horizon: 5\nhorizon: 6"));
  EXPECT_CONTAINS(m, ":3:1: horizon: duplicate key (first at line 2)");
}

TEST(Config, WrongTypesAreRejected) {
  EXPECT_CONTAINS(error_of(replace(kGood, "horizon: 5", "horizon: five")), ":2:10: horizon: expected a finite number, got 'five'");
  EXPECT_CONTAINS(error_of(replace(kGood, "horizon: 5", "horizon: [5]")), "horizon: expected a number");
  EXPECT_CONTAINS(error_of(replace(kGood, "horizon: 5", "horizon: '5'")), "horizon: expected a finite number");
  EXPECT_CONTAINS(error_of(replace(kGood, "gains: [50, 20]", "gains: 50")), "controller.gains: expected a list of numbers");
  EXPECT_CONTAINS(error_of(replace(kGood, "plugin: vfo, params", "plugin: vfo, folding: true, params")),
                  "controller.tracker.folding: unknown key 'folding'; allowed: plugin params");
}

TEST(Config, OutOfRangeAndLengthMismatchAreRejected) {
  EXPECT_CONTAINS(error_of(replace(kGood, "gains: [50, 20]", "gains: [50, -20]")), "controller.gains.1: must be > 0, got -20");
  EXPECT_CONTAINS(error_of(replace(kGood, "gains: [50, 20]", "gains: [50, 20, 5]")),
                  "controller.gains: expected 2 entries (one per trailer), got 3");
  EXPECT_CONTAINS(error_of(replace(kGood, "    - {plugin: zero}\n", "")),
                  "controller.estimators: expected 2 estimators (one per SCM module, module 1 first), got 1");
  EXPECT_CONTAINS(error_of(replace(kGood, "v: -0.2", "v: 0")), "reference.v: the reference velocity v_t must keep one sign");
  EXPECT_CONTAINS(error_of(replace(kGood, "lengths: [0.25, 0.25]", "lengths: [0.25, 0]")), "plant.lengths.1: must be > 0");
}

TEST(Config, PluginProblemsAreReportedAtTheirKey) {
  const std::string missing = error_of(replace(kGood, "plugin: vfo", "plugin: nope"));
  EXPECT_CONTAINS(missing, ":12:21: controller.tracker.plugin: no tracker plugin 'nope'");
  EXPECT_CONTAINS(missing, "searched:");
  const std::string bad = error_of(replace(kGood, "T_F: 0.05", "T_F: -0.05"));
  EXPECT_CONTAINS(bad, ":14:40: controller.estimators.0.params.T_F: must be > 0");
  EXPECT_CONTAINS(error_of(replace(kGood, "k_p: 1", "k_q: 1")),
                  "controller.tracker.params.k_q: unknown parameter of tracker 'vfo'; declared: k_a k_p");
  EXPECT_CONTAINS(error_of(replace(kGood, "k_p: 1", "k_p: fast")), "controller.tracker.params.k_p: must be a real number, got 'fast'");
  EXPECT_CONTAINS(error_of(replace(kGood, "k_p: 1", "k_p: 2*pie")), "controller.tracker.params.k_p: must be a real number, got '2*pie'");
  EXPECT_CONTAINS(error_of(replace(kGood, "k_p: 1", "k_p: '1'")),
                  "controller.tracker.params.k_p: must be a real number, got the string '1'");
}

TEST(Config, SetOverridesAnyScalarOrListAndIsValidatedToo) {
  const std::string f = write(kGood);
  const Config c = load_config(f, {"controller.gains=[40, 10]", "horizon=7", "controller.estimators.1.plugin=filtered",
                                   "controller.estimators.0.params.T_F=0.02"}, {});
  EXPECT_EQ(c.gains, (std::vector<double>{40, 10}));
  EXPECT_EQ(c.simulation.horizon, 7);
  EXPECT_EQ(c.estimators[1].plugin->descriptor->name, "filtered");
  EXPECT_EQ(c.estimators[0].params.real("T_F"), 0.02);
  const Config p = load_config(f, {"controller.tracker.params.k_a=pi/4"}, {});  // pi expressions in params too
  EXPECT_DOUBLE_EQ(p.tracker.params.real("k_a"), M_PI / 4);
  EXPECT_CONTAINS(error_of(kGood, {"controller.gainz=[1,2]"}), "--set controller.gainz: controller.gainz: unknown key 'gainz'");
  EXPECT_CONTAINS(error_of(kGood, {"horizon=-1"}), "--set horizon: horizon: must be > 0");
  EXPECT_CONTAINS(error_of(kGood, {"horizon"}), "--set horizon: expected KEY.PATH=VALUE");
  EXPECT_CONTAINS(error_of(kGood, {"controller.estimators.5.plugin=zero"}), "is not an index of the list");
}

TEST(Config, OffAxleNeedsOffsetsAndStandardRefusesThem) {
  EXPECT_CONTAINS(error_of(replace(kGood, "  lengths: [0.25, 0.25]", "  model: off_axle\n  lengths: [0.25, 0.25]")),
                  "plant.model off_axle needs hitch_offsets");
  EXPECT_CONTAINS(error_of(replace(kGood, "  lengths: [0.25, 0.25]", "  lengths: [0.25, 0.25]\n  hitch_offsets: [0.01, 0.01]")),
                  "plant.hitch_offsets: hitch offsets need plant.model: off_axle");
  const Config c = load_config(
      write(replace(kGood, "  lengths: [0.25, 0.25]", "  model: off_axle\n  lengths: [0.25, 0.25]\n  hitch_offsets: [0.01, 0.02]")),
      {}, {});
  EXPECT_EQ(c.hitch_offsets[1], 0.02);
}

TEST(Config, MissingFileAndSyntaxErrors) {
  try {
    load_config("/nonexistent/x.yaml", {}, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "/nonexistent/x.yaml: cannot open the config file");
  }
  EXPECT_CONTAINS(error_of("plant: [1, 2\n"), "YAML syntax error");
}
