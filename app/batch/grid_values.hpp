// The values one gridded key takes and the columns of the batch table they fill. A key with
// scalar (or list) values is one column named after the key. A key whose values are all maps — a
// whole plugin block such as controller.tracker = [{plugin: vfo, params: {k_a: 2}}, {plugin:
// kanayama}] — gets one column per leaf of the maps instead of the block's YAML text:
// controller.tracker.plugin (the plugin's name) and controller.tracker.params.k_a (a number; empty
// where a block has no such parameter), so that the table can be filtered and plotted directly.
#pragma once

#include <string>
#include <vector>

#include "results_db.hpp"
#include "yaml_view.hpp"

namespace ntrailer {

struct GridKey {
  std::string key;                       // the config key path the values are written to
  std::vector<std::string> values;       // each value as flow YAML text (applied as KEY=VALUE)
  std::vector<std::string> columns;      // the columns they fill
  std::vector<std::vector<Cell>> cells;  // cells[i]: value i's cells, aligned with columns
};

/// Reads the list of values of `key` (at least one; exit-2 errors at `list`).
GridKey grid_key(const std::string& key, const YamlView& list);

}  // namespace ntrailer
