// The table of every key of a run config (schema.hpp). Meanings refer to docs/mathematics.md and
// the paper's equations; defaults are those of Config, SimulationOptions and MeasurementNoise.
#include "schema.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "ntrailer/shortest.hpp"
#include "plugin_block.hpp"

namespace ntrailer {

const char* to_string(KeyKind k) {
  switch (k) {
    case KeyKind::Map: return "map";
    case KeyKind::Real: return "real";
    case KeyKind::Integer: return "integer";
    case KeyKind::Boolean: return "boolean";
    case KeyKind::Choice: return "choice";
    case KeyKind::Text: return "string";
    case KeyKind::Reals: return "list of reals";
    case KeyKind::Texts: return "list of strings";
    case KeyKind::Profile: return "profile";
    case KeyKind::Plugin: return "plugin block";
    case KeyKind::Estimators: return "estimators";
    case KeyKind::Parameters: return "map of plugin parameters";
  }
  return "?";
}

std::string SchemaKey::name() const { return path.substr(path.rfind('.') + 1); }
std::string SchemaKey::parent() const {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

namespace {
std::string bound_text(const SchemaKey& k) {
  if (k.min && k.max)
    return " in " + std::string(k.min_exclusive ? "(" : "[") + shortest(*k.min) + ", " + shortest(*k.max) +
           (k.max_exclusive ? ")" : "]");
  if (k.min) return (k.min_exclusive ? " > " : " ≥ ") + shortest(*k.min);
  if (k.max) return (k.max_exclusive ? " < " : " ≤ ") + shortest(*k.max);
  return "";
}
}  // namespace

std::string SchemaKey::type_text() const {
  const std::string u = unit.empty() ? "" : " [" + unit + "]";
  switch (kind) {
    case KeyKind::Reals:
      if (count == "N") return "list(N) of reals" + bound_text(*this) + u;
      return "list of reals" + bound_text(*this) + u + (count.empty() ? "" : ", " + count + " entries");
    case KeyKind::Choice: {
      std::string s;
      for (const auto& c : choices) s += (s.empty() ? "`" : " \\| `") + c + "`";
      return s;
    }
    case KeyKind::Profile: return "profile" + u;
    case KeyKind::Estimators: return "list(N) of plugin blocks, or one plugin block";
    default: return std::string(to_string(kind)) + bound_text(*this) + u;
  }
}

std::string SchemaKey::violation(double x) const {
  if (min && max && !((min_exclusive ? x > *min : x >= *min) && (max_exclusive ? x < *max : x <= *max)))
    return "must be in" + bound_text(*this).substr(3);
  if (min && !(min_exclusive ? x > *min : x >= *min)) return std::string("must be ") + (min_exclusive ? "> " : ">= ") + shortest(*min);
  if (max && !(max_exclusive ? x < *max : x <= *max)) return std::string("must be ") + (max_exclusive ? "< " : "<= ") + shortest(*max);
  return "";
}

namespace {

/// A key under construction: chainable settings on top of SchemaKey.
struct K {
  SchemaKey k;
  K& required() { k.required = true; k.default_text.clear(); return *this; }
  K& def(std::string text) { k.default_text = std::move(text); return *this; }
  K& positive() { k.min = 0.0; k.min_exclusive = true; return *this; }
  K& nonnegative() { k.min = 0.0; return *this; }
  K& in(double lo, double hi) { k.min = lo; k.max = hi; return *this; }
  K& unit(std::string u) { k.unit = std::move(u); return *this; }
  K& count(std::string c) { k.count = std::move(c); return *this; }
  K& flow() { k.flow = true; return *this; }
  K& first() { k.read_first = true; return *this; }
  K& leaf() { k.leaf = true; return *this; }
  K& when(std::function<bool(const Config&)> f) { k.written = std::move(f); return *this; }
  K& unless(std::string other) { k.required_unless = std::move(other); return *this; }
  K& on_read(std::function<void(const YamlView&, ReadContext&)> f) { k.read = std::move(f); return *this; }
  K& emit(std::function<void(YAML::Emitter&, const Config&)> f) { k.emit = std::move(f); return *this; }
};

double checked_real(const SchemaKey& k, const YamlView& v) {
  const double x = v.real();
  if (const std::string why = k.violation(x); !why.empty()) v.fail(why + ", got " + v.node().Scalar());
  return x;
}

void emit_list(YAML::Emitter& e, const std::vector<double>& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << shortest(x);
  e << YAML::EndSeq;
}

K map(std::string path, std::string doc) {
  K b;
  b.k.path = std::move(path);
  b.k.kind = KeyKind::Map;
  b.k.doc = std::move(doc);
  return b;
}

K plain(std::string path, KeyKind kind, std::string doc) {
  K b = map(std::move(path), std::move(doc));
  b.k.kind = kind;
  return b;
}

/// A real at `get(config)` (a generic lambda returning a reference); the default from Config{}
/// unless `def` is given.
template <class Get>
K real(std::string path, Get get, std::string doc, std::optional<std::string> def = std::nullopt) {
  K b = plain(std::move(path), KeyKind::Real, std::move(doc));
  // The bounds are read from the finished key, so the reader takes its key.
  const std::string p = b.k.path;
  b.on_read([get, p](const YamlView& v, ReadContext& c) { get(c.config) = checked_real(*find_key(p), v); });
  b.emit([get](YAML::Emitter& e, const Config& c) { e << shortest(get(c)); });
  if (!def) {
    const Config defaults;
    def = shortest(get(defaults));
  }
  b.def(*def);
  return b;
}

/// A list of reals, each within the key's bounds; `count` "N": one per trailer.
template <class Get>
K reals(std::string path, Get get, std::string count, std::string doc) {
  K b = plain(std::move(path), KeyKind::Reals, std::move(doc));
  b.count(count);
  const std::string p = b.k.path;
  b.on_read([get, p, count](const YamlView& v, ReadContext& c) {
    const SchemaKey& k = *find_key(p);
    get(c.config) = v.reals(count == "N" ? c.config.lengths.size() : 0);
    for (std::size_t i = 0; i < v.size(); ++i) checked_real(k, v.item(i));
  });
  b.emit([get](YAML::Emitter& e, const Config& c) { emit_list(e, get(c)); });
  return b;
}

Profile read_profile(const YamlView& v) {
  Profile p;
  if (v.node().IsScalar()) {
    p.c = v.real();
    return p;
  }
  // c + a·sin(bτ + φ)
  v.expect_map({"offset", "amplitude", "frequency", "phase"});
  if (auto x = v.maybe("offset")) p.c = x->real();
  if (auto x = v.maybe("amplitude")) p.a = x->real();
  if (auto x = v.maybe("frequency")) p.b = x->real();
  if (auto x = v.maybe("phase")) p.phi = x->real();
  return p;
}

template <class Get>
K profile(std::string path, Get get, std::string doc) {
  K b = plain(std::move(path), KeyKind::Profile, std::move(doc));
  b.on_read([get](const YamlView& v, ReadContext& c) { get(c.config) = read_profile(v); });
  b.emit([get](YAML::Emitter& e, const Config& c) {
    const Profile& p = get(c);
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "offset" << YAML::Value << shortest(p.c) << YAML::Key << "amplitude"
      << YAML::Value << shortest(p.a) << YAML::Key << "frequency" << YAML::Value << shortest(p.b) << YAML::Key << "phase"
      << YAML::Value << shortest(p.phi) << YAML::EndMap;
  });
  return b;
}

/// The three keys {theta, x, y} of a posture below `parent`.
template <class Get>
std::vector<K> posture(const std::string& parent, Get get, const std::string& what) {
  return {real(parent + ".theta", [get](auto& c) -> auto& { return get(c).theta; }, "θ of " + what, "0").unit("rad"),
          real(parent + ".x", [get](auto& c) -> auto& { return get(c).x; }, "x of " + what, "0").unit("m"),
          real(parent + ".y", [get](auto& c) -> auto& { return get(c).y; }, "y of " + what, "0").unit("m")};
}

/// plant.actuator (core/include/ntrailer/actuator.hpp): written back only when given, each bound only when finite.
std::vector<K> actuator_keys() {
  std::vector<K> v;
  v.push_back(map("plant.actuator",
                  "bounds and a first-order lag between the controller's command and the tractor's applied u_0 "
                  "(docs/scenarios.md); timeseries.csv then also logs the command (`omega_0_cmd`, `v_0_cmd`)")
                  .def("– (the command is applied)").when([](const Config& c) { return c.actuator.has_value(); }));
  v.back().on_read([](const YamlView&, ReadContext& c) { c.config.actuator.emplace(); });
  const auto bound = [](std::string name, double ActuatorLimits::*field, std::string doc, std::string unit) {
    return real("plant.actuator." + name, [field](auto& c) -> auto& { return (*c.actuator).*field; }, std::move(doc), "∞")
        .positive()
        .unit(std::move(unit))
        .when([field](const Config& c) { return c.actuator && std::isfinite((*c.actuator).*field); });
  };
  v.push_back(bound("omega_max", &ActuatorLimits::omega_max, "bound on \\|ω_0\\|", "rad/s"));
  v.push_back(bound("v_max", &ActuatorLimits::v_max, "bound on \\|v_0\\|", "m/s"));
  v.push_back(bound("omega_rate_max", &ActuatorLimits::omega_rate_max,
                    "bound on \\|ω_0,k − ω_0,k−1\\|/h, the rate of the applied ω_0", "rad/s²"));
  v.push_back(bound("v_rate_max", &ActuatorLimits::v_rate_max,
                    "bound on \\|v_0,k − v_0,k−1\\|/h, the rate of the applied v_0", "m/s²"));
  v.push_back(real("plant.actuator.time_constant", [](auto& c) -> auto& { return c.actuator->time_constant; },
                   "T of the first-order lag T u̇ + u = u_cmd on both inputs, discretised exactly per sample; 0 = no lag",
                   "0")
                  .nonnegative()
                  .unit("s")
                  .when([](const Config& c) { return c.actuator && c.actuator->time_constant > 0.0; }));
  return v;
}

/// plant.actuator.governor (core/include/ntrailer/reference_governor.hpp): written back only when given.
std::vector<K> governor_keys() {
  std::vector<K> v;
  const auto given = [](const Config& c) { return c.governor.has_value(); };
  v.push_back(map("plant.actuator.governor",
                  "the time-scaling governor: slows the reference clock τ (dτ/dt = s ∈ [s_min, 1]) so that the "
                  "command stays within `margin` × the bounds above; the path is kept, time is lost "
                  "(summary `time_lost`; docs/references.md, \"Time-scaling governor\"). Needs a bound on "
                  "\\|ω_0\\|, \\|v_0\\| or a rate, and the cascade (not controller.plugin)")
                  .def("– (the reference runs on t)").when(given));
  v.back().on_read([](const YamlView&, ReadContext& c) { c.config.governor.emplace(); });
  v.push_back(plain("plant.actuator.governor.enabled", KeyKind::Boolean,
                    "`false`: the block is kept but the governor is off (a switch for studies)")
                  .def("true").when(given));
  v.back().on_read([](const YamlView& x, ReadContext& c) { c.config.governor_enabled = x.boolean(); });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.governor_enabled; });
  const GovernorParameters d;
  const auto param = [](std::string name, double GovernorParameters::*field, std::string doc, double def) {
    return real("plant.actuator.governor." + name, [field](auto& c) -> auto& { return (*c.governor).*field; },
                std::move(doc), shortest(def))
        .when([](const Config& c) { return c.governor.has_value(); });
  };
  v.push_back(param("margin", &GovernorParameters::margin,
                    "m: the command is kept within m × each bound of plant.actuator (magnitudes and rates)", d.margin)
                  .in(0.0, 1.0));
  v.back().k.min_exclusive = true;
  v.push_back(param("raise_rate", &GovernorParameters::raise_rate,
                    "ρ: s is lowered at once but raised back towards 1 at most ρ per second", d.raise_rate)
                  .positive()
                  .unit("1/s"));
  v.push_back(param("s_min", &GovernorParameters::s_min, "the slowest clock rate s", d.s_min).in(0.0, 1.0));
  v.back().k.min_exclusive = true;
  return v;
}

/// plant.footprint (core/include/ntrailer/footprint.hpp): three lists of N + 1 sizes, tractor first,
/// and the swept outline's tolerance.
std::vector<K> footprint_keys() {
  std::vector<K> v;
  v.push_back(map("plant.footprint",
                  "the outline of every segment, for the swept path (`swept_area`, `swept_width_max`) and the "
                  "figures; all three lists are required")
                  .def("– (no swept path)").when([](const Config& c) { return c.footprint.has_value(); }));
  v.back().on_read([](const YamlView&, ReadContext& c) { c.config.footprint.emplace(); });
  const auto sizes = [](std::string name, std::vector<double> Footprint::*field, std::string doc) {
    K k = reals("plant.footprint." + name, [field](auto& c) -> auto& { return (*c.footprint).*field; }, "N + 1",
                std::move(doc));
    k.unit("m").required().when([](const Config& c) { return c.footprint.has_value(); });
    k.on_read([read = k.k.read](const YamlView& x, ReadContext& c) {
      if (x.size() != c.config.lengths.size() + 1)
        x.fail("needs N + 1 = " + std::to_string(c.config.lengths.size() + 1) + " entries (tractor first), got " +
               std::to_string(x.size()));
      read(x, c);
    });
    return k;
  };
  v.push_back(sizes("width", &Footprint::width, "w_0 … w_N, the width of each segment (tractor first)").positive());
  v.push_back(sizes("front", &Footprint::front, "f_0 … f_N, how far each segment reaches ahead of its axle").nonnegative());
  v.push_back(sizes("rear", &Footprint::rear, "r_0 … r_N, how far each segment reaches behind its axle").nonnegative());
  v.push_back(real("plant.footprint.tolerance", [](auto& c) -> auto& { return (*c.footprint).tolerance; },
                   "the swept outline's tolerance ε as a fraction of the narrowest width (ε = tolerance · min_i w_i; "
                   "docs/scenarios.md, \"Accuracy\"): larger is cheaper and coarser",
                   shortest(Footprint{}.tolerance))
                  .in(1e-6, 1e-2).when([](const Config& c) { return c.footprint.has_value(); }));
  return v;
}

std::vector<K> plant_keys() {
  std::vector<K> v;
  v.push_back(map("plant", "the vehicle").required());
  v.push_back(plain("plant.model", KeyKind::Choice, "eq. (2), or off-axle hitching").def("standard"));
  v.back().k.choices = {"standard", "off_axle"};
  v.back().on_read([](const YamlView& x, ReadContext& c) { c.config.plant_model = x.choice({"standard", "off_axle"}); });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.plant_model; });
  v.push_back(reals("plant.lengths", [](auto& c) -> auto& { return c.lengths; }, "1–64", "L_1 … L_N; sets N")
                  .positive().unit("m").required());
  v.back().on_read([read = v.back().k.read](const YamlView& x, ReadContext& c) {
    read(x, c);
    if (c.config.lengths.size() > 64) x.fail("at most 64 trailers are supported");
    c.config.q0.assign(c.config.lengths.size() + 3, 0.0);
  });
  v.push_back(reals("plant.hitch_offsets", [](auto& c) -> auto& { return c.hitch_offsets; }, "N",
                    "b_1 … b_N. Required for `off_axle` and refused for `standard`. b_i > 0: joint i lies behind the "
                    "axle of segment i−1")
                  .unit("m").def("–").when([](const Config& c) { return !c.hitch_offsets.empty(); }));
  v.back().on_read([read = v.back().k.read](const YamlView& x, ReadContext& c) {
    if (c.config.plant_model != "off_axle") x.fail("hitch offsets need plant.model: off_axle");
    read(x, c);
  });
  v.push_back(map("plant.initial", "the start q(0)").def("zeros"));
  v.push_back(plain("plant.initial.beta", KeyKind::Reals, "β_1(0) … β_N(0)").count("N").unit("rad").def("zeros").leaf());
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    const auto beta = x.reals(c.config.lengths.size());
    std::copy(beta.begin(), beta.end(), c.config.q0.begin());
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) {
    emit_list(e, std::vector<double>(c.q0.begin(), c.q0.begin() + c.trailers()));
  });
  v.push_back(real("plant.initial.theta", [](auto& c) -> auto& { return c.q0[c.trailers()]; }, "θ_N(0)", "0").unit("rad").leaf());
  v.push_back(real("plant.initial.x", [](auto& c) -> auto& { return c.q0[c.trailers() + 1]; }, "x_N(0)", "0").unit("m").leaf());
  v.push_back(real("plant.initial.y", [](auto& c) -> auto& { return c.q0[c.trailers() + 2]; }, "y_N(0)", "0").unit("m").leaf());
  v.push_back(map("plant.initial.near_reference",
                  "instead of `beta`/`theta`/`x`/`y`: β(0) = β_t(0) from flatness, q̄(0) = q̄_t(0) + (theta, x, y)")
                  .def("–").when([](const Config&) { return false; }));
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    for (const char* k : {"plant.initial.beta", "plant.initial.theta", "plant.initial.x", "plant.initial.y"})
      if (c.given.count(k)) x.fail("give either near_reference or beta/theta/x/y");
    c.config.near_reference.emplace();
  });
  for (K& k : posture("plant.initial.near_reference", [](auto& c) -> auto& { return *c.near_reference; },
                      "the offset q̄(0) − q̄_t(0)"))
    v.push_back(k);
  for (K& k : actuator_keys()) v.push_back(std::move(k));
  for (K& k : governor_keys()) v.push_back(std::move(k));
  for (K& k : footprint_keys()) v.push_back(std::move(k));
  return v;
}

std::vector<K> reference_keys() {
  std::vector<K> v;
  v.push_back(map("reference", "the last-trailer reference q̄_t: the unicycle form (`omega`, `v`, `initial`), or a "
                                "reference generator `plugin` (docs/references.md)").required());
  const auto unicycle = [](const Config& c) { return !c.reference_plugin.plugin; };
  const auto plugin = [](const Config& c) { return c.reference_plugin.plugin != nullptr; };
  v.push_back(profile("reference.omega", [](auto& c) -> auto& { return c.omega_t; }, "ω_t(τ) of the last trailer")
                  .unit("rad/s").def("0").when(unicycle));
  v.push_back(profile("reference.v", [](auto& c) -> auto& { return c.v_t; },
                      "v_t(τ). It must keep one sign and never vanish, i.e. offset − \\|amplitude\\| and offset + "
                      "\\|amplitude\\| must have the same strict sign. σ = sgn v_t")
                  .unit("m/s").required().unless("reference.plugin").when(unicycle));
  v.back().on_read([read = v.back().k.read](const YamlView& x, ReadContext& c) {
    read(x, c);
    if (c.config.v_t.min() * c.config.v_t.max() <= 0.0)
      x.fail("the reference velocity v_t must keep one sign and never vanish (assumption A1, sigma = sgn v_t)");
  });
  v.push_back(map("reference.initial", "q̄_t(0) = (θ_t, x_t, y_t)(0)").flow().def("all 0").when(unicycle));
  for (K& k : posture("reference.initial", [](auto& c) -> auto& { return c.ref_start; }, "q̄_t(0)")) v.push_back(k);
  v.push_back(plain("reference.plugin", KeyKind::Text,
                    "a reference generator of plugin kind `reference` (`unicycle`, `waypoints`, `csv`: "
                    "docs/references.md) instead of the unicycle form; then `omega`, `v`, `initial` are refused")
                  .def("– (the unicycle form)").when(plugin));
  v.back().on_read([](const YamlView& x, ReadContext& c) { c.config.reference_plugin = load_plugin(x, kind_of<ReferenceFactory>(), *c.plugins); });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.reference_plugin.plugin->descriptor->name; });
  v.push_back(plain("reference.params", KeyKind::Parameters, "the parameters of `reference.plugin` (`ntrailer plugins`)")
                  .def("the plugin's defaults").when(plugin));
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    if (!c.config.reference_plugin.plugin) x.fail("params belong to reference.plugin");
    read_plugin_params(x, c.config.reference_plugin, kind_of<ReferenceFactory>());
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) { emit_params(e, c.reference_plugin.params); });
  v.push_back(plain("reference.version", KeyKind::Text, "the version of `reference.plugin` a resolved config ran with")
                  .def("–").when(plugin));
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    if (!c.config.reference_plugin.plugin) x.fail("version belongs to reference.plugin");
    check_plugin_version(x, c.config.reference_plugin);
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.reference_plugin.plugin->descriptor->version; });
  return v;
}

std::vector<K> controller_keys() {
  std::vector<K> v;
  v.push_back(map("controller", "the cascade, or a whole-vehicle controller plugin (`plugin`)").required());
  const auto cascade = [](const Config& c) { return !c.controller_plugin.plugin; };
  const auto plugin = [](const Config& c) { return c.controller_plugin.plugin != nullptr; };
  v.push_back(reals("controller.lengths", [](auto& c) -> auto& { return c.model_lengths; }, "N",
                    "L_is, the controller's model of the lengths (Fig. 6 right: 1.05·L_i)")
                  .positive().unit("m").def("`plant.lengths`"));
  v.push_back(reals("controller.gains", [](auto& c) -> auto& { return c.gains; }, "N",
                    "k_1 … k_N; k_i belongs to SCM_i (k_1 next to the tractor)")
                  .positive().required().unless("controller.plugin").when(cascade));
  v.push_back(plain("controller.folding_avoidance", KeyKind::Boolean, "`true`: eq. (23); `false`: eq. (7)").def("true").when(cascade));
  v.back().on_read([](const YamlView& x, ReadContext& c) { c.config.folding_avoidance = x.boolean(); });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.folding_avoidance; });
  v.push_back(real("controller.sample_period", [](auto& c) -> auto& { return c.simulation.sample_period; },
                   "h, the controller period; zero-order hold on u_0; `horizon` is a multiple of it")
                  .positive().unit("s"));
  v.push_back(plain("controller.tracker", KeyKind::Plugin, "the LTPT (section 3)").required().unless("controller.plugin").when(cascade));
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    c.config.tracker = read_plugin(x, kind_of<Tracker>(), *c.plugins);
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) { emit_plugin(e, c.tracker); });
  v.push_back(plain("controller.estimators", KeyKind::Estimators,
                    "the β̇_di estimator of each SCM module, **module 1 first**. A single map means the same "
                    "estimator for every module")
                  .required().unless("controller.plugin").when(cascade));
  v.back().on_read([](const YamlView& x, ReadContext& c) { c.config.estimators = read_estimators(x, c.config.lengths.size(), *c.plugins); });
  v.back().emit([](YAML::Emitter& e, const Config& c) {
    e << YAML::BeginSeq;
    for (const auto& p : c.estimators) emit_plugin(e, p);
    e << YAML::EndSeq;
  });
  v.push_back(plain("controller.plugin", KeyKind::Text,
                    "a whole-vehicle controller of plugin kind `controller` (`tvlqr`, `nmpc`: docs/baselines.md) "
                    "instead of the cascade; then `gains`, `tracker`, `estimators`, `folding_avoidance` are refused")
                  .def("– (the cascade)").when(plugin));
  v.back().on_read([](const YamlView& x, ReadContext& c) { c.config.controller_plugin = load_plugin(x, kind_of<ControllerFactory>(), *c.plugins); });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.controller_plugin.plugin->descriptor->name; });
  v.push_back(plain("controller.params", KeyKind::Parameters, "the parameters of `controller.plugin` (`ntrailer plugins`)")
                  .def("the plugin's defaults").when(plugin));
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    if (!c.config.controller_plugin.plugin) x.fail("params belong to controller.plugin");
    read_plugin_params(x, c.config.controller_plugin, kind_of<ControllerFactory>());
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) { emit_params(e, c.controller_plugin.params); });
  v.push_back(plain("controller.version", KeyKind::Text, "the version of `controller.plugin` a resolved config ran with")
                  .def("–").when(plugin));
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    if (!c.config.controller_plugin.plugin) x.fail("version belongs to controller.plugin");
    check_plugin_version(x, c.config.controller_plugin);
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.controller_plugin.plugin->descriptor->version; });
  return v;
}

std::vector<K> simulation_keys() {
  std::vector<K> v;
  v.push_back(map("simulation", "integration and stop criteria").def("all defaults"));
  v.push_back(plain("simulation.integrator", KeyKind::Choice,
                    "fixed-step RK4, or adaptive Dormand–Prince (Boost.Odeint)").def("rk4"));
  v.back().k.choices = {"rk4", "dopri5"};
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    c.config.simulation.integrator = x.choice({"rk4", "dopri5"}) == "rk4" ? Integrator::Rk4 : Integrator::Dopri5;
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << (c.simulation.integrator == Integrator::Rk4 ? "rk4" : "dopri5"); });
  v.push_back(plain("simulation.substeps", KeyKind::Integer, "RK4 steps per sample; the initial step of dopri5 is h/substeps")
                  .in(1, 1000).def(std::to_string(SimulationOptions{}.substeps)));
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    const long s = x.integer();
    if (const std::string why = find_key("simulation.substeps")->violation(static_cast<double>(s)); !why.empty())
      x.fail(why + ", got " + x.node().Scalar());
    c.config.simulation.substeps = static_cast<int>(s);
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.simulation.substeps; });
  v.push_back(real("simulation.tolerance", [](auto& c) -> auto& { return c.simulation.abs_tol; },
                   "dopri5 absolute and relative tolerance (ignored by rk4)")
                  .positive());
  v.back().on_read([read = v.back().k.read](const YamlView& x, ReadContext& c) {
    read(x, c);
    c.config.simulation.rel_tol = c.config.simulation.abs_tol;
  });
  v.push_back(real("simulation.jackknife_limit", [](auto& c) -> auto& { return c.simulation.jackknife_limit; },
                   "the run stops when any \\|β_i\\| exceeds this limit")
                  .positive().unit("rad"));
  v.push_back(real("simulation.divergence_limit", [](auto& c) -> auto& { return c.simulation.divergence_limit; },
                   "the run stops when ‖ē‖ exceeds this limit")
                  .positive());
  v.push_back(real("simulation.log_period", [](auto& c) -> auto& { return c.simulation.log_period; },
                   "time-series period, a multiple of `controller.sample_period` and at most `horizon` (checked)",
                   "≈ 0.01: the multiple of h nearest 10 ms")
                  .positive().unit("s"));
  v.push_back(real("simulation.wall_time_limit", [](auto& c) -> auto& { return c.simulation.wall_time_limit; },
                   "the run stops (termination `time_limit`) once it has used this much wall-clock time, "
                   "checked every 1000 samples; 0 = no limit")
                  .nonnegative().unit("s"));
  return v;
}

std::vector<K> noise_keys() {
  std::vector<K> v;
  v.push_back(map("noise", "measurement noise (Fig. 7); it enters only the controller's measurement").def("no noise"));
  v.push_back(plain("noise.seed", KeyKind::Integer, "seed of the noise generator").nonnegative().def("0").leaf());
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    const long seed = x.integer();
    if (seed < 0) x.fail("must be >= 0, got " + x.node().Scalar());
    c.config.noise.seed = static_cast<std::uint64_t>(seed);
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.noise.seed; });
  v.push_back(map("noise.variance", "variances of the noise added to the measurement").flow().def("all 0"));
  v.push_back(real("noise.variance.beta", [](auto& c) -> auto& { return c.noise.var_beta; },
                   "variance of the noise added to each measured β_i (the same for all i)")
                  .nonnegative().unit("rad²"));
  v.push_back(real("noise.variance.theta", [](auto& c) -> auto& { return c.noise.var_theta; },
                   "variance of the noise added to θ_N")
                  .nonnegative().unit("rad²"));
  v.push_back(real("noise.variance.x", [](auto& c) -> auto& { return c.noise.var_x; }, "variance of the noise added to x_N")
                  .nonnegative().unit("m²"));
  v.push_back(real("noise.variance.y", [](auto& c) -> auto& { return c.noise.var_y; }, "variance of the noise added to y_N")
                  .nonnegative().unit("m²"));
  return v;
}

std::vector<K> output_keys() {
  auto given = [](const Config& c) { return c.writer_thread != WriterThread::Auto; };
  std::vector<K> v;
  v.push_back(map("output", "how the run's files are written (not what: the same bytes either way)")
                  .def("all defaults").when(given));
  v.push_back(plain("output.writer_thread", KeyKind::Choice,
                    "format and write the rows of `timeseries.csv` (and compute their β_t) on a second thread, "
                    "the simulation waiting only when a bounded queue of row blocks is full; `auto`: on for "
                    "`ntrailer run` with two or more hardware threads, off in sweeps, compare and batch workers")
                  .def("auto").when(given));
  v.back().k.choices = {"auto", "true", "false"};
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    const std::string w = x.choice({"auto", "true", "false"});
    c.config.writer_thread = w == "auto" ? WriterThread::Auto : w == "true" ? WriterThread::On : WriterThread::Off;
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << (c.writer_thread == WriterThread::On ? "true" : "false"); });
  return v;
}

std::vector<SchemaKey> build() {
  std::vector<K> v;
  v.push_back(plain("name", KeyKind::Text,
                    "run name, a plain file name (1–128 of A–Z a–z 0–9 `.` `_` `-` `+`); default output folder "
                    "`results/<name>`; copied to `summary.json`")
                  .def("file stem"));
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    c.config.name = x.text();
    if (const std::string why = validate_run_name(c.config.name); !why.empty()) x.fail(why);
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.name; });
  v.push_back(plain("description", KeyKind::Text, "free text").def("–").when([](const Config& c) { return !c.description.empty(); }));
  v.back().on_read([](const YamlView& x, ReadContext& c) { c.config.description = x.text(); });
  v.back().emit([](YAML::Emitter& e, const Config& c) { e << c.description; });
  v.push_back(real("horizon", [](auto& c) -> auto& { return c.simulation.horizon; },
                   "T, a multiple of h = `controller.sample_period` (checked); the run has T/h + 1 samples, at most 1e9")
                  .positive().unit("s"));
  for (auto* part : {&plant_keys, &reference_keys, &controller_keys, &simulation_keys, &noise_keys, &output_keys})
    for (K& k : part()) v.push_back(std::move(k));
  v.push_back(plain("plugin_path", KeyKind::Texts, "plugin folders, relative to **the config file's folder** (section 4)")
                  .def("[]").first());
  v.back().on_read([](const YamlView& x, ReadContext& c) {
    const std::filesystem::path base = c.config.file.has_parent_path() ? c.config.file.parent_path() : ".";
    for (const std::string& s : x.texts()) {
      const std::filesystem::path p(s);
      c.config.plugin_path.push_back(std::filesystem::absolute(p.is_absolute() ? p : base / p).lexically_normal());
    }
  });
  v.back().emit([](YAML::Emitter& e, const Config& c) {
    e << YAML::BeginSeq;
    for (const auto& p : c.plugin_path) e << p.string();
    e << YAML::EndSeq;
  });
  std::vector<SchemaKey> keys;
  for (K& k : v) keys.push_back(std::move(k.k));
  return keys;
}

}  // namespace

const std::vector<SchemaKey>& config_schema() {
  static const std::vector<SchemaKey> keys = build();
  return keys;
}

namespace {
/// The table's keys by path and by parent, made once (every run of a sweep reads a config: the
/// scans of the table, a string per key, were ~2 % of a sweep of short runs).
struct SchemaIndex {
  std::map<std::string, const SchemaKey*, std::less<>> by_path;
  std::map<std::string, std::vector<const SchemaKey*>, std::less<>> by_parent;
  SchemaIndex() {
    for (const SchemaKey& k : config_schema()) {
      by_path.emplace(k.path, &k);
      by_parent[k.parent()].push_back(&k);
    }
  }
};
const SchemaIndex& schema_index() {
  static const SchemaIndex index;
  return index;
}
}  // namespace

const SchemaKey* find_key(const std::string& path) {
  const auto& m = schema_index().by_path;
  const auto it = m.find(path);
  return it == m.end() ? nullptr : it->second;
}

std::vector<const SchemaKey*> children(const std::string& parent) {
  const auto& m = schema_index().by_parent;
  const auto it = m.find(parent);
  return it == m.end() ? std::vector<const SchemaKey*>{} : it->second;
}

}  // namespace ntrailer
