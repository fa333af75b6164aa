// The config schema and the hostile inputs of issue 10 (#1, #4, #5, #8, #9, #11, #12): every one
// exits as invalid input, located at its key, or now runs.
#include <chrono>
#include <nlohmann/json.hpp>

#include "config_test_support.hpp"
#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/parameters.hpp"
#include "schema.hpp"
#include "ntrailer/unicycle_reference.hpp"

using namespace ntrailer;
using namespace ntrailer::test;

namespace {

/// Every key path of a YAML map (maps only; lists are values).
void key_paths(const YAML::Node& n, const std::string& at, std::vector<std::string>& out) {
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string p = at.empty() ? it->first.Scalar() : at + "." + it->first.Scalar();
    out.push_back(p);
    if (it->second.IsMap() && !find_key(p)->emit) key_paths(it->second, p, out);
  }
}

}  // namespace

TEST(Schema, EveryKeyIsDocumentedAndItsParentComesFirst) {
  std::set<std::string> seen;
  for (const SchemaKey& k : config_schema()) {
    EXPECT_FALSE(k.doc.empty()) << k.path;
    EXPECT_TRUE(k.required || !k.default_text.empty()) << k.path << ": neither required nor a default";
    if (!k.parent().empty()) {
      EXPECT_TRUE(seen.count(k.parent())) << k.path << " before its parent";
    }
    EXPECT_TRUE(seen.insert(k.path).second) << k.path << " twice";
    EXPECT_TRUE(k.kind == KeyKind::Map || k.read) << k.path << " has no reader";
  }
  EXPECT_EQ(find_key("horizon")->default_text, "60");  // from SimulationOptions, not copied
  EXPECT_EQ(find_key("simulation.substeps")->type_text(), "integer in [1, 1000]");
  EXPECT_EQ(find_key("controller.gains")->type_text(), "list(N) of reals > 0");
}

TEST(Schema, ResolvedConfigHoldsExactlyTheWrittenKeys) {
  const Config c = load_config(write(kGood), {}, {});
  std::vector<std::string> written;
  key_paths(YAML::Load(to_yaml(c)), "", written);
  for (const std::string& p : written) EXPECT_NE(find_key(p), nullptr) << p << " written but not in the schema";
  for (const SchemaKey& k : config_schema())
    if (!k.written && (k.emit || k.kind == KeyKind::Map) && k.path.find("near_reference") == std::string::npos) {
      EXPECT_NE(std::find(written.begin(), written.end(), k.path), written.end()) << k.path << " not written";
    }
}

TEST(Schema, JsonListsEveryKeyWithTypeDefaultAndBounds) {
  const auto j = nlohmann::json::parse(schema_json());
  ASSERT_EQ(j["keys"].size(), config_schema().size());
  const auto& h = j["keys"][2];
  EXPECT_EQ(h["path"], "horizon");
  EXPECT_EQ(h["default"], 60.0);
  EXPECT_EQ(h["min"], 0.0);
  EXPECT_EQ(h["min_exclusive"], true);
  EXPECT_EQ(h["unit"], "s");
  EXPECT_CONTAINS(schema_text(), "substeps: integer in [1, 1000], default 4");
}

TEST(ParseParameter, TypesBoundsAndQuotes) {
  const ParameterSpec T = ParameterSpec::real("T_F", 0.05, "filter time constant", "s").positive();
  EXPECT_EQ(std::get<double>(parse_parameter(T, "2")), 2.0);  // an integer where a real is declared
  EXPECT_DOUBLE_EQ(std::get<double>(parse_parameter(T, "pi/4")), M_PI / 4);
  EXPECT_THROW(parse_parameter(T, "2", true), std::invalid_argument);  // quoted: a string
  try {
    parse_parameter(T, "-1");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "must be > 0, got -1 (T_F: real > 0, default 0.05 [s] — filter time constant)");
  }
  const ParameterSpec n = ParameterSpec::integer("order", 1, "order").at_least(1).at_most(2);
  EXPECT_EQ(std::get<long>(parse_parameter(n, "2")), 2);
  EXPECT_THROW(parse_parameter(n, "1.5"), std::invalid_argument);
  EXPECT_THROW(parse_parameter(n, "3"), std::invalid_argument);
  EXPECT_THROW(parse_parameter(n, "99999999999999999999"), std::invalid_argument);
  EXPECT_EQ(std::get<bool>(parse_parameter(ParameterSpec::boolean("b", false, "b"), "true")), true);
  const ParameterSpec d = ParameterSpec::text("d", "exact", {"exact", "tustin"}, "d");
  EXPECT_EQ(std::get<std::string>(parse_parameter(d, "tustin")), "tustin");
  EXPECT_THROW(parse_parameter(d, "euler"), std::invalid_argument);
  EXPECT_FALSE(parse_real("inf"));
  EXPECT_FALSE(parse_real("pi/2+0.05"));
  EXPECT_FALSE(parse_integer("9.2e18"));
}

// #1: a key that is not a string (a stray comma, ~, a list) is refused, located, in the file and in --set.
TEST(HostileInput, NonStringKeysAreRefused) {
  const std::string f = write(std::string(kGood) + "noise: {~: 1}\n");
  EXPECT_CONTAINS(error_at(f), f + ":16:9: noise: keys must be strings");
  EXPECT_CONTAINS(error_of(kGood, {"controller.tracker={plugin: vfo, params: {, k_a: 2}}"}),
                  "--set controller.tracker: controller.tracker.params: keys must be strings");
  EXPECT_CONTAINS(error_of(kGood, {"controller.tracker.params={[a]: 1}"}),
                  "--set controller.tracker.params: controller.tracker.params: keys must be strings");
}

// #4: a run name is a plain file name.
TEST(HostileInput, RunNamesArePlainFileNames) {
  for (const char* bad : {"/etc/x", "../../x", "a/b", ".", "..", ".hidden", "-rf", "a b", "x\n"})
    EXPECT_NE(validate_run_name(bad), "") << bad;
  for (const char* good : {"sim1", "sim1-L095", "n10_radius.v2", "a+b"}) EXPECT_EQ(validate_run_name(good), "") << good;
  EXPECT_CONTAINS(error_of(kGood, {"name=../../x"}), "--set name: name: '../../x' is not a plain file name");
  EXPECT_CONTAINS(error_of(std::string(kGood).replace(0, 7, "name: /tmp/x")), ":1:7: name: '/tmp/x' is not a plain file name");
}

// #5: a 10-level alias bomb is refused at once (it expanded for ~35 min before).
TEST(HostileInput, AliasBombIsRefusedFast) {
  std::string bomb = "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  std::string prev = "a";
  for (const char* n : {"b", "c", "d", "e", "f", "g", "h", "i", "j"}) {
    bomb += std::string(n) + ": &" + n + " [";
    for (int i = 0; i < 9; ++i) bomb += (i ? ", *" : "*") + prev;
    bomb += "]\n";
    prev = n;
  }
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_CONTAINS(error_of(bomb), ":1:4: YAML anchors (&) and aliases (*) are not accepted");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  EXPECT_CONTAINS(error_of(kGood, {"controller.gains=[&g 1, *g]"}), "--set controller.gains=[&g 1, *g]:1:2: YAML anchors (&) and aliases (*) are not accepted");
}

// #8: β_t by flatness for every N the docs allow (1–64): beyond Jet's order the chain runs on
// longer series; the last 24 joints of a 25-trailer vehicle are those of the 24 trailers behind.
TEST(HostileInput, FeasibleReferenceBeyondJetOrder) {
  const UnicycleReference r({0.15, 0.15, 0.3, 0.0}, {-0.2, 0.0, 0.0, 0.0}, {}, 10.0);
  std::vector<double> L25(25);
  for (int i = 0; i < 25; ++i) L25[i] = 0.2 + 0.01 * i;
  const std::vector<double> L24(L25.begin() + 1, L25.end());
  const auto a = feasible_configuration(r, L25, 3.0), b = feasible_configuration(r, L24, 3.0);
  for (int i = 0; i < 24; ++i) EXPECT_NEAR(a.beta[i + 1], b.beta[i], 1e-13 * (1 + std::abs(b.beta[i]))) << i;
  const auto c = feasible_configuration(r, std::vector<double>(64, 0.25), 3.0);
  for (double x : c.beta) EXPECT_TRUE(std::isfinite(x));
}

// #9: sizes from horizon × rate are checked; the reference's memory does not grow with the horizon.
TEST(HostileInput, HorizonAndRatesOutsideWhatCanRun) {
  EXPECT_CONTAINS(error_of(kGood, {"horizon=1e12"}), "--set horizon: horizon: the horizon (1e+12 s) has 1e+15 control samples");
  EXPECT_CONTAINS(error_of(kGood, {"reference.omega={offset: 0.1, amplitude: 0.1, frequency: 1e7}"}),
                  ": reference: the reference's rates (up to 1e+07 rad/s) over the horizon (5 s) need");
  EXPECT_CONTAINS(error_of(kGood, {"reference.omega=1e308"}), ": reference: the reference (omega_t, v_t over the horizon) overflows");
  EXPECT_CONTAINS(error_of(kGood, {"simulation.log_period=1e300"}), "simulation.log_period: log_period (1e+300 s) must not exceed the horizon (5 s)");
  EXPECT_THROW(UnicycleReference({1e308, 0, 0, 0}, {1, 0, 0, 0}, {}, 1.0), std::invalid_argument);
  // 2^21 pieces of 0.05 s: checkpoints two pieces apart, the same positions to round-off.
  const UnicycleReference big({0.15, 0.15, 0.3, 0.0}, {-0.2, 0, 0, 0}, {}, 105000.0), small({0.15, 0.15, 0.3, 0.0}, {-0.2, 0, 0, 0}, {}, 100.0);
  for (double t : {0.0, 0.07, 49.99, 77.7}) {
    EXPECT_NEAR(big.posture(t).x, small.posture(t).x, 1e-12) << t;
    EXPECT_NEAR(big.posture(t).y, small.posture(t).y, 1e-12) << t;
  }
  EXPECT_TRUE(std::isfinite(big.posture(104999.9).x));
}

// #11: input problems are InputErrors (exit 2), not internal errors.
TEST(HostileInput, DirectoryAndSetIntoAScalar) {
  EXPECT_CONTAINS(error_at(testing::TempDir()), ": cannot open the config file: it is a directory");
  EXPECT_CONTAINS(error_of(kGood, {"controller.gains.0.foo=1"}), "--set controller.gains.0.foo=1: controller.gains.0 is a scalar, it has no key 'foo'");
  EXPECT_CONTAINS(error_of(kGood, {"horizon.x=1"}), "horizon is a scalar, it has no key 'x'");
}

// #12: --set values are checked like the file, and errors of keys only --set gave name it.
TEST(HostileInput, SetDuplicatesAndBlame) {
  EXPECT_CONTAINS(error_of(kGood, {"controller.tracker={plugin: vfo, params: {k_a: 1, k_a: 2}}"}),
                  "--set controller.tracker: controller.tracker.params.k_a: duplicate key (first at line 1)");
  EXPECT_CONTAINS(error_of(kGood, {"foo.bar=1"}), "--set foo.bar: foo: unknown key 'foo'");
  EXPECT_CONTAINS(error_of(kGood, {"plant.initial.near_reference.x=1"}),
                  "--set plant.initial.near_reference.x: plant.initial.near_reference: give either near_reference or beta/theta/x/y");
}
