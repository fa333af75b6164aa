// The kind-independent conformance checks (see common_checks.hpp for the list).
#include "common_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <cstring>
#include <set>
#include <thread>

#include "ntrailer/error.hpp"

namespace ntrailer::conformance {
namespace {

struct State {
  Subject subject;
  std::filesystem::path file;
  std::unique_ptr<PluginRegistry> registry;
  std::shared_ptr<const LoadedPlugin> plugin;
  std::string load_error;
  std::vector<std::pair<std::string, std::string>> raw_params;
  Given given;
  std::string param_error;
};
State& state() {
  static State s;
  return s;
}

/// Converts the --param texts to the declared types.
void type_params() {
  State& g = state();
  for (const auto& [name, text] : g.raw_params) {
    const auto spec = std::find_if(specs().begin(), specs().end(), [&wanted = name](const ParameterSpec& s) { return s.name == wanted; });
    if (spec == specs().end()) {
      g.param_error = "--param " + name + ": the plugin declares no such parameter";
      return;
    }
    try {
      g.given[name] = parse_parameter(*spec, text);  // the one parser of configs, --set and --param
    } catch (const std::invalid_argument& e) {
      g.param_error = "--param " + name + "=" + text + ": " + e.what();
      return;
    }
  }
}

::testing::AssertionResult rejected(const Given& g) {
  try {
    resolve_parameters(specs(), g, where());
  } catch (const InputError& e) {
    return ::testing::AssertionSuccess() << e.what();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << describe(g) << " threw a non-InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << describe(g) << " was accepted";
}

/// Accepted by resolve_parameters, constructs, and passes the kind's exercise.
::testing::AssertionResult works(const Given& g) {
  try {
    state().subject.exercise(plugin(), resolve_parameters(specs(), g, where()));
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << describe(g) << " rejected: " << e.what();
  }
  return ::testing::AssertionSuccess();
}

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One bound of a real parameter: `dir` points outside (−1 for a minimum, +1 for a maximum).
void check_real_bound(const ParameterSpec& s, double b, bool exclusive, double dir) {
  const double beyond = b + dir * std::max(1e-9, 1e-9 * std::abs(b));
  SCOPED_TRACE(s.describe() + (dir < 0 ? ": minimum" : ": maximum"));
  EXPECT_TRUE(rejected(with(given(), s.name, std::nextafter(b, dir * kInf))));
  EXPECT_TRUE(rejected(with(given(), s.name, beyond)));
  if (exclusive) {
    EXPECT_TRUE(rejected(with(given(), s.name, b)));
    EXPECT_TRUE(works(with(given(), s.name, std::nextafter(b, -dir * kInf))));
  } else {
    EXPECT_TRUE(works(with(given(), s.name, b)));
  }
}

/// One bound of an integer parameter: the last allowed integer works, the next one is rejected.
void check_integer_bound(const ParameterSpec& s, double b, bool exclusive, double dir) {
  const long edge = static_cast<long>(dir < 0 ? std::ceil(b) : std::floor(b));
  const long allowed = (exclusive && double(edge) == b) ? edge - long(dir) : edge;
  SCOPED_TRACE(s.describe() + (dir < 0 ? ": minimum" : ": maximum"));
  EXPECT_TRUE(rejected(with(given(), s.name, allowed + long(dir))));
  EXPECT_TRUE(works(with(given(), s.name, allowed)));
}

}  // namespace

bool parse_common_argument(const std::string& a, const std::function<std::string()>& next) {
  if (a == "--plugin") state().file = next();
  else if (a.rfind("--plugin=", 0) == 0) state().file = a.substr(9);
  else if (a == "--param") {
    const std::string kv = next();
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::fprintf(stderr, "--param expects NAME=VALUE, got '%s'\n", kv.c_str());
      std::exit(2);
    }
    state().raw_params.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  } else {
    return false;
  }
  return true;
}

bool load_subject(Subject s, const char* program) {
  State& g = state();
  g.subject = std::move(s);
  if (g.file.empty()) {
    std::fprintf(stderr, "usage: %s --plugin /path/to/libntrailer_%s_NAME.so [--param NAME=VALUE]... [gtest flags]\n",
                 program, g.subject.kind.kind.c_str());
    return false;
  }
  try {
    g.registry = std::make_unique<PluginRegistry>();
    g.plugin = g.registry->load_file(g.file);
    if (g.plugin->descriptor->interface == g.subject.kind.interface) type_params();
  } catch (const std::exception& e) {
    g.load_error = e.what();
  }
  if (g.plugin)
    std::printf("[ plugin   ] %s %s %s (%s), %s\n", desc().kind.c_str(), desc().name.c_str(), desc().version.c_str(),
                g.file.c_str(), describe(g.given).c_str());
  return true;
}

const std::filesystem::path& file() { return state().file; }
const std::shared_ptr<const LoadedPlugin>& plugin() { return state().plugin; }
const PluginDescriptor& desc() { return *state().plugin->descriptor; }
const std::vector<ParameterSpec>& specs() { return desc().parameters; }
const Given& given() { return state().given; }
std::string where() { return state().subject.kind.kind + "." + desc().name; }

std::string not_ready() {
  const State& g = state();
  if (!g.plugin) return "plugin not loaded: " + g.load_error;
  if (desc().interface != g.subject.kind.interface)
    return file().string() + " is a " + desc().kind + " plugin (" + desc().interface + "), not a " +
           g.subject.kind.kind + " (" + g.subject.kind.interface + ")";
  return g.param_error;
}

namespace {
::testing::AssertionResult same(const Trace& a, const Trace& b) {
  if (!b.failure.empty()) return ::testing::AssertionFailure() << "the run failed: " << b.failure;
  if (a.values.size() != b.values.size())
    return ::testing::AssertionFailure() << "lengths " << a.values.size() << " vs " << b.values.size();
  for (std::size_t k = 0; k < a.values.size(); ++k)
    if (std::memcmp(&a.values[k], &b.values[k], sizeof(double)) != 0)
      return ::testing::AssertionFailure() << "first difference at value " << k << ": " << a.values[k] << " vs "
                                           << b.values[k];
  return ::testing::AssertionSuccess();
}
}  // namespace

void expect_deterministic(const std::function<Trace(int object, int variant)>& run) {
  const Trace solo[2] = {run(0, 0), run(0, 1)};
  for (const Trace& t : solo) ASSERT_EQ(t.failure, "");
  EXPECT_TRUE(same(solo[0], run(0, 0))) << "a second run on one object differs (run state kept in the object?)";
  EXPECT_TRUE(same(solo[0], run(1, 0))) << "a second object gives a different run";
  Trace parallel[2][2];
  std::thread threads[2];
  for (int v = 0; v < 2; ++v)
    threads[v] = std::thread([&, v] { for (Trace& t : parallel[v]) t = run(0, v); });
  for (std::thread& t : threads) t.join();
  for (int v = 0; v < 2; ++v)
    for (const Trace& t : parallel[v])
      EXPECT_TRUE(same(solo[v], t)) << "concurrent runs on one shared object differ from the solo run (variant " << v
                                    << "): run state must live outside the object";
}

Given with(Given g, const std::string& name, ParameterValue v) {
  g[name] = std::move(v);
  return g;
}
std::string describe(const Given& g) {
  std::string s;
  for (const auto& [k, v] : g) s += (s.empty() ? "" : ", ") + k + "=" + to_string(v);
  return s.empty() ? "(defaults)" : s;
}
std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4e", v);
  return b;
}
void report(const std::string& what, const std::string& text) {
  std::printf("[ measured ] %s: %s\n", what.c_str(), text.c_str());
  ::testing::Test::RecordProperty(what, text);
}

// =============================================================================================
// Handshake
TEST(Handshake, LoadsWithCurrentAbiAsTheKind) {
  ASSERT_TRUE(plugin()) << "PluginRegistry::load_file(" << file() << ") failed: " << state().load_error;
  const Subject& s = state().subject;
  EXPECT_EQ(desc().interface, s.kind.interface) << "the plugin implements " << desc().interface;
  EXPECT_EQ(desc().kind, s.kind.kind);
  EXPECT_EQ(desc().interface_layout, s.layout) << "the kind's handshake entry differs: rebuild against this SDK";
  EXPECT_TRUE(static_cast<bool>(desc().make)) << "no factory";
  EXPECT_NO_THROW(PluginRegistry::check_kind(*plugin(), s.kind, s.layout));
  // load_file has compared the plugin's exported handshake; read it again to show it here.
  const PluginAbi theirs = plugin()->library.get_alias<PluginAbi()>("ntrailer_plugin_abi")();
  const PluginAbi ours = current_abi();
  EXPECT_EQ(theirs.api_version, ours.api_version);
  EXPECT_EQ(theirs.descriptor_size, ours.descriptor_size);
  EXPECT_EQ(theirs.descriptor_align, ours.descriptor_align);
}

TEST(Handshake, IdentityIsComplete) {
  REQUIRE_PLUGIN();
  EXPECT_TRUE(valid_plugin_name(desc().name)) << "name '" << desc().name << "' must be non-empty, of [a-z0-9_]";
  EXPECT_FALSE(desc().version.empty()) << "kVersion";
  EXPECT_FALSE(desc().description.empty()) << "kDescription";
  EXPECT_FALSE(desc().citation.empty()) << "kCitation";
  RecordProperty("plugin_name", desc().name);
  RecordProperty("plugin_version", desc().version);
}

TEST(Handshake, FileNameIsTheOneTheRegistrySearches) {
  REQUIRE_PLUGIN();
  EXPECT_EQ(file().filename().string(), plugin_file_name(desc().kind, desc().name))
      << "PluginRegistry::load<" << desc().kind << ">(\"" << desc().name << "\") would not find this file";
}

// =============================================================================================
// Self-description
TEST(SelfDescription, EveryParameterHasDescriptionAndValidDefault) {
  REQUIRE_PLUGIN();
  std::set<std::string> names;
  for (const ParameterSpec& s : specs()) {
    SCOPED_TRACE("parameter '" + s.name + "'");
    EXPECT_FALSE(s.name.empty());
    EXPECT_TRUE(names.insert(s.name).second) << "declared twice";
    EXPECT_FALSE(s.description.empty()) << "no description";
    ASSERT_TRUE(s.default_value.has_value()) << "no default";
    EXPECT_EQ(s.violation(*s.default_value), "") << "the default violates its own spec: " << s.describe();
    if (s.min && s.max) {
      EXPECT_LE(*s.min, *s.max) << "empty range";
    }
    EXPECT_FALSE(s.describe().empty());
  }
}

TEST(SelfDescription, DefaultsAndGivenValuesConstruct) {
  REQUIRE_PLUGIN();
  EXPECT_TRUE(works({})) << "the declared defaults must construct a working object";
  EXPECT_TRUE(works(given()));
}

// =============================================================================================
// Parameters
TEST(Parameters, EveryDeclaredBoundEnforced) {
  REQUIRE_PLUGIN();
  int bounds = 0;
  for (const ParameterSpec& s : specs()) {
    if (s.type != ParameterType::Real && s.type != ParameterType::Integer) continue;
    const auto check = s.type == ParameterType::Real ? check_real_bound : check_integer_bound;
    if (s.min) check(s, *s.min, s.min_exclusive, -1.0), ++bounds;
    if (s.max) check(s, *s.max, s.max_exclusive, +1.0), ++bounds;
  }
  report("bounds checked", std::to_string(bounds));
}

TEST(Parameters, TextChoicesEnforced) {
  REQUIRE_PLUGIN();
  for (const ParameterSpec& s : specs()) {
    if (s.type != ParameterType::Text || s.choices.empty()) continue;
    SCOPED_TRACE(s.describe());
    EXPECT_NE(std::find(s.choices.begin(), s.choices.end(), std::get<std::string>(*s.default_value)), s.choices.end());
    EXPECT_TRUE(rejected(with(given(), s.name, std::string("not-a-declared-choice"))));
    EXPECT_TRUE(rejected(with(given(), s.name, std::string(""))));
    for (const auto& c : s.choices) EXPECT_TRUE(works(with(given(), s.name, c)));
  }
}

TEST(Parameters, UnknownNamesWrongTypesAndNonFiniteRejected) {
  REQUIRE_PLUGIN();
  EXPECT_TRUE(rejected(with(given(), "no_such_parameter_xyz", 1.0)));
  for (const ParameterSpec& s : specs()) {
    SCOPED_TRACE(s.describe());
    std::vector<ParameterValue> wrong;
    switch (s.type) {
      case ParameterType::Real:
        wrong = {std::numeric_limits<double>::quiet_NaN(), kInf, -kInf, std::string("1.0"), true};
        break;
      case ParameterType::Integer: wrong = {1.5, std::string("1"), true}; break;
      case ParameterType::Boolean: wrong = {1.0, 1L, std::string("true")}; break;
      case ParameterType::Text: wrong = {1.0, 1L, true}; break;
      case ParameterType::Table: wrong = {1.0, 1L, true, std::string("[[0, 0]]")}; break;
    }
    for (const ParameterValue& v : wrong) EXPECT_TRUE(rejected(with(given(), s.name, v)));
  }
}

bool parse_arguments(int& argc, char** argv, const ArgumentHandler& own, const char* usage) {
  ::testing::InitGoogleTest(&argc, argv);  // removes the gtest flags
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const std::function<std::string()> next = [&]() -> std::string {
      if (i + 1 >= argc) std::exit((std::fprintf(stderr, "%s needs a value\n", a.c_str()), 2));
      return argv[++i];
    };
    if (parse_common_argument(a, next) || (own && own(a, next))) continue;
    std::fprintf(stderr, "unknown argument '%s'\nusage: %s %s\n", a.c_str(), argv[0], usage);
    return false;
  }
  return true;
}

int suite_main(int argc, char** argv, Subject s) {
  if (!parse_arguments(argc, argv, nullptr, "--plugin LIB [--param NAME=VALUE]...")) return 2;
  if (!load_subject(std::move(s), argv[0])) return 2;
  return RUN_ALL_TESTS();
}

}  // namespace ntrailer::conformance
