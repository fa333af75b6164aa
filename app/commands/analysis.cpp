// ntrailer stability CONFIG [--set ...] [--frozen M] [--eigenvalues K] [--plugin-path DIR]...
//   Linearises the config's sampled closed loop about its steady motion (linearization.hpp) and
//   prints the spectral radius ρ of the one-sample map and the rate ln ρ / h. A line or circle
//   reference is one steady motion; a time-varying one (Sim1) is checked at M frozen instants over
//   one period of its profiles. Exit 0 (stable or not: the answer is printed), 2 for invalid input.
// ntrailer design CONFIG [--set ...] [--q Q] [--r R]
//   LQR on the straight-line linearisation of the config's vehicle at its v_t, realised in the
//   cascade (gain_design.hpp): prints the SCM gains, the outer law and, for every tracker plugin that
//   declares the capability "ntrailer.tracker.outer_law/1", the parameters that realise it (or why
//   it cannot), and checks the result with the sampled linearisation.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "config.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/gain_design.hpp"
#include "ntrailer/linearization.hpp"
#include "ntrailer/plugin_registry.hpp"
#include "ntrailer/capabilities/outer_law.hpp"
#include "analysis.hpp"
#include "command_line.hpp"

namespace po = boost::program_options;

namespace ntrailer {
namespace {

/// The instants at which the reference is frozen: one for constant profiles, else M over a period.
std::vector<double> frozen_instants(const Profile& omega, const Profile& v, int m, double horizon) {
  const bool varies_w = omega.a != 0.0 && omega.b != 0.0, varies_v = v.a != 0.0 && v.b != 0.0;
  if (!varies_w && !varies_v) return {0.0};
  double period = horizon;
  if (varies_w && !varies_v) period = 2 * std::numbers::pi / omega.b;
  if (varies_v && !varies_w) period = 2 * std::numbers::pi / v.b;
  if (varies_w && varies_v && omega.b == v.b) period = 2 * std::numbers::pi / omega.b;
  std::vector<double> t;
  for (int j = 0; j < m; ++j) t.push_back(period * j / m);
  return t;
}

}  // namespace

int cmd_stability(const std::vector<std::string>& args) {
  int frozen = 24, n_eig = 4;
  po::options_description d("options");
  d.add_options()("frozen", po::value(&frozen), "frozen instants over one period of a time-varying reference (24)");
  d.add_options()("eigenvalues", po::value(&n_eig), "dominant eigenvalues printed per instant (4)");
  const auto c = parse_config_command("stability",
                       "Local exponential stability of the sampled closed loop about its steady motion on the\n"
                       "reference (frozen-time for a time-varying reference): spectral radius rho of the one-sample\n"
                       "map (stable when rho < 1) and the rate ln(rho)/h in 1/s, with the dominant eigenvalues as\n"
                       "continuous-time equivalents s = ln(lambda)/h.",
                       d, args);
  if (!c) return 0;
  if (frozen < 1) throw InputError("--frozen: must be >= 1");
  const Config cfg = load_config(c->config, c->sets, {c->plugin_paths.begin(), c->plugin_paths.end()});
  const RunSetup setup = instantiate(cfg);
  if (!setup.controller) throw InputError(cfg.file.string() + ": controller: stability linearises the cascade; not a controller.plugin");
  if (cfg.reference_plugin.plugin)
    throw InputError(cfg.file.string() + ": reference.plugin: stability freezes the unicycle form's omega_t, v_t; not a reference plugin");
  const double h = setup.options.sample_period;
  std::printf("# %s: N = %d, h = %g s; rho = spectral radius of the one-sample map, rate = ln(rho)/h [1/s]\n",
              cfg.name.c_str(), cfg.trailers(), h);
  std::printf("%10s %10s %10s %16s %12s  dominant s = ln(lambda)/h [1/s]\n", "tau", "omega_t", "v_t", "rho", "rate");
  double worst = -INFINITY, worst_tau = 0.0;
  bool smooth = true;
  for (double tau : frozen_instants(cfg.omega_t, cfg.v_t, frozen, cfg.simulation.horizon)) {
    SampledLinearization L;
    try {
      L = linearize_sampled(*setup.plant, *setup.controller, cfg.omega_t(tau), cfg.v_t(tau), setup.options);
    } catch (const std::invalid_argument& e) {
      throw InputError(cfg.file.string() + ": " + e.what());
    }
    std::printf("%10.4f %10.5f %10.5f %16.12f %12.5f ", tau, L.omega_t, L.v_t, L.spectral_radius, L.rate);
    for (int k = 0; k < std::min<int>(n_eig, L.eigenvalues.size()); ++k) {
      const std::complex<double> s = std::log(L.eigenvalues[k]) / h;
      if (k && std::abs(L.eigenvalues[k] - std::conj(L.eigenvalues[k - 1])) < 1e-12 && s.imag() < 0) continue;
      std::printf(" %.4g%+.4gi", s.real(), s.imag());
    }
    std::printf("\n");
    if (!L.differentiable()) {
      std::printf("# not differentiable at the steady motion (differences at two step sizes disagree by %.2g): "
                  "the eigenvalues decide nothing here\n", L.inconsistency);
      smooth = false;
    }
    if (L.rate > worst) worst = L.rate, worst_tau = tau;
  }
  if (!smooth) {
    std::printf("# no verdict: the loop is not differentiable at its steady motion (e.g. a non-Lipschitz "
                "differentiator such as levant); simulate instead\n");
    return 0;
  }
  std::printf("# worst rate %.6g 1/s at tau = %g: %s\n", worst, worst_tau,
              worst < 0 ? "locally exponentially stable" : "UNSTABLE (a deviation grows)");
  return 0;
}

}  // namespace ntrailer

namespace ntrailer {
namespace {

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

/// A tracker plugin on the search path that declares the outer-law capability, and its answer.
struct Realisation {
  std::shared_ptr<const LoadedPlugin> plugin;
  OuterLawRealisation r;
  bool ok() const { return r.why_not.empty(); }
  /// {plugin: NAME, params: {...}}: the design's values and the fixed ones, in declaration order.
  std::string yaml() const {
    std::string params;
    for (const ParameterSpec& s : plugin->descriptor->parameters)
      for (const auto* list : {&r.fixed, &r.values})
        for (const auto& [name, value] : *list)
          if (name == s.name) params += (params.empty() ? "" : ", ") + name + ": " + fmt(value);
    return "{plugin: " + plugin->descriptor->name + ", params: {" + params + "}}";
  }
  std::string line() const {
    if (!ok()) return "  " + plugin->descriptor->name + ": not realisable (" + r.why_not + ")";
    std::string values;
    for (const auto& [name, value] : r.values) values += (values.empty() ? "" : ", ") + name + " = " + fmt(value);
    return "  " + plugin->descriptor->name + " (" + r.model + "): " + values;
  }
};

/// Every tracker on the search path that can say how it realises `law` (capability
/// "ntrailer.tracker.outer_law/1"), in search order.
std::vector<Realisation> realisations(PluginRegistry& reg, const OuterLaw& law) {
  std::vector<Realisation> out;
  for (const auto& p : reg.discover().plugins) {
    if (p->descriptor->interface != kind_of<Tracker>().interface) continue;
    if (const auto* c = PluginRegistry::capability<OuterLawCapability>(*p)) out.push_back({p, c->realise(law)});
  }
  return out;
}

/// The realisation used for the check: --tracker NAME, else the first that realises the law.
const Realisation* chosen(const std::vector<Realisation>& all, const std::string& name) {
  for (const Realisation& r : all)
    if (r.ok() && (name.empty() || r.plugin->descriptor->name == name)) return &r;
  if (!name.empty())
    throw InputError("--tracker " + name + ": no tracker plugin of that name on the search path realises this "
                     "outer law (see the list above)");
  return nullptr;
}

void require_finite_positive(const char* option, double x) {
  if (!std::isfinite(x) || !(x > 0))
    throw InputError(std::string(option) + " " + fmt(x) + ": must be a finite number > 0");
}

/// The sampled loop with the design's values (β̇_d := 0) on a straight line.
void check_design(const ConfigCommand& c, const std::string& gains, const std::string& tracker, double v,
                  const Eigen::VectorXcd& poles) {
  std::vector<std::string> sets = c.sets;
  for (std::string s : {"controller.gains=" + gains, "controller.tracker=" + tracker,
                        std::string("controller.estimators={plugin: zero}")})
    sets.push_back(s);
  const Config check = load_config(c.config, sets, {c.plugin_paths.begin(), c.plugin_paths.end()});
  const RunSetup setup = instantiate(check);
  double slowest = -INFINITY;
  for (int i = 0; i < poles.size(); ++i) slowest = std::max(slowest, poles[i].real());
  try {
    const SampledLinearization lin = linearize_sampled(*setup.plant, *setup.controller, 0.0, v, setup.options);
    std::printf("# check: sampled loop on a line (h = %g s): rate %.6g 1/s (continuous design: %.6g)\n",
                setup.options.sample_period, lin.rate, slowest);
  } catch (const std::invalid_argument& e) {
    std::printf("# check skipped: %s\n", e.what());
  }
}

}  // namespace

int cmd_design(const std::vector<std::string>& args) {
  double q = 1.0, r = 1.0;
  std::string tracker_name;
  po::options_description d("options");
  d.add_options()("q", po::value(&q), "state weight: Q = q I on [beta_1..beta_N, theta, y] (1)");
  d.add_options()("r", po::value(&r), "input weight on omega_0 (1)");
  d.add_options()("tracker", po::value(&tracker_name),
                  "tracker plugin used for the check (default: the first listed that realises the design)");
  const auto c = parse_config_command("design",
                       "LQR on the straight-line linearisation of the config's vehicle (the controller's lengths,\n"
                       "its v_t), realised in the SCM cascade with beta_dot_d := 0: SCM gains k_1..k_N and the\n"
                       "outer law omega_dN = -c_theta theta - c_y y, with the parameters of every tracker plugin\n"
                       "that declares how to realise it (capability ntrailer.tracker.outer_law/1).\n"
                       "The result is checked with the sampled linearisation (ntrailer stability) on a line.",
                       d, args);
  if (!c) return 0;
  require_finite_positive("--q", q);
  require_finite_positive("--r", r);
  const Config cfg = load_config(c->config, c->sets, {c->plugin_paths.begin(), c->plugin_paths.end()});
  if (cfg.reference_plugin.plugin)
    throw InputError(cfg.file.string() + ": reference.plugin: design needs the unicycle form's constant v_t; not a reference plugin");
  if (cfg.v_t.a != 0.0 && cfg.v_t.b != 0.0)
    throw InputError(cfg.file.string() + ": reference.v: design needs a constant v_t");
  const double v = cfg.v_t(0.0);
  const std::vector<double>& L = cfg.model_lengths;
  const int N = cfg.trailers();
  const StraightLineModel m = straight_line_model(L, v);
  const Eigen::VectorXd K = lqr_gain(m, q * Eigen::MatrixXd::Identity(N + 2, N + 2), r);
  const CascadeGains g = realize_in_cascade(K, L, v);
  const Eigen::VectorXcd poles = (m.A - m.B * K.transpose()).eigenvalues();

  std::string gains = "[";
  for (int i = 0; i < N; ++i) gains += (i ? ", " : "") + fmt(g.k[i]);
  gains += "]";
  std::printf("# LQR on the straight-line linearisation: N = %d, v_t = %g m/s, Q = %g I, r = %g\n", N, v, q, r);
  std::printf("# continuous closed-loop eigenvalues:");
  for (int i = 0; i < poles.size(); ++i) std::printf(" %.4g%+.4gi", poles[i].real(), poles[i].imag());
  std::printf("\n# max |K| = %.3g (the state feedback the cascade realises)\n", K.cwiseAbs().maxCoeff());
  std::printf("controller.gains = %s\n", gains.c_str());
  std::printf("outer law: c_theta = %s 1/s, c_y = %s 1/(m s)\n", fmt(g.c_theta).c_str(), fmt(g.c_y).c_str());
  std::vector<std::filesystem::path> extra(c->plugin_paths.begin(), c->plugin_paths.end());
  extra.insert(extra.end(), cfg.plugin_path.begin(), cfg.plugin_path.end());
  PluginRegistry reg(extra);
  const std::vector<Realisation> all = realisations(reg, OuterLaw{g.c_theta, g.c_y, v});
  for (const Realisation& x : all) std::printf("%s\n", x.line().c_str());
  for (int i = 0; i < N; ++i)
    if (!(g.k[i] > 0)) std::printf("# note: k_%d = %s <= 0 (outside the paper's k_i > 0)\n", i + 1, fmt(g.k[i]).c_str());
  const Realisation* use = chosen(all, tracker_name);
  if (!use) {
    std::printf("# no tracker plugin on the search path realises this outer law: check skipped\n");
    return 0;
  }
  const std::string tracker = use->yaml();
  check_design(*c, gains, tracker, v, poles);
  std::printf("# use: --set 'controller.gains=%s' --set 'controller.tracker=%s' --set 'controller.estimators={plugin: zero}'\n",
              gains.c_str(), tracker.c_str());
  return 0;
}

}  // namespace ntrailer
