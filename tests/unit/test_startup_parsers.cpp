// The start-up path without std::regex (docs/performance.md, "End to end"): the hand-written
// scanners of the a·pi/b angle expressions (parse_real) and of plain run names
// (validate_run_name) accept exactly what the regular expressions they replaced accepted, with the
// same values to the bit; and YAML without '&' or '*' skips the anchor pass without letting an
// anchor or alias through.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <numbers>
#include <random>
#include <regex>

#include "config.hpp"
#include "yaml_view.hpp"
#include "config_test_support.hpp"
#include "ntrailer/parameters.hpp"

using namespace ntrailer;
using namespace ntrailer::test;

namespace {

/// The former parse_real fallback, kept here as the reference.
std::optional<double> regex_pi_expression(const std::string& s) {
  static const std::regex expr(R"(^\s*([+-]?)\s*(?:([0-9.eE+-]+)\s*\*\s*)?pi\s*(?:/\s*([0-9.eE+-]+))?\s*$)");
  std::smatch m;
  if (!std::regex_match(s, m, expr)) return std::nullopt;
  double v = std::numbers::pi;
  for (int g : {2, 3})
    if (m[g].matched) {
      const std::string t = m[g].str();
      std::size_t pos = 0;
      double x = 0;
      try {
        x = std::stod(t, &pos);
      } catch (const std::exception&) {
        return std::nullopt;
      }
      if (pos != t.size()) return std::nullopt;
      v = g == 2 ? v * x : v / x;
    }
  if (m[1].str() == "-") v = -v;
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

void expect_same(const std::string& s) {
  const auto got = parse_real(s);
  std::optional<double> want;
  std::size_t pos = 0;
  try {  // parse_real tries a whole finite double first
    const double x = std::stod(s, &pos);
    if (pos == s.size() && std::isfinite(x)) want = x;
  } catch (const std::exception&) {
  }
  if (!want) want = regex_pi_expression(s);
  ASSERT_EQ(got.has_value(), want.has_value()) << "'" << s << "'";
  if (got) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(*got), std::bit_cast<std::uint64_t>(*want)) << "'" << s << "'";
  }
}

}  // namespace

TEST(StartupParsers, PiExpressionsAsTheRegexReadThem) {
  for (const char* s : {"pi", "-pi", "+pi", "pi/2", " -pi / 2 ", "2*pi", "2 * pi / 3", "-2*pi", "--2*pi", "-*pi",
                        "*pi", "pi/", "pi/0", "0*pi", "-0*pi", "2*pi/-4", "1e1*pi", "1e400*pi", "e*pi", "p i", "pi2",
                        "2pi", "pi*2", "\tpi\n", "pi/2+0.05", "", " ", "+", "3", "1.5e-3", "inf", "nan", "pi/+2",
                        "2.*pi/.5", "- pi", "+-pi", "2**pi", "pi//2"})
    expect_same(s);
  std::mt19937 gen(14);
  const std::string alphabet = "pi2-+*/.e \t0";
  for (int n = 0; n < 20000; ++n) {
    std::string s;
    const int len = static_cast<int>(gen() % 11);
    for (int k = 0; k < len; ++k) s += alphabet[gen() % alphabet.size()];
    if (gen() % 2) s.insert(gen() % (s.size() + 1), "pi");  // most strings near the accepted forms
    expect_same(s);
  }
}

TEST(StartupParsers, RunNamesAsTheRegexReadThem) {
  const std::regex safe("[A-Za-z0-9_+][A-Za-z0-9._+-]{0,127}");
  std::mt19937 gen(15);
  const std::string alphabet = "aZ09._+-/ \"";
  std::vector<std::string> names = {"", "sim1", ".hidden", "-x", "+x", "_x", "a.b-c+d_e", std::string(128, 'a'),
                                    std::string(129, 'a'), "a b", "a/b", "é"};
  for (int n = 0; n < 5000; ++n) {
    std::string s;
    for (int k = 0, len = static_cast<int>(gen() % 6); k < len; ++k) s += alphabet[gen() % alphabet.size()];
    names.push_back(s);
  }
  for (const std::string& s : names)
    EXPECT_EQ(validate_run_name(s).empty(), std::regex_match(s, safe)) << "'" << s << "'";
}

TEST(StartupParsers, AnchorsAndAliasesAreStillRefused) {
  EXPECT_CONTAINS(error_of(std::string(kGood) + "noise: &a {seed: 1}\n", {}), "YAML anchors (&) and aliases (*) are not accepted");
  EXPECT_CONTAINS(error_of(kGood, {"noise=*a"}), "--set noise=*a");
  // a '*' in a comment or an expression is no alias: the config loads
  EXPECT_NO_THROW(load_config(write(std::string(kGood) + "# 2*pi\n"), {"plant.initial.theta=2*pi/4"}, {}));
}

// A sweep's worker parses its base once (ParsedYaml) and loads every run from that tree: each run
// must resolve exactly as a fresh load_config of the file with the same overrides, errors included,
// and leave the parsed tree as it was for the next run.
TEST(ParsedBase, EveryRunResolvesAsAFreshLoad) {
  const std::string f = write(kGood);
  const ParsedYaml base(f);
  const std::vector<std::vector<std::string>> runs = {
      {},
      {"horizon=7", "plant.initial.x=0.05"},
      {"name='q1'", "plant.initial.theta=pi/3"},            // a quoted scalar: its tag is carried
      {"controller.gains.1=30", "controller.gains.1=31"},  // the same scalar twice
      {"plant.initial.x=0.05", "noise.seed=3"},             // new keys (noise, noise.seed): added, then removed
      {"plant.model=standard", "noise.seed=4"},             // a new key in an existing map
      {"noise={seed: 5}"},                                  // a map: a fresh tree
      {"controller.gains=[40, 10]"},                        // a list: a fresh tree
      {"controller.tracker.params.k_a=3"},
      {}};
  for (const auto& sets : runs)
    EXPECT_EQ(to_yaml(load_config(base, sets, {})), to_yaml(load_config(f, sets, {}))) << testing::PrintToString(sets);
  for (const std::vector<std::string>& sets : {std::vector<std::string>{"horizon=-1"}, {"horizon=x"}, {"plant.initial.x"},
                                              {"controller.gains.5=1"}, {"horizon.x=1"}, {"horizon=[1"}, {"plant.initial.theta='pi/3'"}, {"noise.seed=-1"},
                                              {"noise.x.y=1"}, {"controller.gains.0.x=1"},
                                              {"plant.initial.x=0.1", "controller.tracker.params.k_a=-2"}}) {
    std::string fresh, parsed;
    try {
      load_config(f, sets, {});
    } catch (const InputError& e) {
      fresh = e.what();
    }
    try {
      load_config(base, sets, {});
    } catch (const InputError& e) {
      parsed = e.what();
    }
    EXPECT_FALSE(fresh.empty()) << sets[0];
    EXPECT_EQ(parsed, fresh);
  }
  EXPECT_EQ(to_yaml(load_config(base, {}, {})), to_yaml(load_config(f, {}, {})));  // the tree is restored
  EXPECT_GE(base.added(), 3u);  // the new keys went into the parsed tree, not into a fresh one
}

// A sweep's swept values that are plain decimal numbers skip the YAML parse (yaml_view.cpp,
// plain_number): the tree a run is read from — text and tag of the overridden scalar, which the
// resume key hashes — must be what the YAML parse gives, for numbers and for what only looks like one.
TEST(ParsedBase, PlainNumbersAreTheScalarsYamlReads) {
  const std::string f = write(kGood);
  const ParsedYaml base(f);
  for (const char* text : {"0.5", "-0.05", "+3", ".5", "5.", "-.25", "1e-3", "-2.5E+07", "007", "12", "0.1e1", "1e", "1.2.3",
                           "--5", "-", ".", "+", "0x1A", ".inf", "1_000", "1e+", "2*pi", "'0.5'", "0.5 # c"}) {
    const std::vector<std::string> sets{std::string("plant.initial.x=") + text};
    YamlSource src;
    std::string fresh_error, parsed_error, fresh, parsed;
    try {
      const YAML::Node x = load_yaml(f, sets, src)["plant"]["initial"]["x"];
      fresh = x.Scalar() + " tag " + x.Tag();
    } catch (const InputError& e) {
      fresh_error = e.what();
    }
    try {
      load_config(base, sets, {}, nullptr, [&](const YAML::Node& root) {
        const YAML::Node x = root["plant"]["initial"]["x"];
        parsed = x.Scalar() + " tag " + x.Tag();
      });
    } catch (const InputError& e) {  // the value's own check (after the tree was read)
      parsed_error = e.what();
    }
    EXPECT_EQ(parsed, fresh) << text;
    if (!fresh_error.empty()) {
      EXPECT_EQ(parsed_error, fresh_error) << text;
    }
  }
}

// A worker's ReadCache: a run whose overrides differ from the last read only in leaf keys'
// values (plant.initial.*, noise.seed) reads just those again and resolves as a fresh load does —
// the resolved config, and the error of a bad leaf (the first in schema order when two are bad).
// Any other difference (another key, another key set, a map value) reads the tree in full.
TEST(ParsedBase, ARunThatChangesOnlyLeavesResolvesAsAFreshLoad) {
  const std::string f = write(kGood);
  const ParsedYaml base(f);
  PluginRegistry registry;
  ReadCache cache;
  struct Run {
    std::vector<std::string> sets;
    bool again;  // the cache's last read kept (a read from it, or a full read that failed)
  };
  const std::vector<Run> runs = {
      {{"horizon=1", "plant.initial.x=0.05", "noise.seed=1"}, false},
      {{"horizon=1", "plant.initial.x=-0.07", "noise.seed=2"}, true},
      {{"horizon=1", "plant.initial.x=abc", "noise.seed=3"}, true},       // the leaf's own error
      {{"horizon=1", "plant.initial.x=0.1", "noise.seed=-4"}, true},
      {{"horizon=1", "plant.initial.x=1e999", "noise.seed=x"}, true},     // two bad: x's error first
      {{"horizon=1", "plant.initial.x=[1, 2]", "noise.seed=5"}, true},    // a list where a real is due
      {{"horizon=1", "plant.initial.x=0.2", "noise.seed=6"}, true},
      {{"horizon=2", "plant.initial.x=0.2", "noise.seed=6"}, false},      // another key's value
      {{"horizon=2", "plant.initial.y=0.2", "noise.seed=6"}, false},      // another key
      {{"horizon=2", "plant.initial.y=0.3", "noise.seed=6"}, true},
      {{"horizon=2", "plant.initial.y=0.3"}, false},                      // another key set
      {{"plant.initial.beta=[0.1, -0.1]", "plant.initial.theta=1"}, false},
      {{"plant.initial.beta=[0.2, 0.1]", "plant.initial.theta=pi/4"}, true},
      {{"plant.initial.beta=[0.2]", "plant.initial.theta=pi/4"}, true},    // beta: one per trailer
      {{"plant.initial.beta=[0.2, 0.3]", "plant.initial.theta=pi/5"}, true},
      {{"plant.initial.beta=[0.2, 0.3]", "plant.initial.theta=pi/5", "controller.gains.0=40"}, false},
      {{"plant.initial.beta.0=0.1", "plant.initial.beta.1=0.2"}, false},  // entries of a leaf list
      {{"plant.initial.beta.0=-0.3", "plant.initial.beta.1=0.25"}, true},
      {{"plant.initial.beta.0=-0.3", "plant.initial.beta.1=x"}, true},
      {{"plant.initial.beta.0=-0.3", "plant.initial.beta.1.k=1"}, true},  // another key text: a full
      {{"plant.initial.beta.0=-0.3", "plant.initial.beta.1=0.5"}, true},   // read, failed: cache kept
      {{"plant.initial.beta.0=0.4", "plant.initial.beta.1=0.5"}, true},
  };
  for (const Run& run : runs) {
    std::string fresh, again;
    try {
      fresh = to_yaml(load_config(f, run.sets, {}));
    } catch (const InputError& e) {
      fresh = std::string("error: ") + e.what();
    }
    const ReadCache::Last* before = cache.last.get();
    try {
      again = to_yaml(load_config(base, run.sets, {}, &registry, {}, &cache));
    } catch (const InputError& e) {
      again = std::string("error: ") + e.what();
    }
    EXPECT_EQ(again, fresh) << testing::PrintToString(run.sets);
    EXPECT_EQ(cache.last.get() == before, run.again) << testing::PrintToString(run.sets);
  }
  EXPECT_EQ(to_yaml(load_config(base, {}, {}, &registry, {}, &cache)), to_yaml(load_config(f, {}, {})));
}
