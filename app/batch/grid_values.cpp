#include "grid_values.hpp"

#include <algorithm>

namespace ntrailer {
namespace {

std::string flow(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

/// The leaves of a map as (KEY.sub.path, text): scalars as written, lists as flow YAML.
void leaves(const YAML::Node& n, const std::string& path, std::vector<std::pair<std::string, std::string>>& out) {
  if (!n.IsMap()) {
    out.emplace_back(path, n.IsScalar() ? n.Scalar() : flow(n));
    return;
  }
  for (auto it = n.begin(); it != n.end(); ++it) leaves(it->second, path + "." + it->first.Scalar(), out);
}

/// One column per leaf path met in any value (in the order first met), the values' cells under them.
void block_columns(const YAML::Node& list, GridKey& g) {
  std::vector<std::vector<std::pair<std::string, std::string>>> per_value(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    leaves(list[i], g.key, per_value[i]);
    for (const auto& [column, text] : per_value[i])
      if (std::find(g.columns.begin(), g.columns.end(), column) == g.columns.end()) g.columns.push_back(column);
  }
  for (const auto& value : per_value) {
    std::vector<Cell>& row = g.cells.emplace_back(g.columns.size());
    for (const auto& [column, text] : value)
      row[std::find(g.columns.begin(), g.columns.end(), column) - g.columns.begin()] = cell_from_text(text, "");
  }
}

}  // namespace

GridKey grid_key(const std::string& key, const YamlView& list) {
  GridKey g{key, {}, {}, {}};
  bool all_maps = true;
  for (std::size_t i = 0; i < list.size(); ++i) {
    g.values.push_back(flow(list.item(i).node()));
    all_maps = all_maps && list.item(i).node().IsMap() && list.item(i).node().size() > 0;
  }
  if (g.values.empty()) list.fail("a grid dimension needs at least one value");
  if (all_maps) return block_columns(list.node(), g), g;
  g.columns = {key};
  for (const std::string& v : g.values) g.cells.push_back({cell_from_text(v, "")});
  return g;
}

}  // namespace ntrailer
