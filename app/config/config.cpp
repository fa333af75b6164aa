#include "config.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "ntrailer/error.hpp"
#include "ntrailer/feasible_reference.hpp"
#include "ntrailer/shortest.hpp"
#include "yaml_view.hpp"

namespace ntrailer {
namespace {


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

ParameterValue infer(const YamlView& v) {
  const YAML::Node& n = v.node();
  if (!n.IsScalar()) v.fail("a plugin parameter must be a scalar");
  if (n.Tag() == "!") return n.Scalar();  // quoted: a string
  const std::string s = n.Scalar();
  if (s == "true" || s == "false") return s == "true";
  try {
    std::size_t pos = 0;
    const long l = std::stol(s, &pos);
    if (pos == s.size()) return l;
  } catch (const std::exception&) {
  }
  try {
    std::size_t pos = 0;
    const double d = std::stod(s, &pos);
    if (pos == s.size()) return d;
  } catch (const std::exception&) {
  }
  return s;
}

PluginChoice read_plugin(const YamlView& v, const PluginKindId& kind, PluginRegistry& reg) {
  v.expect_map({"plugin", "params", "version"});
  const YamlView name = v.at("plugin");
  PluginChoice c;
  try {
    c.plugin = reg.load(kind, name.text());
  } catch (const PluginError& e) {
    name.fail(e.what());
  }
  if (auto ver = v.maybe("version"))  // a resolved config pins the versions it ran with
    if (ver->text() != c.plugin->descriptor->version)
      ver->fail("this config was resolved with " + name.text() + " " + ver->text() + ", but " +
                c.plugin->file.string() + " is version " + c.plugin->descriptor->version);
  const auto& specs = c.plugin->descriptor->parameters;
  std::map<std::string, ParameterValue> given;
  if (auto params = v.maybe("params")) {
    if (!params->node().IsMap()) params->fail("expected a map of parameters");
    for (auto it = params->node().begin(); it != params->node().end(); ++it) {
      const std::string key = it->first.Scalar();
      const YamlView located = *params->maybe(key.c_str());
      const ParameterSpec* spec = nullptr;
      for (const auto& s : specs)
        if (s.name == key) spec = &s;
      if (!spec) {
        std::string msg = "unknown parameter of " + std::string(to_string(kind)) + " '" + name.text() + "'; declared:";
        for (const auto& s : specs) msg += " " + s.name;
        if (specs.empty()) msg += " (none)";
        located.fail(msg);
      }
      ParameterValue value = infer(located);
      if (spec->type == ParameterType::Real && std::holds_alternative<std::string>(value) && located.node().Tag() != "!" &&
          std::get<std::string>(value).find("pi") != std::string::npos)
        value = located.real();  // a·pi/b expressions, as for every other real of the file
      const std::string why = spec->violation(value);
      if (!why.empty()) located.fail(why + " (" + spec->describe() + ")");
      given[key] = value;
    }
  }
  c.params = resolve_parameters(specs, given, v.where());
  return c;
}

}  // namespace

Config load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                   const std::vector<std::filesystem::path>& extra_plugin_paths, PluginRegistry* reuse) {
  auto src = std::make_shared<YamlSource>();
  YAML::Node root_node = load_yaml(file.string(), overrides, *src);
  const YamlView root(root_node, "", src);
  root.expect_map({"name", "description", "horizon", "plant", "reference", "controller", "simulation", "noise",
                   "plugin_path"});
  Config c;
  c.file = file;
  c.name = root.has("name") ? root.at("name").text() : file.stem().string();
  if (auto d = root.maybe("description")) c.description = d->text();

  // plugin_path first: it decides where the plugins below are found.
  const std::filesystem::path base = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  if (auto pp = root.maybe("plugin_path"))
    for (const std::string& s : pp->texts()) {
      std::filesystem::path p(s);
      c.plugin_path.push_back(std::filesystem::absolute(p.is_absolute() ? p : base / p).lexically_normal());
    }
  std::vector<std::filesystem::path> extra = extra_plugin_paths;
  extra.insert(extra.end(), c.plugin_path.begin(), c.plugin_path.end());
  PluginRegistry local(extra);
  PluginRegistry& reg = reuse && reuse->search_path() == local.search_path() ? *reuse : local;
  c.search_path = reg.search_path();

  // plant
  const YamlView plant = root.at("plant");
  plant.expect_map({"model", "lengths", "hitch_offsets", "initial"});
  if (auto m = plant.maybe("model")) c.plant_model = m->choice({"standard", "off_axle"});
  const YamlView lengths = plant.at("lengths");
  c.lengths = lengths.reals(0);
  for (std::size_t i = 0; i < c.lengths.size(); ++i) lengths.item(i).real_positive();
  const std::size_t N = c.lengths.size();
  if (N > 64) lengths.fail("at most 64 trailers are supported");
  if (auto b = plant.maybe("hitch_offsets")) {
    if (c.plant_model != "off_axle") b->fail("hitch offsets need plant.model: off_axle");
    c.hitch_offsets = b->reals(N);
  } else if (c.plant_model == "off_axle") {
    plant.fail("plant.model off_axle needs hitch_offsets (one per trailer)");
  }
  c.q0.assign(N + 3, 0.0);
  std::optional<YamlView> near_reference;
  if (auto init = plant.maybe("initial")) {
    init->expect_map({"beta", "theta", "x", "y", "near_reference"});
    near_reference = init->maybe("near_reference");
    if (near_reference && (init->has("beta") || init->has("theta") || init->has("x") || init->has("y")))
      near_reference->fail("give either near_reference or beta/theta/x/y");
    if (auto b = init->maybe("beta")) {
      const auto beta = b->reals(N);
      std::copy(beta.begin(), beta.end(), c.q0.begin());
    }
    if (auto x = init->maybe("theta")) c.q0[N] = x->real();
    if (auto x = init->maybe("x")) c.q0[N + 1] = x->real();
    if (auto x = init->maybe("y")) c.q0[N + 2] = x->real();
  }

  // reference
  const YamlView ref = root.at("reference");
  ref.expect_map({"omega", "v", "initial"});
  if (auto w = ref.maybe("omega")) c.omega_t = read_profile(*w);
  const YamlView v = ref.at("v");
  c.v_t = read_profile(v);
  if (c.v_t.min() * c.v_t.max() <= 0.0)
    v.fail("the reference velocity v_t must keep one sign and never vanish (assumption A1, sigma = sgn v_t)");
  if (auto init = ref.maybe("initial")) {
    init->expect_map({"theta", "x", "y"});
    if (auto x = init->maybe("theta")) c.ref_start.theta = x->real();
    if (auto x = init->maybe("x")) c.ref_start.x = x->real();
    if (auto x = init->maybe("y")) c.ref_start.y = x->real();
  }

  if (near_reference) {  // β = β_t(0) (flatness), q̄ = q̄_t(0) + offset
    near_reference->expect_map({"theta", "x", "y"});
    Posture<double> off;
    if (auto x = near_reference->maybe("theta")) off.theta = x->real();
    if (auto x = near_reference->maybe("x")) off.x = x->real();
    if (auto x = near_reference->maybe("y")) off.y = x->real();
    const UnicycleReference r(c.omega_t, c.v_t, c.ref_start, 0.0);
    const auto beta_t = feasible_configuration(r, c.lengths, 0.0).beta;
    std::copy(beta_t.begin(), beta_t.end(), c.q0.begin());
    c.q0[N] = c.ref_start.theta + off.theta;
    c.q0[N + 1] = c.ref_start.x + off.x;
    c.q0[N + 2] = c.ref_start.y + off.y;
  }

  // controller
  const YamlView ctl = root.at("controller");
  ctl.expect_map({"lengths", "gains", "folding_avoidance", "sample_period", "tracker", "estimators"});
  if (auto l = ctl.maybe("lengths")) {
    c.model_lengths = l->reals(N);
    for (std::size_t i = 0; i < N; ++i) l->item(i).real_positive();
  } else {
    c.model_lengths = c.lengths;
  }
  const YamlView gains = ctl.at("gains");
  c.gains = gains.reals(N);
  for (std::size_t i = 0; i < N; ++i) gains.item(i).real_positive();
  if (auto f = ctl.maybe("folding_avoidance")) c.folding_avoidance = f->boolean();
  if (auto h = ctl.maybe("sample_period")) c.simulation.sample_period = h->real_positive();
  c.tracker = read_plugin(ctl.at("tracker"), kind_of<Tracker>(), reg);
  const YamlView est = ctl.at("estimators");
  if (est.node().IsMap()) {  // one choice for every module
    const PluginChoice one = read_plugin(est, kind_of<BetaDotEstimator>(), reg);
    c.estimators.assign(N, one);
  } else {
    if (est.size() != N)
      est.fail("expected " + std::to_string(N) + " estimators (one per SCM module, module 1 first), got " +
               std::to_string(est.size()));
    for (std::size_t i = 0; i < N; ++i) c.estimators.push_back(read_plugin(est.item(i), kind_of<BetaDotEstimator>(), reg));
  }

  // horizon and simulation
  if (auto hz = root.maybe("horizon")) c.simulation.horizon = hz->real_positive();
  if (auto sim = root.maybe("simulation")) {
    sim->expect_map({"integrator", "substeps", "tolerance", "jackknife_limit", "divergence_limit", "log_period"});
    if (auto x = sim->maybe("integrator"))
      c.simulation.integrator = x->choice({"rk4", "dopri5"}) == "rk4" ? Integrator::Rk4 : Integrator::Dopri5;
    if (auto x = sim->maybe("substeps")) {
      const long s = x->integer();
      if (s < 1 || s > 1000) x->fail("must be in [1, 1000]");
      c.simulation.substeps = static_cast<int>(s);
    }
    if (auto x = sim->maybe("tolerance")) c.simulation.abs_tol = c.simulation.rel_tol = x->real_positive();
    if (auto x = sim->maybe("jackknife_limit")) c.simulation.jackknife_limit = x->real_positive();
    if (auto x = sim->maybe("divergence_limit")) c.simulation.divergence_limit = x->real_positive();
    if (auto x = sim->maybe("log_period")) c.simulation.log_period = x->real_positive();
  }
  {  // the grid of control samples must fit the horizon and the logging period
    const double h = c.simulation.sample_period;
    const YamlView at_h = ctl.maybe("sample_period").value_or(ctl);
    const double steps = c.simulation.horizon / h;
    if (steps < 1.0 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-6 * steps)
      at_h.fail("the horizon (" + shortest(c.simulation.horizon) + " s) must be a positive multiple of the sample period (" +
                shortest(h) + " s)");
    const auto log_key = root.has("simulation") ? root.at("simulation").maybe("log_period") : std::nullopt;
    if (!log_key) c.simulation.log_period = std::max(1.0, std::round(0.01 / h)) * h;  // default: ~10 ms
    const double ratio = c.simulation.log_period / h;
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6)
      (log_key ? *log_key : at_h).fail("log_period must be a positive multiple of controller.sample_period");
  }

  if (auto noise = root.maybe("noise")) {
    noise->expect_map({"seed", "variance"});
    if (auto s = noise->maybe("seed")) {
      const long seed = s->integer();
      if (seed < 0) s->fail("must be >= 0");
      c.noise.seed = static_cast<std::uint64_t>(seed);
    }
    if (auto var = noise->maybe("variance")) {
      var->expect_map({"beta", "theta", "x", "y"});
      if (auto x = var->maybe("beta")) c.noise.var_beta = x->real_nonnegative();
      if (auto x = var->maybe("theta")) c.noise.var_theta = x->real_nonnegative();
      if (auto x = var->maybe("x")) c.noise.var_x = x->real_nonnegative();
      if (auto x = var->maybe("y")) c.noise.var_y = x->real_nonnegative();
    }
  }
  return c;
}

namespace {
void emit_list(YAML::Emitter& e, const std::vector<double>& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << shortest(x);
  e << YAML::EndSeq;
}
void emit_profile(YAML::Emitter& e, const Profile& p) {
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "offset" << YAML::Value << shortest(p.c) << YAML::Key << "amplitude"
    << YAML::Value << shortest(p.a) << YAML::Key << "frequency" << YAML::Value << shortest(p.b) << YAML::Key << "phase" << YAML::Value
    << shortest(p.phi) << YAML::EndMap;
}
void emit_plugin(YAML::Emitter& e, const PluginChoice& p) {
  e << YAML::BeginMap << YAML::Key << "plugin" << YAML::Value << p.plugin->descriptor->name;
  e << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : p.params.all()) {
    e << YAML::Key << k << YAML::Value;
    std::visit([&](const auto& x) {
      if constexpr (std::is_same_v<std::decay_t<decltype(x)>, double>) e << shortest(x);
      else e << x;
    }, v);
  }
  e << YAML::EndMap;
  e << YAML::Key << "version" << YAML::Value << p.plugin->descriptor->version;
  e << YAML::EndMap << YAML::Comment(p.plugin->file.string());
}
}  // namespace

std::string to_yaml(const Config& c) {
  const int N = c.trailers();
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::Comment("fully resolved by ntrailer: every default filled in; plugin versions are checked when rerun");
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << c.name;
  if (!c.description.empty()) e << YAML::Key << "description" << YAML::Value << c.description;
  e << YAML::Key << "horizon" << YAML::Value << shortest(c.simulation.horizon);
  e << YAML::Key << "plant" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "model" << YAML::Value << c.plant_model;
  e << YAML::Key << "lengths" << YAML::Value;
  emit_list(e, c.lengths);
  if (!c.hitch_offsets.empty()) {
    e << YAML::Key << "hitch_offsets" << YAML::Value;
    emit_list(e, c.hitch_offsets);
  }
  e << YAML::Key << "initial" << YAML::Value << YAML::BeginMap << YAML::Key << "beta" << YAML::Value;
  emit_list(e, std::vector<double>(c.q0.begin(), c.q0.begin() + N));
  e << YAML::Key << "theta" << YAML::Value << shortest(c.q0[N]) << YAML::Key << "x" << YAML::Value << shortest(c.q0[N + 1]) << YAML::Key
    << "y" << YAML::Value << shortest(c.q0[N + 2]) << YAML::EndMap << YAML::EndMap;
  e << YAML::Key << "reference" << YAML::Value << YAML::BeginMap << YAML::Key << "omega" << YAML::Value;
  emit_profile(e, c.omega_t);
  e << YAML::Key << "v" << YAML::Value;
  emit_profile(e, c.v_t);
  e << YAML::Key << "initial" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "theta" << YAML::Value
    << shortest(c.ref_start.theta) << YAML::Key << "x" << YAML::Value << shortest(c.ref_start.x) << YAML::Key << "y" << YAML::Value
    << shortest(c.ref_start.y) << YAML::EndMap << YAML::EndMap;
  e << YAML::Key << "controller" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "lengths" << YAML::Value;
  emit_list(e, c.model_lengths);
  e << YAML::Key << "gains" << YAML::Value;
  emit_list(e, c.gains);
  e << YAML::Key << "folding_avoidance" << YAML::Value << c.folding_avoidance;
  e << YAML::Key << "sample_period" << YAML::Value << shortest(c.simulation.sample_period);
  e << YAML::Key << "tracker" << YAML::Value;
  emit_plugin(e, c.tracker);
  e << YAML::Key << "estimators" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : c.estimators) emit_plugin(e, p);
  e << YAML::EndSeq << YAML::EndMap;
  const SimulationOptions& s = c.simulation;
  e << YAML::Key << "simulation" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "integrator" << YAML::Value << (s.integrator == Integrator::Rk4 ? "rk4" : "dopri5");
  e << YAML::Key << "substeps" << YAML::Value << s.substeps;
  e << YAML::Key << "tolerance" << YAML::Value << shortest(s.abs_tol);
  e << YAML::Key << "jackknife_limit" << YAML::Value << shortest(s.jackknife_limit);
  e << YAML::Key << "divergence_limit" << YAML::Value << shortest(s.divergence_limit);
  e << YAML::Key << "log_period" << YAML::Value << shortest(s.log_period) << YAML::EndMap;
  e << YAML::Key << "noise" << YAML::Value << YAML::BeginMap << YAML::Key << "seed" << YAML::Value << c.noise.seed;
  e << YAML::Key << "variance" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "beta" << YAML::Value
    << shortest(c.noise.var_beta) << YAML::Key << "theta" << YAML::Value << shortest(c.noise.var_theta) << YAML::Key << "x"
    << YAML::Value << shortest(c.noise.var_x) << YAML::Key << "y" << YAML::Value << shortest(c.noise.var_y) << YAML::EndMap
    << YAML::EndMap;
  e << YAML::Key << "plugin_path" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : c.plugin_path) e << p.string();
  e << YAML::EndSeq << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

ClosedLoop RunSetup::loop() const { return ClosedLoop{*plant, *reference, *controller, q0, options, noise}; }

RunSetup instantiate(const Config& c) {
  RunSetup r;
  if (c.plant_model == "off_axle") r.plant = std::make_unique<OffAxleNTrailer>(c.lengths, c.hitch_offsets);
  else r.plant = std::make_unique<StandardNTrailer>(c.lengths);
  r.reference = std::make_unique<UnicycleReference>(c.omega_t, c.v_t, c.ref_start, c.simulation.horizon);
  ControllerModel m;
  for (int i = 0; i < c.trailers(); ++i) m.modules.push_back({c.model_lengths[i], c.gains[i]});
  m.folding_avoidance = c.folding_avoidance;
  m.sigma = r.reference->sigma();
  std::vector<std::shared_ptr<const BetaDotEstimator>> est;
  try {
    for (const auto& e : c.estimators) est.push_back(PluginRegistry::make<BetaDotEstimator>(e.plugin, e.params));
    r.controller = std::make_unique<CascadeController>(
        m, PluginRegistry::make<Tracker>(c.tracker.plugin, c.tracker.params), std::move(est));
  } catch (const PluginError& e) {  // an object that breaks its kind's contract (e.g. a negative size)
    throw InputError(c.file.string() + ": controller: " + e.what());
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // a combination the declared bounds cannot express
    throw InputError(c.file.string() + ": controller: " + e.what() + " (tracker '" + c.tracker.plugin->descriptor->name +
                     "')");
  }
  r.q0 = c.q0;
  r.options = c.simulation;
  r.noise = c.noise;
  return r;
}

}  // namespace ntrailer
