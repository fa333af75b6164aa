#include "adapter.hpp"

#include <cmath>

#include "config.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/plugin_registry.hpp"
#include "run_output.hpp"
#include "schema.hpp"

namespace ntrailer::python {
namespace {

/// The config's controller with its tracker law replaced (model and estimators as configured).
std::unique_ptr<CascadeController> with_tracker(const Config& c, const CascadeController& configured,
                                                std::shared_ptr<const Tracker> tracker) {
  std::vector<std::shared_ptr<const BetaDotEstimator>> est;
  for (const auto& e : c.estimators) est.push_back(PluginRegistry::make<BetaDotEstimator>(e.plugin, e.params));
  try {
    return std::make_unique<CascadeController>(configured.model(), std::move(tracker), std::move(est));
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // e.g. an exact estimator with a tracker that has no Jet law
    throw InputError(c.file.string() + ": controller: " + e.what() + " (Python tracker)");
  }
}

TerminationInfo termination_of(const RunSummary& s) {
  TerminationInfo t;
  t.reason = to_string(s.termination);
  t.status = s.status;
  t.time = s.detail.time;
  t.value = s.detail.value;
  t.joint = s.detail.joint;
  t.plugin = s.detail.plugin;
  return t;
}

std::size_t expected_rows(const SimulationOptions& o) {
  return static_cast<std::size_t>(std::llround(o.horizon / o.log_period)) + 2;
}

}  // namespace

RunResult run(const RunRequest& rq) {
  const Config cfg = load_config(rq.config, rq.sets, rq.plugin_paths);
  RunSetup setup = instantiate(cfg);
  RunResult r;
  r.name = cfg.name;
  r.config_yaml = to_yaml(cfg);
  if (rq.tracker) {
    setup.controller = with_tracker(cfg, *setup.controller, rq.tracker);
    r.config_yaml = "# controller.tracker: the law of the Python tracker " + rq.tracker_label +
                    " replaced the plugin's below\n" + r.config_yaml;
  }
  const std::vector<std::string>& signals = setup.controller->signal_names();
  ColumnSink columns(cfg.trailers(), signals, expected_rows(cfg.simulation));
  std::size_t logged = 0;
  const auto keep = [&](const LogRecord& x) {
    columns.record(x);
    if (rq.poll && ++logged % 256 == 0) rq.poll();
  };
  RunSummary s;
  if (rq.out) {
    RunOutput writer(*rq.out, cfg.trailers(), r.config_yaml, signals);
    s = simulate(setup.loop(), [&](const LogRecord& x) {
      writer.record(x);
      keep(x);
    });
    writer.finish(s, cfg.name);
  } else {
    s = simulate(setup.loop(), keep);
  }
  r.summary_json = summary_json(s, cfg.name);
  r.termination = termination_of(s);
  r.columns = columns.take();
  return r;
}

std::string validate(const RunRequest& rq) {
  const Config cfg = load_config(rq.config, rq.sets, rq.plugin_paths);
  instantiate(cfg);  // plugins constructed: combined checks happen here too
  return to_yaml(cfg);
}

std::string schema_json() { return ntrailer::schema_json(); }

PluginList plugins(const std::vector<std::filesystem::path>& plugin_paths) {
  PluginRegistry reg(plugin_paths);
  PluginList list;
  for (const auto& p : reg.search_path()) list.search_path.push_back(p.string());
  const PluginDiscovery found = reg.discover();
  for (const auto& bad : found.problems) list.problems.push_back({bad.file.string(), bad.reason});
  for (const auto& p : found.plugins) {
    const PluginDescriptor& d = *p->descriptor;
    PluginInfo info{d.kind, d.interface, d.name, d.version, d.description, d.citation, p->file.string(), {}, {}};
    for (const auto& cap : d.capabilities) info.capabilities.push_back(cap.interface);
    for (const ParameterSpec& s : d.parameters) {
      ParameterInfo pi;
      pi.name = s.name;
      pi.type = to_string(s.type);
      pi.description = s.description;
      pi.unit = s.unit;
      pi.describe = s.describe();
      if (s.default_value) pi.default_text = to_string(*s.default_value);
      pi.min = s.min;
      pi.max = s.max;
      pi.min_exclusive = s.min_exclusive;
      pi.max_exclusive = s.max_exclusive;
      pi.choices = s.choices;
      info.parameters.push_back(std::move(pi));
    }
    list.plugins.push_back(std::move(info));
  }
  return list;
}

}  // namespace ntrailer::python
