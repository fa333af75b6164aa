// A run described by a YAML file (docs/configuration.md): parsed strictly, plugins resolved and
// their parameters validated, every default filled in and reported back by to_yaml().
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ntrailer/cascade_controller.hpp"
#include "ntrailer/kinds/controller.hpp"
#include "ntrailer/kinds/reference.hpp"
#include "ntrailer/plant.hpp"
#include "ntrailer/plugin_registry.hpp"
#include "ntrailer/profile.hpp"
#include "ntrailer/reference.hpp"
#include "ntrailer/simulator.hpp"

namespace YAML {
class Node;
}

namespace ntrailer {

/// output.writer_thread: where the rows of timeseries.csv are formatted and written.
enum class WriterThread { Auto, On, Off };

struct PluginChoice {
  std::shared_ptr<const LoadedPlugin> plugin;
  ParameterValues params;
  /// Where each given parameter was written (YamlView::where: "file:line:col: key.path" or "--set …"),
  /// for a refusal the plugin makes later (a controller's ControllerInputError names the key).
  std::map<std::string, std::string> where;
};

struct Config {
  std::string name;
  std::string description;
  std::filesystem::path file;

  // plant
  std::string plant_model = "standard";  // standard | off_axle
  std::vector<double> lengths;           // L_i of the vehicle
  std::vector<double> hitch_offsets;     // b_i (off_axle)
  std::vector<double> q0;                // [β_1..β_N, θ_N, x_N, y_N]
  std::optional<Posture<double>> near_reference;  // plant.initial.near_reference: q̄(0) − q̄_t(0), β(0) = β_t(0)
  std::optional<ActuatorLimits> actuator;         // plant.actuator: bounds and lag of the tractor's inputs
  std::optional<Footprint> footprint;             // plant.footprint: the segments' outlines (swept path)
  std::optional<GovernorParameters> governor;     // plant.actuator.governor: the time-scaling governor
  bool governor_enabled = true;                   // plant.actuator.governor.enabled

  // reference (last trailer)
  Profile omega_t, v_t;
  Posture<double> ref_start;

  // controller
  std::vector<double> model_lengths;     // L_is used by the controller
  std::vector<double> gains;             // k_1..k_N
  bool folding_avoidance = true;
  PluginChoice tracker;
  std::vector<PluginChoice> estimators;  // module 1..N
  /// controller.plugin: a whole-vehicle controller (kind `controller`, docs/baselines.md) instead of
  /// the cascade; empty (no plugin) for the built-in cascade of the keys above.
  PluginChoice controller_plugin;
  /// reference.plugin: a reference generator (kind `reference`, docs/references.md); empty for the
  /// unicycle form (reference.omega, .v, .initial: the `unicycle` plugin's parameters as keys).
  PluginChoice reference_plugin;
  /// reference.plugin's reference, built once the horizon is known (load_config checks it there).
  std::shared_ptr<const Reference> built_reference;

  SimulationOptions simulation;
  MeasurementNoise noise;
  WriterThread writer_thread = WriterThread::Auto;  // output.writer_thread
  std::vector<std::filesystem::path> plugin_path;   // as given in the config (resolved)
  std::vector<std::filesystem::path> search_path;   // every folder searched for plugins, in order

  int trailers() const { return static_cast<int>(lengths.size()); }
};

/// Empty if `name` is a plain file name (1–128 of A–Z a–z 0–9 . _ - +, not starting with `.` or `-`),
/// else the reason. A run's `name` and a sweep's `name` name a folder below results/: `--out`
/// is the way to choose another folder.
std::string validate_run_name(std::string_view name);

/// Reads, validates and resolves a config. Throws InputError (with file:line: key.path) on bad input.
Config load_config(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                   const std::vector<std::filesystem::path>& extra_plugin_paths,
                   PluginRegistry* reuse = nullptr);  // a registry to reuse when its search path matches

/// What load_config keeps of a read of a parsed base (the keys read, before the cross-key rules):
/// a later run of the same base, registry and plugin paths whose overrides differ from that read's
/// only in the values of leaf keys (SchemaKey::leaf: plant.initial.*, noise.seed) starts from it,
/// reads those keys again and resolves as a fresh read does. A sweep's worker keeps one.
class ReadCache {
 public:
  ReadCache();
  ~ReadCache();
  struct Last;  // config.cpp
  std::unique_ptr<Last> last;
};

/// The same from a file parsed once (yaml_view.hpp): what a sweep's worker does at every run.
/// `read`, when given, is shown the tree the config is read from (its overrides applied) before
/// it is read: the worker's resume key hashes it (app/batch/resume_key.hpp). With `cache` (and
/// `reuse`), a read that needs only its leaves again starts from the cache's last read.
class ParsedYaml;
Config load_config(const ParsedYaml& base, const std::vector<std::string>& overrides,
                   const std::vector<std::filesystem::path>& extra_plugin_paths, PluginRegistry* reuse = nullptr,
                   const std::function<void(const YAML::Node&)>& read = {}, ReadCache* cache = nullptr);

/// The fully resolved config (defaults, plugin versions and files included) as YAML text.
std::string to_yaml(const Config& c);

/// Everything a run needs, instantiated from a config (plugins kept loaded by the objects).
struct RunSetup {
  std::unique_ptr<Plant> plant;
  std::shared_ptr<const Reference> reference;
  std::unique_ptr<CascadeController> controller;   // the built-in cascade (none with controller.plugin)
  std::shared_ptr<const ControllerFactory> factory;  // controller.plugin: keeps its library loaded
  std::unique_ptr<Controller> whole_vehicle;        // controller.plugin's controller
  const Controller& active() const;                 // the controller of the run
  ClosedLoop loop() const;
  std::vector<double> q0;
  SimulationOptions options;
  MeasurementNoise noise;
  std::optional<ActuatorLimits> actuator;
  std::optional<Footprint> footprint;
  std::optional<GovernorParameters> governor;  // plant.actuator.governor when enabled
  /// The run's notices (run_notices.hpp): each printed once on stderr as "NAME: note: TEXT" (NAME:
  /// the config's name) and reported in summary.json's `notices`.
  std::unique_ptr<RunNotices> notices;
};
RunSetup instantiate(const Config& c);

}  // namespace ntrailer
