#include "aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "atomic_file.hpp"
#include "ntrailer/shortest.hpp"
#include "summary_schema.hpp"

namespace ntrailer {

double quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return std::nan("");
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - i) * (v[i + 1] - v[i]);
}

std::size_t column_index(const ResultsDb& db, const std::string& name) {
  const auto& c = db.columns();
  const auto it = std::find_if(c.begin(), c.end(), [&](const Column& x) { return x.name == name; });
  if (it == c.end()) throw std::runtime_error(db.file().string() + ": no column " + name);
  return static_cast<std::size_t>(it - c.begin());
}

std::size_t not_simulated(ResultsDb& db) {
  const std::size_t t = column_index(db, "termination");
  std::size_t n = 0;
  for (const auto& [id, row] : db.rows()) n += !simulated(cell_text(row[t]));
  return n;
}

std::string write_aggregate(const std::filesystem::path& out, ResultsDb& db, const PointStats* points) {
  const auto& rows = db.rows();
  const std::size_t t = column_index(db, "termination");
  std::map<std::string, std::size_t> counts;
  for (const auto& [id, row] : rows) ++counts[cell_text(row[t])];
  nlohmann::ordered_json js;
  js["runs"] = rows.size();
  js["termination"] = counts;
  std::ostringstream md;
  md << "| termination | runs |\n|---|---|\n";
  for (const auto& [k, n] : counts) md << "| " << k << " | " << n << " |\n";
  const double qs[] = {0.0, 0.05, 0.25, 0.5, 0.75, 0.95, 1.0};
  for (const SummaryField& f : summary_fields()) {
    if (!f.quantiles) continue;
    const std::size_t c = column_index(db, f.name);
    std::vector<double> e;
    for (const auto& [id, row] : rows)
      if (cell_text(row[t]) == "ok" && std::holds_alternative<double>(row[c])) e.push_back(std::get<double>(row[c]));
    std::sort(e.begin(), e.end());
    md << "\n" << f.name << " over the ok runs (" << e.size() << "):\n\n| quantile | value |\n|---|---|\n";
    auto& q = js[std::string(f.name) + "_quantiles"] = nlohmann::ordered_json::object();
    for (double p : qs) {
      const double v = quantile(e, p);
      char b[32];
      std::snprintf(b, sizeof b, "%.4g", v);
      md << "| " << shortest(p) << " | " << (e.empty() ? "-" : b) << " |\n";
      q[shortest(p)] = e.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v);
    }
  }
  if (points) {
    js["per_point"] = point_statistics(*points, db);
    md << write_points(out, js["per_point"]);
  } else {
    std::filesystem::remove(out / "points.csv");  // none from an earlier sweep into this folder
  }
  write_atomically(out / "aggregate.md", md.str());
  write_atomically(out / "aggregate.json", js.dump(2) + "\n");
  return md.str();
}

}  // namespace ntrailer
