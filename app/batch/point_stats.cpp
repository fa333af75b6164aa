#include "point_stats.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "aggregate.hpp"
#include "atomic_file.hpp"
#include "csv.hpp"
#include "summary_schema.hpp"

namespace ntrailer {
namespace {

/// The metrics whose quantiles each point gets: the schema's `quantiles` fields and the success field.
std::vector<std::string> metrics(const PointSuccess& s) {
  std::vector<std::string> m;
  for (const SummaryField& f : summary_fields())
    if (f.quantiles) m.push_back(f.name);
  if (std::find(m.begin(), m.end(), s.field) == m.end()) m.push_back(s.field);
  return m;
}

std::optional<double> number(const Cell& c) {
  if (std::holds_alternative<double>(c)) return std::get<double>(c);
  if (std::holds_alternative<long long>(c)) return static_cast<double>(std::get<long long>(c));
  return std::nullopt;
}

nlohmann::ordered_json json_cell(const Cell& c) {
  if (std::holds_alternative<std::string>(c)) return std::get<std::string>(c);
  if (const auto x = number(c)) return std::holds_alternative<long long>(c) ? nlohmann::ordered_json(std::get<long long>(c))
                                                                           : nlohmann::ordered_json(*x);
  return nullptr;
}

struct Point {
  std::vector<Cell> key;
  std::size_t runs = 0, ok = 0, success = 0;
  std::vector<std::vector<double>> values;  // per metric, over the ok runs
};

nlohmann::ordered_json point_object(const PointStats& p, const std::vector<std::string>& m, Point& pt) {
  nlohmann::ordered_json o;
  for (std::size_t i = 0; i < p.columns.size(); ++i) o[p.columns[i]] = json_cell(pt.key[i]);
  o["runs"] = pt.runs;
  o["ok"] = pt.ok;
  o["success"] = pt.success;
  o["success_rate"] = static_cast<double>(pt.success) / static_cast<double>(pt.runs);
  for (std::size_t j = 0; j < m.size(); ++j) {
    std::sort(pt.values[j].begin(), pt.values[j].end());
    auto& q = o[m[j]] = nlohmann::ordered_json::object();
    for (const auto& [name, at] : {std::pair{"p05", 0.05}, {"p50", 0.5}, {"p95", 0.95}})
      q[name] = pt.values[j].empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(quantile(pt.values[j], at));
  }
  return o;
}

/// One cell into points.csv (full precision) and aggregate.md (4 digits, "-" when empty).
void table_cell(const nlohmann::ordered_json& c, CsvWriter& csv, std::ostringstream& md) {
  char b[32] = "-";
  if (c.is_string()) csv.text(c.get<std::string>());
  else if (c.is_number_integer()) csv.integer(c.get<long long>()), std::snprintf(b, sizeof b, "%lld", c.get<long long>());
  else if (c.is_number()) csv.number(c.get<double>()), std::snprintf(b, sizeof b, "%.4g", c.get<double>());
  else csv.empty();
  md << " " << (c.is_string() ? c.get<std::string>() : std::string(b)) << " |";
}

}  // namespace

nlohmann::ordered_json point_statistics(const PointStats& p, ResultsDb& db) {
  const std::vector<std::string> m = metrics(p.success);
  std::vector<std::size_t> key_at, metric_at;
  for (const auto& c : p.columns) key_at.push_back(column_index(db, c));
  for (const auto& f : m) metric_at.push_back(column_index(db, f));
  const std::size_t t = column_index(db, "termination"), s = column_index(db, p.success.field);
  std::vector<Point> points;
  std::map<std::vector<Cell>, std::size_t> index;  // a point's place in `points`
  for (const auto& [id, row] : db.rows()) {
    std::vector<Cell> key;
    for (std::size_t c : key_at) key.push_back(row[c]);
    const auto [at, fresh] = index.emplace(key, points.size());
    if (fresh) points.push_back(Point{key, 0, 0, 0, std::vector<std::vector<double>>(m.size())});
    Point& pt = points[at->second];
    ++pt.runs;
    if (cell_text(row[t]) != "ok") continue;
    ++pt.ok;
    const auto v = number(row[s]);
    pt.success += v.has_value() && (!p.success.below || *v < *p.success.below);
    for (std::size_t j = 0; j < m.size(); ++j)
      if (const auto x = number(row[metric_at[j]])) pt.values[j].push_back(*x);
  }
  nlohmann::ordered_json o;
  o["columns"] = p.columns;
  o["success"] = {{"field", p.success.field}, {"below", p.success.below ? nlohmann::ordered_json(*p.success.below) : nullptr}};
  o["points"] = nlohmann::ordered_json::array();
  for (Point& pt : points) o["points"].push_back(point_object(p, m, pt));
  return o;
}

std::string write_points(const std::filesystem::path& out, const nlohmann::ordered_json& stats) {
  const std::vector<std::string> m = metrics(point_stats_from_json(stats).success);
  std::vector<std::string> header = stats["columns"];
  for (const char* c : {"runs", "ok", "success", "success_rate"}) header.push_back(c);
  for (const auto& f : m)
    for (const char* q : {"p05", "p50", "p95"}) header.push_back(f + "_" + q);
  CsvWriter csv;
  csv.row(header);
  std::ostringstream md;
  md << "\nper grid point (success: ok and " << stats["success"]["field"].get<std::string>() << " < "
     << stats["success"]["below"].dump() << "; quantiles over the ok runs):\n\n|";
  for (const auto& h : header) md << " " << h << " |";
  md << "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) md << "---|";
  for (const auto& pt : stats["points"]) {
    md << "\n|";
    const std::size_t own = stats["columns"].size() + 4;  // the point's columns, runs, ok, success, rate
    for (std::size_t i = 0; i < own; ++i) table_cell(pt[header[i]], csv, md);
    for (const auto& f : m)
      for (const char* q : {"p05", "p50", "p95"}) table_cell(pt[f][q], csv, md);
    csv.end_row();
  }
  write_atomically(out / "points.csv", csv.str());
  return md.str() + "\n";
}

PointStats point_stats_from_json(const nlohmann::json& stats) {
  PointStats p;
  p.columns = stats.at("columns").get<std::vector<std::string>>();
  p.success.field = stats.at("success").at("field").get<std::string>();
  if (const auto& b = stats.at("success").at("below"); !b.is_null()) p.success.below = b.get<double>();
  return p;
}

}  // namespace ntrailer
