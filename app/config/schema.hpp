// The config schema (in the spirit of ROS 2's generate_parameter_library): one table of every key of
// a run config — key path, type, bounds, default, unit, doc, and how its value lands in Config and
// is written back. Reading (load_config), `--set` (a key path of this table), the validation
// messages, the resolved config.yaml (to_yaml) and the key reference (`ntrailer schema`,
// docs/configuration.md) all follow from it.
//
// The table is a flat list in document order: a key's parent map comes before it, and a key's
// reader may use what the keys above it have read (plant.lengths sets N for every list(N) below).
// Plain keys are typed (real, integer, boolean, choice, text, lists); structural ones have a kind
// of their own: a map (keys below it), a profile (a number or a map), a plugin block, the
// estimators (one plugin block per module, or one for all).
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "config.hpp"
#include "yaml_view.hpp"

namespace ntrailer {

enum class KeyKind { Map, Real, Integer, Boolean, Choice, Text, Reals, Texts, Profile, Plugin, Estimators, Parameters };
const char* to_string(KeyKind k);

/// What a key's reader has at hand besides its value.
struct ReadContext {
  Config& config;
  PluginRegistry* plugins = nullptr;  // set once plugin_path is read
  std::set<std::string> given;        // key paths present in the file or set by --set
};

struct SchemaKey {
  std::string path;                   // "simulation.substeps"
  KeyKind kind = KeyKind::Real;
  bool required = false;
  std::string required_unless;        // not required when this sibling key path is given
  std::string default_text;           // as written in config.yaml, or as documented ("file stem")
  std::optional<double> min, max;     // bounds of a number (or of each entry of a list)
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;   // Choice
  std::string count;                  // lists: "N" (one per trailer) or "1–64"
  std::string unit;
  std::string doc;
  bool flow = false;                  // Map: written as a flow map {…} in config.yaml
  bool read_first = false;            // read before every other key (plugin_path)
  /// A leaf: its reader writes only its own value into Config, from its node and the keys above it
  /// that are not leaves, and no other key's reader reads that value (resolving may: it runs again).
  /// A sweep's worker reads only the leaves again between runs that differ only in them (ReadCache).
  bool leaf = false;
  /// Reads the present value into the context's Config (for a Map: called before its keys).
  std::function<void(const YamlView&, ReadContext&)> read;
  /// Writes the value into config.yaml; none: never written (an alternative resolved into others).
  std::function<void(YAML::Emitter&, const Config&)> emit;
  /// Written only when true (none: always).
  std::function<bool(const Config&)> written;

  std::string name() const;           // last component of the path
  std::string parent() const;         // "" for a top-level key
  /// "real > 0 [s]", "list(N) of reals > 0 [m]", "`rk4` | `dopri5`" (for the reference and --help).
  std::string type_text() const;
  /// The bounds as a reason ("must be > 0") if `x` violates them, else "".
  std::string violation(double x) const;
};

/// The schema of a run config, parents before children, in the order of config.yaml.
const std::vector<SchemaKey>& config_schema();
/// The key at `path`, or nullptr.
const SchemaKey* find_key(const std::string& path);
/// The keys directly below `parent` ("" = top level), in schema order.
std::vector<const SchemaKey*> children(const std::string& parent);

/// The schema for a reader: one line per key, indented by depth (`ntrailer schema`).
std::string schema_text();
/// Every key path with type, default, bounds, unit and doc as JSON (`ntrailer schema --json`).
std::string schema_json();
/// The key reference of docs/configuration.md, between its schema markers (`ntrailer schema --markdown`).
std::string schema_markdown();

}  // namespace ntrailer
