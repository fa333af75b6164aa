#include "config.hpp"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <set>
#include <sstream>

#include "ntrailer/error.hpp"
#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/shortest.hpp"
#include "schema.hpp"
#include "yaml_view.hpp"
#include "ntrailer/unicycle_reference.hpp"

namespace ntrailer {

std::string validate_run_name(std::string_view name) {
  // [A-Za-z0-9_+][A-Za-z0-9._+-]{0,127}, checked without a std::regex (start-up: docs/performance.md)
  const auto plain = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '+';
  };
  if (!name.empty() && name.size() <= 128 && plain(name[0]) &&
      std::all_of(name.begin(), name.end(), [&](char c) { return plain(c) || c == '.' || c == '-'; }))
    return "";
  return "'" + std::string(name) + "' is not a plain file name (1-128 of A-Z a-z 0-9 . _ - +, not starting with . or -); "
         "use --out to choose the output folder";
}

namespace {

constexpr double kMaxSamples = 1e9;  // control samples of one run (horizon / sample_period)

/// The view at a key path below `root`, if present.
/// (Views are never assigned: assigning a YAML::Node overwrites the node it refers to.)
std::optional<YamlView> find(const YamlView& root, const std::string& path) {
  const auto dot = path.find('.');
  const std::string head = path.substr(0, dot);
  if (!root.node().IsMap()) return std::nullopt;
  const auto child = root.maybe(head.c_str());
  if (!child || dot == std::string::npos) return child;
  return find(*child, path.substr(dot + 1));
}

/// Reads the keys of the map `v` (the schema's children of `parent`) in schema order.
void read_map(const YamlView& v, const std::string& parent, ReadContext& ctx) {
  const auto keys = children(parent);
  std::vector<std::string> names;
  for (const SchemaKey* k : keys) names.push_back(k->name());
  v.expect_map(names);
  for (const SchemaKey* k : keys) {
    const auto x = v.maybe(k->name().c_str());
    if (!x) {
      const std::string other = k->required_unless.substr(k->required_unless.rfind('.') + 1);
      if (k->required && (k->required_unless.empty() || !v.maybe(other.c_str())))
        v.fail("missing required key '" + k->name() + "'");
      continue;
    }
    ctx.given.insert(k->path);
    if (k->read_first) continue;  // read already
    if (k->read) k->read(*x, ctx);
    if (k->kind == KeyKind::Map) read_map(*x, k->path, ctx);
  }
}

/// The grid of control samples must fit the horizon and the logging period; sizes stay runnable.
void check_grid(Config& c, const YamlView& root, const ReadContext& ctx) {
  const double h = c.simulation.sample_period;
  const YamlView at_h = find(root, "controller.sample_period").value_or(*find(root, "controller"));
  const double steps = c.simulation.horizon / h;
  if (!(steps <= kMaxSamples))
    (ctx.given.count("horizon") ? *find(root, "horizon") : at_h)
        .fail("the horizon (" + shortest(c.simulation.horizon) + " s) has " + shortest(steps) + " control samples of " +
              shortest(h) + " s; at most " + shortest(kMaxSamples) + " can run");
  if (steps < 1.0 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-6 * steps)
    at_h.fail("the horizon (" + shortest(c.simulation.horizon) + " s) must be a positive multiple of the sample period (" +
              shortest(h) + " s)");
  const auto log_key = find(root, "simulation.log_period");
  if (!log_key)  // default: ~10 ms, at most the horizon
    c.simulation.log_period = std::min(std::max(1.0, std::round(0.01 / h)), std::round(steps)) * h;
  const double ratio = c.simulation.log_period / h;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6)
    (log_key ? *log_key : at_h).fail("log_period must be a positive multiple of controller.sample_period");
  if (ratio > steps + 0.5)
    log_key->fail("log_period (" + shortest(c.simulation.log_period) + " s) must not exceed the horizon (" +
                  shortest(c.simulation.horizon) + " s)");
}

/// Beside controller.plugin: its default parameters unless given; the cascade's keys refused.
void check_controller_keys(Config& c, const YamlView& root, const ReadContext& ctx) {
  if (!c.controller_plugin.plugin) return;
  if (!ctx.given.count("controller.params"))  // the plugin's defaults
    c.controller_plugin.params =
        resolve_parameters(c.controller_plugin.plugin->descriptor->parameters, {}, find(root, "controller")->where());
  for (const char* k : {"controller.gains", "controller.tracker", "controller.estimators", "controller.folding_avoidance"})
    if (ctx.given.count(k))
      find(root, k)->fail("a key of the cascade; controller.plugin '" + c.controller_plugin.plugin->descriptor->name +
                          "' does not take it");
}

/// The view at `key` ("points.3": a map key, then a sequence index) below `v`, as deep as it exists.
YamlView locate(const YamlView& v, const std::string& key) {
  const auto dot = key.find('.');
  const std::string head = key.substr(0, dot), rest = dot == std::string::npos ? "" : key.substr(dot + 1);
  const bool index = !head.empty() && head.find_first_not_of("0123456789") == std::string::npos;
  if (v.node().IsMap() && v.has(head.c_str())) return rest.empty() ? v.at(head.c_str()) : locate(v.at(head.c_str()), rest);
  if (v.node().IsSequence() && index && std::stoul(head) < v.size())
    return rest.empty() ? v.item(std::stoul(head)) : locate(v.item(std::stoul(head)), rest);
  return v;
}

/// reference.plugin's reference for this run (its horizon, the vehicle's lengths, the config's
/// folder): built here, so bad input is an input error at its parameter's key.
void build_reference(Config& c, const YamlView& root, const ReadContext& ctx) {
  const std::string& name = c.reference_plugin.plugin->descriptor->name;
  for (const char* k : {"reference.omega", "reference.v", "reference.initial"})
    if (ctx.given.count(k))
      find(root, k)->fail("a key of the unicycle form; reference.plugin '" + name + "' takes params instead");
  const YamlView ref = *find(root, "reference");
  if (!ctx.given.count("reference.params"))  // the plugin's defaults
    c.reference_plugin.params = resolve_parameters(c.reference_plugin.plugin->descriptor->parameters, {}, ref.where());
  try {
    const auto factory = PluginRegistry::make<ReferenceFactory>(c.reference_plugin.plugin, c.reference_plugin.params);
    std::unique_ptr<Reference> made = factory->make(ReferenceContext{c.simulation.horizon, c.lengths, c.file.parent_path()});
    // The reference's code lives in the plugin's library: the factory (keeping it loaded) outlives it.
    c.built_reference = std::shared_ptr<const Reference>(made.release(), [factory](const Reference* r) { delete r; });
  } catch (const ReferenceInputError& e) {
    const YamlView at = locate(find(root, "reference.params").value_or(ref), e.key);
    at.fail((at.path() == "reference" || at.path() == "reference.params" ? e.key + ": " : "") +
            (e.where.empty() ? "" : e.where + ": ") + e.what() + " (reference '" + name + "')");
  } catch (const std::invalid_argument& e) {
    ref.fail(std::string(e.what()) + " (reference '" + name + "')");
  }
}

/// plant.actuator.governor: it keeps the command within the actuator's bounds (it needs one) and
/// re-times the reference the cascade reads per sample (a controller.plugin previews its own copy).
void check_governor(const Config& c, const YamlView& root) {
  if (!c.governor || !c.governor_enabled) return;
  const YamlView at = *find(root, "plant.actuator.governor");
  const ActuatorLimits& l = *c.actuator;
  if (!std::isfinite(l.omega_max) && !std::isfinite(l.v_max) && !std::isfinite(l.omega_rate_max) &&
      !std::isfinite(l.v_rate_max))
    at.fail("the governor needs a bound in plant.actuator (omega_max, v_max, omega_rate_max or v_rate_max); "
            "there is none to keep the command within");
  if (c.controller_plugin.plugin)
    at.fail("the governor re-times the reference the cascade reads at each sample; controller.plugin '" +
            c.controller_plugin.plugin->descriptor->name + "' previews the reference itself");
}

/// What the keys imply together: the alternatives resolved, cross-key rules checked.
void resolve(Config& c, const YamlView& root, const ReadContext& ctx) {
  const std::size_t N = c.lengths.size();
  if (c.plant_model == "off_axle" && c.hitch_offsets.empty())
    find(root, "plant")->fail("plant.model off_axle needs hitch_offsets (one per trailer)");
  if (c.model_lengths.empty()) c.model_lengths = c.lengths;
  check_controller_keys(c, root, ctx);
  check_governor(c, root);
  check_grid(c, root, ctx);
  const YamlView ref = *find(root, "reference");
  if (c.reference_plugin.plugin) build_reference(c, root, ctx);
  else if (const std::string why = UnicycleReference::infeasible(c.omega_t, c.v_t, c.simulation.horizon); !why.empty())
    ref.fail(why);
  if (c.near_reference) {  // β = β_t(0) (flatness), q̄ = q̄_t(0) + offset
    std::shared_ptr<const Reference> r = c.built_reference;
    if (!r) r = std::make_shared<const UnicycleReference>(c.omega_t, c.v_t, c.ref_start, 0.0);
    const auto beta_t = feasible_configuration(*r, c.lengths, 0.0).beta;
    const Posture<double> start = r->posture(0.0);
    std::copy(beta_t.begin(), beta_t.end(), c.q0.begin());
    c.q0[N] = start.theta + c.near_reference->theta;
    c.q0[N + 1] = start.x + c.near_reference->x;
    c.q0[N + 2] = start.y + c.near_reference->y;
  }
}

/// Writes the keys below `parent` that a resolved config holds.
void emit_map(YAML::Emitter& e, const Config& c, const std::string& parent) {
  for (const SchemaKey* k : children(parent)) {
    if ((k->written && !k->written(c)) || (k->kind != KeyKind::Map && !k->emit)) continue;
    e << YAML::Key << k->name() << YAML::Value;
    if (k->kind != KeyKind::Map) {
      k->emit(e, c);
      continue;
    }
    if (k->flow) e << YAML::Flow;
    e << YAML::BeginMap;
    emit_map(e, c, k->path);
    e << YAML::EndMap;
  }
}

}  // namespace

struct ReadCache::Last {
  std::uint64_t base = 0;                       // ParsedYaml::id()
  PluginRegistry* registry = nullptr;           // the registry the plugins were found in
  std::vector<std::filesystem::path> extra;     // extra_plugin_paths
  std::vector<std::string> overrides;
  Config config;                                // the keys read, before resolve()
  std::set<std::string> given;
};
ReadCache::ReadCache() = default;
ReadCache::~ReadCache() = default;

namespace {

/// The keys of the tree read into `ctx` (read_config without the cross-key rules); the registry used.
/// `local` is the registry of the config's own search path when `reuse` does not search it.
PluginRegistry& read_keys(const YamlView& root, const std::filesystem::path& file,
                          const std::vector<std::filesystem::path>& extra_plugin_paths, PluginRegistry* reuse,
                          std::optional<PluginRegistry>& local, ReadContext& ctx) {
  Config& c = ctx.config;
  c.file = file;
  // plugin_path first: it decides where the plugins below are found.
  for (const SchemaKey& k : config_schema())
    if (k.read_first)
      if (const auto v = find(root, k.path)) k.read(*v, ctx);
  std::vector<std::filesystem::path> extra = extra_plugin_paths;
  extra.insert(extra.end(), c.plugin_path.begin(), c.plugin_path.end());
  local.emplace(extra);
  PluginRegistry& reg = reuse && reuse->search_path() == local->search_path() ? *reuse : *local;
  c.search_path = reg.search_path();
  ctx.plugins = &reg;
  read_map(root, "", ctx);
  if (!ctx.given.count("name")) {
    c.name = file.stem().string();
    if (const std::string why = validate_run_name(c.name); !why.empty())
      throw InputError(file.string() + ": name: the default name, the file's stem, " + why + "; give a name: key");
  }
  return reg;
}

/// A config from its tree (overrides applied; `src` names the file and the overridden keys).
Config read_config(const YAML::Node& root_node, const std::shared_ptr<const YamlSource>& src,
                   const std::filesystem::path& file, const std::vector<std::filesystem::path>& extra_plugin_paths,
                   PluginRegistry* reuse) {
  const YamlView root(root_node, "", src);
  Config c;
  ReadContext ctx{c, nullptr, {}};
  std::optional<PluginRegistry> local;
  read_keys(root, file, extra_plugin_paths, reuse, local, ctx);
  resolve(c, root, ctx);
  return c;
}

/// The schema key that `key` is or lies below ("plant.initial.beta.0": plant.initial.beta), or nullptr.
const SchemaKey* key_at_or_above(std::string key) {
  for (;;) {
    if (const SchemaKey* k = find_key(key)) return k;
    const auto dot = key.rfind('.');
    if (dot == std::string::npos) return nullptr;
    key.resize(dot);
  }
}

/// The schema keys, in schema order, of the overrides that differ from the last read's, if they
/// are all leaves, or below one (a list's entry), with the same key text (else none: the tree is
/// read in full).
std::optional<std::vector<const SchemaKey*>> changed_leaves(const std::vector<std::string>& now,
                                                            const std::vector<std::string>& last) {
  if (now.size() != last.size()) return std::nullopt;
  std::vector<const SchemaKey*> leaves;
  for (std::size_t i = 0; i < now.size(); ++i) {
    if (now[i] == last[i]) continue;
    const std::size_t eq = now[i].find('=');
    const SchemaKey* k = eq == std::string::npos ? nullptr : key_at_or_above(now[i].substr(0, eq));
    if (!k || !k->leaf || last[i].compare(0, eq + 1, now[i], 0, eq + 1) != 0) return std::nullopt;
    leaves.push_back(k);
  }
  std::sort(leaves.begin(), leaves.end());  // config_schema() order: a fresh read meets the first bad one first
  leaves.erase(std::unique(leaves.begin(), leaves.end()), leaves.end());
  return leaves;
}

/// The config of `root` from the cache's last read when only leaves changed (none otherwise): the
/// keys read before them and after them are those of the last read, since nothing they depend on changed.
std::optional<Config> read_again(const ReadCache::Last& last, const YamlView& root, const std::vector<std::string>& overrides) {
  const auto leaves = changed_leaves(overrides, last.overrides);
  if (!leaves) return std::nullopt;
  Config c = last.config;
  ReadContext ctx{c, last.registry, last.given};
  for (const SchemaKey* k : *leaves) {
    const auto v = find(root, k->path);
    if (!v) return std::nullopt;
    k->read(*v, ctx);
  }
  resolve(c, root, ctx);
  return c;
}

}  // namespace

Config load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                   const std::vector<std::filesystem::path>& extra_plugin_paths, PluginRegistry* reuse) {
  auto src = std::make_shared<YamlSource>();
  const YAML::Node root = load_yaml(file.string(), overrides, *src);
  return read_config(root, src, file, extra_plugin_paths, reuse);
}

Config load_config(const ParsedYaml& base, const std::vector<std::string>& overrides,
                   const std::vector<std::filesystem::path>& extra_plugin_paths, PluginRegistry* reuse,
                   const std::function<void(const YAML::Node&)>& read, ReadCache* cache) {
  auto src = std::make_shared<YamlSource>();
  const ParsedYaml::Overridden tree(base, overrides, *src);
  if (read) read(tree.root());
  if (!cache || !reuse) return read_config(tree.root(), src, base.file(), extra_plugin_paths, reuse);
  const YamlView root(tree.root(), "", src);
  ReadCache::Last* last = cache->last.get();
  if (last && last->base == base.id() && last->registry == reuse && last->extra == extra_plugin_paths)
    if (auto c = read_again(*last, root, overrides)) return std::move(*c);
  auto kept = std::make_unique<ReadCache::Last>();
  ReadContext ctx{kept->config, nullptr, {}};
  std::optional<PluginRegistry> local;
  const bool reused = &read_keys(root, base.file(), extra_plugin_paths, reuse, local, ctx) == reuse;
  Config c = kept->config;
  resolve(c, root, ctx);
  if (reused) {  // the plugins of a local registry would not outlive this call's registry
    kept->base = base.id();
    kept->registry = reuse;
    kept->extra = extra_plugin_paths;
    kept->overrides = overrides;
    kept->given = std::move(ctx.given);
    cache->last = std::move(kept);
  }
  return c;
}

std::string to_yaml(const Config& c) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::Comment("fully resolved by ntrailer: every default filled in; plugin versions are checked when rerun");
  e << YAML::BeginMap;
  emit_map(e, c, "");
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

const Controller& RunSetup::active() const {
  if (whole_vehicle) return *whole_vehicle;
  return *controller;
}

ClosedLoop RunSetup::loop() const {
  return ClosedLoop{*plant, *reference, active(), q0, options, noise, actuator, footprint, governor, notices.get()};
}

namespace {
/// controller.plugin's Controller, built for this run's lengths, period and reference.
void instantiate_plugin_controller(const Config& c, RunSetup& r) {
  try {
    r.factory = PluginRegistry::make<ControllerFactory>(c.controller_plugin.plugin, c.controller_plugin.params);
    r.whole_vehicle = r.factory->make(
        ControllerContext{c.model_lengths, c.simulation.sample_period, r.reference.get(), c.simulation.horizon,
                          c.actuator.value_or(ActuatorLimits{}), c.hitch_offsets, r.notices.get()});
  } catch (const InputError&) {
    throw;
  } catch (const ControllerInputError& e) {  // a parameter refused beside the others: at its place
    const auto at = c.controller_plugin.where.find(e.key);
    throw InputError((at != c.controller_plugin.where.end() ? at->second : c.file.string() + ": controller.params." + e.key) +
                     ": " + e.what() + " (controller '" + c.controller_plugin.plugin->descriptor->name + "')");
  } catch (const std::exception& e) {  // a combination the declared bounds cannot express
    throw InputError(c.file.string() + ": controller: " + e.what() + " (controller '" +
                     c.controller_plugin.plugin->descriptor->name + "')");
  }
}
}  // namespace


RunSetup instantiate(const Config& c) {
  RunSetup r;
  r.notices = std::make_unique<RunNotices>(
      [name = c.name](const std::string& text) { std::fprintf(stderr, "%s: note: %s\n", name.c_str(), text.c_str()); });
  if (c.plant_model == "off_axle") r.plant = std::make_unique<OffAxleNTrailer>(c.lengths, c.hitch_offsets);
  else r.plant = std::make_unique<StandardNTrailer>(c.lengths);
  r.reference = c.built_reference ? c.built_reference
                                  : std::make_shared<const UnicycleReference>(c.omega_t, c.v_t, c.ref_start, c.simulation.horizon);
  r.q0 = c.q0;
  r.options = c.simulation;
  r.noise = c.noise;
  r.actuator = c.actuator;
  r.footprint = c.footprint;
  if (c.governor && c.governor_enabled) r.governor = c.governor;
  if (c.controller_plugin.plugin) {
    instantiate_plugin_controller(c, r);
    return r;
  }
  ControllerModel m;
  for (int i = 0; i < c.trailers(); ++i) m.modules.push_back({c.model_lengths[i], c.gains[i]});
  m.folding_avoidance = c.folding_avoidance;
  m.sigma = r.reference->sigma(0.0);
  m.path_speed = r.reference->path_speed();
  m.sample_period = c.simulation.sample_period;
  m.tracker_name = c.tracker.plugin->descriptor->name;
  for (const auto& e : c.estimators) m.estimator_names.push_back(e.plugin->descriptor->name);
  std::vector<std::shared_ptr<const BetaDotEstimator>> est;
  try {
    for (const auto& e : c.estimators) est.push_back(PluginRegistry::make<BetaDotEstimator>(e.plugin, e.params));
    r.controller = std::make_unique<CascadeController>(
        m, PluginRegistry::make<Tracker>(c.tracker.plugin, c.tracker.params), std::move(est));
  } catch (const PluginError& e) {  // an object that breaks its kind's contract (e.g. a negative size)
    throw InputError(c.file.string() + ": controller: " + e.what());
  } catch (const InputError&) {
    throw;
  } catch (const ControllerError& e) {  // the module's key path: controller.estimators.<i − 1>
    const std::string key = e.module() > 0 ? "controller.estimators." + std::to_string(e.module() - 1) : "controller";
    throw InputError(c.file.string() + ": " + key + ": " + e.what() + " (tracker '" + c.tracker.plugin->descriptor->name +
                     "')");
  } catch (const std::exception& e) {  // a combination the declared bounds cannot express
    throw InputError(c.file.string() + ": controller: " + e.what() + " (tracker '" + c.tracker.plugin->descriptor->name +
                     "')");
  }
  return r;
}

}  // namespace ntrailer
