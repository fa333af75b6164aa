// Plugin loading: found, not found (every path listed), wrong version, not a plugin, parameters,
// kinds by interface name, capabilities, bad files on the search path, unsearchable folders,
// plugin names, negative sizes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "ntrailer/error.hpp"
#include "ntrailer/capabilities/outer_law.hpp"
#include "ntrailer/plugin_registry.hpp"

using namespace ntrailer;

namespace {
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}
}  // namespace

TEST(Plugins, BuiltinFolderHoldsTheInTreePlugins) {
  PluginRegistry reg;
  auto vfo = reg.load<Tracker>("vfo");
  EXPECT_EQ(vfo->descriptor->name, "vfo");
  EXPECT_EQ(vfo->descriptor->kind, "tracker");
  EXPECT_EQ(vfo->descriptor->interface, "ntrailer.tracker/2");
  EXPECT_FALSE(vfo->descriptor->version.empty());
  EXPECT_FALSE(vfo->descriptor->citation.empty());
  EXPECT_EQ(reg.load<Tracker>("vfo").get(), vfo.get());  // loaded once
  auto f = reg.load<BetaDotEstimator>("filtered");
  EXPECT_EQ(f->descriptor->kind, "estimator");
  EXPECT_EQ(f->descriptor->interface, "ntrailer.estimator/2");
  bool saw_vfo = false, saw_zero = false;
  const PluginDiscovery found = reg.discover();
  EXPECT_TRUE(found.problems.empty());
  for (const auto& p : found.plugins) {
    saw_vfo = saw_vfo || p->descriptor->name == "vfo";
    saw_zero = saw_zero || p->descriptor->name == "zero";
  }
  EXPECT_TRUE(saw_vfo && saw_zero);
}

TEST(Plugins, MissingPluginListsEveryPathSearched) {
  PluginRegistry reg({"/nonexistent/a", "/nonexistent/b"});
  const std::string m = message_of([&] { reg.load<Tracker>("no_such_tracker"); });
  EXPECT_NE(m.find("no tracker plugin 'no_such_tracker'"), std::string::npos) << m;
  EXPECT_NE(m.find("/nonexistent/a/libntrailer_tracker_no_such_tracker.so"), std::string::npos) << m;
  EXPECT_NE(m.find("/nonexistent/b/libntrailer_tracker_no_such_tracker.so"), std::string::npos) << m;
  EXPECT_NE(m.find((PluginRegistry::builtin_folder() / "libntrailer_tracker_no_such_tracker.so").string()),
            std::string::npos) << m;
}

TEST(Plugins, EnvironmentVariableIsSearchedAfterExplicitPaths) {
  setenv("NTRAILER_PLUGIN_PATH", "/env/one:/env/two", 1);
  PluginRegistry reg({"/cli"});
  unsetenv("NTRAILER_PLUGIN_PATH");
  ASSERT_EQ(reg.search_path().size(), 4u);
  EXPECT_EQ(reg.search_path()[0], "/cli");
  EXPECT_EQ(reg.search_path()[1], "/env/one");
  EXPECT_EQ(reg.search_path()[2], "/env/two");
  EXPECT_EQ(reg.search_path()[3], PluginRegistry::builtin_folder());
}

TEST(Plugins, WrongVersionIsRefusedNamingBothVersions) {
  PluginRegistry reg;
  const std::string m = message_of([&] { reg.load_file(NTRAILER_FIXTURE_BAD_VERSION); });
  EXPECT_NE(m.find("incompatible plugin"), std::string::npos) << m;
  EXPECT_NE(m.find("API " + std::to_string(kPluginApiVersion + 1000)), std::string::npos) << m;
  EXPECT_NE(m.find("expects API " + std::to_string(kPluginApiVersion)), std::string::npos) << m;
}

TEST(Plugins, LibraryWithoutEntryPointsIsNotAPlugin) {
  PluginRegistry reg;
  const std::string m = message_of([&] { reg.load_file(NTRAILER_FIXTURE_NOT_A_PLUGIN); });
  EXPECT_NE(m.find("is not an ntrailer plugin"), std::string::npos) << m;
  const std::string m2 = message_of([&] { reg.load_file("/nonexistent/libx.so"); });
  EXPECT_NE(m2.find("cannot load plugin /nonexistent/libx.so"), std::string::npos) << m2;
}

TEST(Plugins, ParametersAreValidatedBeforeThePluginSeesThem) {
  PluginRegistry reg;
  const auto& specs = reg.load<Tracker>("vfo")->descriptor->parameters;
  const ParameterValues d = resolve_parameters(specs, {}, "tracker");
  EXPECT_EQ(d.real("k_a"), 2.0);
  EXPECT_EQ(d.real("k_p"), 1.0);
  EXPECT_EQ(resolve_parameters(specs, {{"k_a", 3L}}, "tracker").real("k_a"), 3.0);  // integer → real
  const std::string neg = message_of([&] { resolve_parameters(specs, {{"k_a", -1.0}}, "tracker"); });
  EXPECT_NE(neg.find("tracker.k_a = -1: must be > 0"), std::string::npos) << neg;
  const std::string unk = message_of([&] { resolve_parameters(specs, {{"k_b", 1.0}}, "tracker"); });
  EXPECT_NE(unk.find("unknown parameter; declared: k_a k_p"), std::string::npos) << unk;
  const std::string typ = message_of([&] { resolve_parameters(specs, {{"k_a", std::string("x")}}, "tracker"); });
  EXPECT_NE(typ.find("must be a real number"), std::string::npos) << typ;
  const auto& fspecs = reg.load<BetaDotEstimator>("filtered")->descriptor->parameters;
  const std::string ch = message_of([&] { resolve_parameters(fspecs, {{"discretisation", std::string("zoh")}}, "e"); });
  EXPECT_NE(ch.find("must be one of 'exact' 'tustin' 'backward_euler'"), std::string::npos) << ch;
}

TEST(Plugins, ObjectsKeepTheirLibraryLoaded) {
  std::shared_ptr<Tracker> t;
  {
    PluginRegistry reg;
    auto p = reg.load<Tracker>("vfo");
    t = PluginRegistry::make<Tracker>(p, resolve_parameters(p->descriptor->parameters, {}, "t"));
  }  // registry and LoadedPlugin handle gone; the tracker's deleter still owns the library
  ReferenceSample<double> ref{{0, 0, 0}, {0.1, 0.2, 0}, {0, 0, 0}, 0.2, 0.1};
  TrackerInput<double> in{ref, {0, -0.1, 0.1}, 0.0, 1.0};
  std::vector<Atan2cMemory> mem(t->memory_size());
  TrackerContext<double> ctx({}, {}, mem, true);
  const auto out = t->evaluate(in, ctx);
  EXPECT_TRUE(std::isfinite(out.omega) && std::isfinite(out.v));
}

namespace {
/// A fresh folder under the system's temporary folder, removed at the end of the test.
struct TempFolder {
  std::filesystem::path path;
  explicit TempFolder(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("ntrailer_test_" + name + "_" + std::to_string(getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::permissions(path, std::filesystem::perms::owner_all, ec);
    std::filesystem::remove_all(path, ec);
  }
};

/// A copy of the first `bytes` bytes of `from` (all of it when bytes < 0).
void copy_prefix(const std::filesystem::path& from, const std::filesystem::path& to, long bytes = -1) {
  std::ifstream in(from, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes >= 0) data.resize(static_cast<std::size_t>(bytes));
  std::ofstream(to, std::ios::binary) << data;
}

std::vector<std::string> names_of(const PluginDiscovery& d) {
  std::vector<std::string> n;
  for (const auto& p : d.plugins) n.push_back(p->descriptor->kind + "/" + p->descriptor->name);
  return n;
}
}  // namespace

TEST(Plugins, KindsAreKeyedByInterfaceName) {
  PluginRegistry reg;
  const auto vfo = reg.load<Tracker>("vfo");
  const std::string m = message_of([&] { PluginRegistry::make<BetaDotEstimator>(vfo, {}); });
  EXPECT_NE(m.find("is tracker 'vfo' (interface ntrailer.tracker/2), expected a estimator (interface "
                   "ntrailer.estimator/2)"), std::string::npos) << m;
  EXPECT_EQ(kind_of<Tracker>().interface, "ntrailer.tracker/2");
  EXPECT_EQ(plugin_file_name(kind_of<BetaDotEstimator>(), "levant"), "libntrailer_estimator_levant.so");
  // A file named as an estimator that holds a tracker is refused by name and by interface.
  TempFolder dir("kinds");
  copy_prefix(NTRAILER_BUILTIN_VFO, dir.path / "libntrailer_estimator_vfo.so");
  PluginRegistry other({dir.path});
  const std::string w = message_of([&] { other.load<BetaDotEstimator>("vfo"); });
  EXPECT_NE(w.find("declares tracker 'vfo', expected estimator 'vfo'"), std::string::npos) << w;
  const PluginDiscovery d = other.discover();
  ASSERT_EQ(d.problems.size(), 1u);
  EXPECT_NE(d.problems[0].reason.find("which the loader looks for as libntrailer_tracker_vfo.so"), std::string::npos)
      << d.problems[0].reason;
}

TEST(Plugins, CapabilitiesAreDeclaredByTheTrackersThemselves) {
  PluginRegistry reg;
  const auto* vfo = PluginRegistry::capability<OuterLawCapability>(*reg.load<Tracker>("vfo"));
  const auto* kan = PluginRegistry::capability<OuterLawCapability>(*reg.load<Tracker>("kanayama"));
  ASSERT_TRUE(vfo && kan);
  EXPECT_EQ(PluginRegistry::capability<OuterLawCapability>(*reg.load<Tracker>("dfl")), nullptr);
  // poles −2, −1: k_a + k_p = c_θ = 3, k_a k_p = c_y v = 2
  const OuterLawRealisation r = vfo->realise({3.0, 10.0, 0.2});
  EXPECT_EQ(r.why_not, "");
  ASSERT_EQ(r.values.size(), 2u);
  EXPECT_EQ(r.values[0].first, "k_a");
  EXPECT_DOUBLE_EQ(r.values[0].second, 2.0);
  EXPECT_DOUBLE_EQ(r.values[1].second, 1.0);
  EXPECT_NE(vfo->realise({1.0, 10.0, 0.2}).why_not, "");  // complex poles
  const OuterLawRealisation k = kan->realise({0.4, -0.04, -0.2});  // k_θ = c_θ/|v|, k_y = c_y/v
  EXPECT_EQ(k.why_not, "");
  EXPECT_DOUBLE_EQ(k.values[0].second, 2.0);
  EXPECT_DOUBLE_EQ(k.values[1].second, 0.2);
}

TEST(Plugins, BadFilesAreReportedAndDoNotHideTheGoodOnes) {
  TempFolder dir("bad_files");
  const std::uintmax_t size = std::filesystem::file_size(NTRAILER_BUILTIN_VFO);
  copy_prefix(NTRAILER_BUILTIN_VFO, dir.path / "libntrailer_tracker_half.so", long(size / 2));
  copy_prefix(NTRAILER_BUILTIN_VFO, dir.path / "libntrailer_tracker_tail.so", long(size - 1));
  copy_prefix(NTRAILER_BUILTIN_VFO, dir.path / "libntrailer_tracker_tiny.so", 10);
  copy_prefix(NTRAILER_BUILTIN_VFO, dir.path / "libntrailer_tracker_vfo.so");
  std::ofstream(dir.path / "libntrailer_tracker_text.so") << "not a library\n";
  std::filesystem::create_directory(dir.path / "libntrailer_tracker_folder.so");
  PluginRegistry reg({dir.path});
  const PluginDiscovery d = reg.discover();  // without the file check: SIGBUS inside dlopen
  const auto names = names_of(d);
  EXPECT_NE(std::find(names.begin(), names.end(), "tracker/vfo"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "estimator/filtered"), names.end());  // later folder
  EXPECT_EQ(d.plugins.front()->file.parent_path(), std::filesystem::weakly_canonical(dir.path));
  std::map<std::string, std::string> why;
  for (const auto& p : d.problems) why[p.file.filename().string()] = p.reason;
  ASSERT_EQ(why.size(), 5u);
  EXPECT_NE(why["libntrailer_tracker_half.so"].find("truncated"), std::string::npos) << why["libntrailer_tracker_half.so"];
  EXPECT_NE(why["libntrailer_tracker_tail.so"].find("truncated"), std::string::npos) << why["libntrailer_tracker_tail.so"];
  EXPECT_NE(why["libntrailer_tracker_tiny.so"].find("smaller than an ELF header"), std::string::npos);
  EXPECT_NE(why["libntrailer_tracker_text.so"].find("not an ELF file"), std::string::npos);
  EXPECT_NE(why["libntrailer_tracker_folder.so"].find("not a regular file"), std::string::npos);
  // Choosing a bad plugin fails with the reason; the good one in the same folder still loads.
  const std::string m = message_of([&] { reg.load<Tracker>("half"); });
  EXPECT_NE(m.find("cannot load plugin"), std::string::npos) << m;
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  EXPECT_EQ(reg.load<Tracker>("vfo")->descriptor->name, "vfo");
}

TEST(Plugins, UnsearchableFolderIsSkippedWithAWarningAndTheSearchGoesOn) {
  TempFolder dir("unsearchable");
  std::filesystem::create_directory_symlink(dir.path / "loop", dir.path / "loop");  // ELOOP for anything inside
  std::vector<std::string> warnings;
  PluginRegistry reg({dir.path / "loop"}, [&](const std::string& w) { warnings.push_back(w); });
  const auto vfo = reg.load<Tracker>("vfo");  // found in the built-in folder, after the bad one
  EXPECT_EQ(vfo->file.parent_path(), std::filesystem::weakly_canonical(PluginRegistry::builtin_folder()));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("skipped plugin folder " + (dir.path / "loop").string()), std::string::npos) << warnings[0];
  const PluginDiscovery d = reg.discover();
  EXPECT_FALSE(d.plugins.empty());
  ASSERT_EQ(d.problems.size(), 1u);
  EXPECT_EQ(d.problems[0].file, dir.path / "loop");
  const std::string m = message_of([&] { reg.load<Tracker>("no_such_tracker"); });
  EXPECT_NE(m.find("(skipped: "), std::string::npos) << m;
  if (geteuid() != 0) {  // permissions bind only a non-root user (the CLI test covers root by setpriv)
    std::filesystem::create_directory(dir.path / "locked");
    std::filesystem::permissions(dir.path / "locked", std::filesystem::perms::none);
    PluginRegistry locked({dir.path / "locked"}, [&](const std::string& w) { warnings.push_back(w); });
    EXPECT_EQ(locked.load<Tracker>("vfo")->descriptor->name, "vfo");
    EXPECT_NE(warnings.back().find("Permission denied"), std::string::npos) << warnings.back();
  }
}

TEST(Plugins, PluginNamesAreRestrictedBeforeFileNamesAreBuilt) {
  for (const std::string ok : {"vfo", "morin_samson", "n2", "_"}) EXPECT_TRUE(valid_plugin_name(ok)) << ok;
  for (const std::string bad : {"", "Vfo", "../vfo", "/tmp/x", "a b", "vfo;x", "v-fo", "vfo.so"})
    EXPECT_FALSE(valid_plugin_name(bad)) << bad;
  PluginRegistry reg;
  const std::string m = message_of([&] { reg.load<Tracker>("../../tmp/evil"); });
  EXPECT_NE(m.find("tracker plugin name '../../tmp/evil': a plugin name is non-empty and of [a-z0-9_]"),
            std::string::npos) << m;
  EXPECT_EQ(m.find("searched"), std::string::npos) << "no file name may be built from it: " << m;
}

TEST(Plugins, NegativeStateOrMemorySizeIsAPluginError) {
  PluginRegistry reg({NTRAILER_FIXTURE_DIR});
  const auto p = reg.load<Tracker>("negative_state");
  const auto& specs = p->descriptor->parameters;
  EXPECT_THROW(PluginRegistry::make<Tracker>(p, resolve_parameters(specs, {}, "t")), PluginError);
  const std::string s = message_of([&] { PluginRegistry::make<Tracker>(p, resolve_parameters(specs, {}, "t")); });
  EXPECT_NE(s.find("tracker 'negative_state' declares state_size -1"), std::string::npos) << s;
  const std::string m =
      message_of([&] { PluginRegistry::make<Tracker>(p, resolve_parameters(specs, {{"memory", true}}, "t")); });
  EXPECT_NE(m.find("memory_size -3: sizes must be >= 0"), std::string::npos) << m;
}
