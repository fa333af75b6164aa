// ntrailer compare CONFIG... [--variant "LABEL: KEY=VALUE; KEY=VALUE"]... [--spec FILE] [--set ...]
//                 [--out DIR] [--jobs J] [--plugin-path DIR]...
// Runs every config × every variant (trackers × scenarios × estimator choices) on all cores and
// writes DIR/table.md, DIR/table.csv (one row per run) and, when matplotlib is available,
// DIR/e_norm.png: ‖ē(τ)‖ of all runs on a log scale. A run that fails is a row with its reason.
#include <boost/program_options.hpp>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "batch.hpp"
#include "command_line.hpp"
#include "compare.hpp"
#include "ntrailer/error.hpp"
#include "aggregate.hpp"
#include "batch_command.hpp"
#include "csv.hpp"
#include "run_output.hpp"
#include "summary_schema.hpp"
#include "yaml_view.hpp"

namespace po = boost::program_options;

namespace ntrailer {
namespace {

struct Variant {
  std::string label;
  std::vector<std::string> sets;
};

/// A config file, optionally with its own label and overrides (e.g. a start near the reference).
struct Scenario {
  std::string config;
  std::string label;
  std::vector<std::string> sets;
};

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(s.begin());
  return s;
}

/// "LABEL: KEY=VALUE; KEY=VALUE" (';' separates overrides; a bare LABEL means no override).
Variant parse_variant(const std::string& text) {
  Variant v;
  const auto colon = text.find(':');
  const auto eq = text.find('=');
  if (colon == std::string::npos || (eq != std::string::npos && eq < colon)) {
    if (eq != std::string::npos) throw InputError("--variant '" + text + "': expected 'LABEL: KEY=VALUE; ...'");
    v.label = trim(text);
    return v;
  }
  v.label = trim(text.substr(0, colon));
  std::string rest = text.substr(colon + 1);
  std::size_t depth = 0, start = 0;
  for (std::size_t i = 0; i <= rest.size(); ++i) {  // split on ';' outside brackets
    if (i < rest.size() && (rest[i] == '[' || rest[i] == '{')) ++depth;
    if (i < rest.size() && (rest[i] == ']' || rest[i] == '}') && depth) --depth;
    if (i == rest.size() || (rest[i] == ';' && depth == 0)) {
      const std::string s = trim(rest.substr(start, i - start));
      if (!s.empty()) v.sets.push_back(s);
      start = i + 1;
    }
  }
  if (v.label.empty()) throw InputError("--variant '" + text + "': empty label");
  return v;
}

std::string safe(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_' ? c : '_';
  return o;
}

/// A compare spec file: scenarios (config files relative to the spec, or {config, label, set}),
/// variants [{label, set}], and overrides for every run (set).
void read_spec(const std::string& file, std::vector<Scenario>& scenarios, std::vector<Variant>& variants,
               std::vector<std::string>& sets) {
  auto src = std::make_shared<YamlSource>();
  YAML::Node root = load_yaml(file, {}, *src);
  const YamlView v(root, "", src);
  v.expect_map({"scenarios", "variants", "set"});
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  const YamlView sc = v.at("scenarios");
  for (std::size_t i = 0; i < sc.size(); ++i) {
    const YamlView item = sc.item(i);
    Scenario s;
    if (item.node().IsScalar()) {
      s.config = item.text();
    } else {
      item.expect_map({"config", "label", "set"});
      s.config = item.at("config").text();
      if (auto l = item.maybe("label")) s.label = l->text();
      if (auto x = item.maybe("set")) s.sets = x->texts();
    }
    s.config = (base / s.config).lexically_normal().string();
    if (!std::filesystem::exists(s.config)) item.fail("no such config: " + s.config);
    scenarios.push_back(s);
  }
  if (auto sv = v.maybe("set"))
    for (const auto& s : sv->texts()) sets.push_back(s);
  if (auto vv = v.maybe("variants")) {
    for (std::size_t i = 0; i < vv->size(); ++i) {
      const YamlView item = vv->item(i);
      item.expect_map({"label", "set"});
      Variant var{item.at("label").text(), {}};
      if (auto s = item.maybe("set")) var.sets = s->texts();
      variants.push_back(var);
    }
  }
}

}  // namespace

std::string tools_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const auto installed = exe.parent_path().parent_path() / "share" / "ntrailer" / "tools";
  if (!ec && std::filesystem::exists(installed / "plot.py")) return installed.string();
  return NTRAILER_SOURCE_TOOLS_DIR;
}

namespace {

/// The text of a table cell: the schema field's format, "null" for a simulated run's absent value.
std::string table_cell(const SummaryField& f, const Cell& c, bool was_simulated) {
  if (std::holds_alternative<std::monostate>(c)) return was_simulated ? "null" : "";
  if (f.type == FieldType::Text) return cell_text(c);
  const double x = std::holds_alternative<double>(c) ? std::get<double>(c) : static_cast<double>(std::get<long long>(c));
  char b[32];
  std::snprintf(b, sizeof b, f.table, x);
  return b;
}

/// table.csv and table.md: one row per run (in the order of `runs`), the schema's table fields.
void write_tables(const std::filesystem::path& out, const std::vector<BatchRun>& runs, ResultsDb& db) {
  std::map<std::string, std::vector<Cell>> by_id;
  for (auto& [id, row] : db.rows()) by_id[id] = std::move(row);
  std::vector<std::string> header{"scenario", "variant"};
  std::vector<std::pair<const SummaryField*, std::size_t>> fields;  // field, its index in a row
  const auto& columns = db.columns();
  for (const SummaryField& f : summary_fields()) {
    if (!f.table) continue;
    const auto it = std::find_if(columns.begin(), columns.end(), [&](const Column& c) { return c.name == f.name; });
    fields.emplace_back(&f, static_cast<std::size_t>(it - columns.begin()));
    header.push_back(f.name);
  }
  const std::size_t termination = static_cast<std::size_t>(
      std::find_if(columns.begin(), columns.end(), [](const Column& c) { return c.name == "termination"; }) - columns.begin());
  CsvWriter csv;
  csv.row(header);
  std::ostringstream md;
  const auto md_cell = [](std::string v) {
    for (std::size_t i = 0; (i = v.find('|', i)) != std::string::npos; i += 2) v.replace(i, 1, "\\|");
    for (char& c : v) c = c == '\n' || c == '\r' ? ' ' : c;
    return v;
  };
  md << "|";
  for (const auto& h : header) md << " " << h << " |";
  md << "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) md << "---|";
  md << "\n";
  for (const BatchRun& r : runs) {
    const std::vector<Cell>& row = by_id.at(r.id);
    std::vector<std::string> cells{cell_text(r.columns[0]), cell_text(r.columns[1])};
    for (const auto& [f, i] : fields) cells.push_back(table_cell(*f, row[i], simulated(cell_text(row[termination]))));
    csv.row(cells);
    md << "|";
    for (const auto& c : cells) md << " " << md_cell(c) << " |";
    md << "\n";
  }
  write_atomically(out / "table.csv", csv.str());
  write_atomically(out / "table.md", md.str());
  std::cout << md.str();
}

/// e_norm.png: ‖ē(τ)‖ of every run with a time series (tools/plot.py, needs matplotlib).
void plot(const std::string& out, const std::vector<BatchRun>& runs) {
  std::string cmd = "python3 '" + tools_dir() + "/plot.py' fig6";
  std::string lab;
  for (const BatchRun& r : runs) {
    if (!std::filesystem::exists(r.out / "timeseries.csv")) continue;
    cmd += " '" + r.out.string() + "'";
    lab += " '" + cell_text(r.columns[0]) + " " + cell_text(r.columns[1]) + "'";
  }
  cmd += " --labels" + lab + " --out '" + out + "/e_norm' > /dev/null 2>&1";
  if (!lab.empty() && std::system(cmd.c_str()) != 0)
    std::cerr << "note: e_norm.png not drawn (python3 with matplotlib needed: " << tools_dir() << "/plot.py)\n";
}

/// The runs: every scenario × every variant, folders under out/runs.
std::vector<BatchRun> compare_runs(const std::vector<Scenario>& scenarios, const std::vector<Variant>& variants,
                                   const std::vector<std::string>& sets, const std::string& out) {
  std::vector<BatchRun> runs;
  for (const auto& c : scenarios)
    for (const auto& v : variants) {
      const std::string scenario = c.label.empty() ? std::filesystem::path(c.config).stem().string() : c.label;
      BatchRun r;
      r.id = safe(scenario) + "__" + safe(v.label);
      r.config = c.config;
      r.sets = sets;
      r.sets.insert(r.sets.end(), c.sets.begin(), c.sets.end());
      r.sets.insert(r.sets.end(), v.sets.begin(), v.sets.end());
      for (int k = 2; std::any_of(runs.begin(), runs.end(), [&](const BatchRun& o) { return o.id == r.id; }); ++k)
        r.id = safe(scenario) + "__" + safe(v.label) + "-" + std::to_string(k);
      r.out = std::filesystem::path(out) / "runs" / r.id;
      r.columns = {scenario, v.label};
      runs.push_back(r);
    }
  return runs;
}

}  // namespace

int cmd_compare(const std::vector<std::string>& args) {
  std::vector<std::string> configs, variant_texts, sets;
  std::string out = "results/compare", spec;
  BatchOptions o;
  bool help = false, no_plot = false;
  po::options_description d("options");
  d.add_options()("help,h", po::bool_switch(&help), "show this help")(
      "variant,V", po::value(&variant_texts)->composing(),
      "a variant 'LABEL: KEY=VALUE; KEY=VALUE' applied to every config (repeatable)")(
      "spec", po::value(&spec), "a YAML file with scenarios:, variants: [{label, set: [...]}] and set:")(
      "set,s", po::value(&sets)->composing(), "override applied to every run")(
      "out,o", po::value(&out), "output folder (default results/compare)")(
      "no-plot", po::bool_switch(&no_plot), "do not draw e_norm.png");
  add_batch_options(d, o);
  parse_with_positional(args, d, "config", configs);
  if (help) {
    std::cout << "usage: ntrailer compare CONFIG... [options]\n\n"
              << "Runs configs x variants in parallel; writes results.db, table.md, table.csv and e_norm.png.\n"
              << "Exit status: 0 when every run was simulated (whatever its termination), 3 when some run was not\n"
              << "(invalid input, crash), 2 for invalid input of the command itself, 1 for an internal error.\n\n"
              << d;
    return 0;
  }
  std::vector<Variant> variants;
  std::vector<Scenario> scenarios;
  for (const auto& c : configs) scenarios.push_back({c, "", {}});
  if (!spec.empty()) read_spec(spec, scenarios, variants, sets);
  for (const auto& t : variant_texts) variants.push_back(parse_variant(t));
  if (scenarios.empty()) throw InputError("ntrailer compare: no CONFIG given (see --help)");
  if (variants.empty()) variants.push_back({"as-is", {}});
  for (const auto& c : scenarios)
    if (!std::filesystem::exists(c.config)) throw InputError(c.config + ": cannot open the config file");

  const std::vector<BatchRun> runs = compare_runs(scenarios, variants, sets, out);
  FolderLock lock(out);
  ResultsDb db(std::filesystem::path(out) / "results.db", batch_columns({{"scenario", "TEXT"}, {"variant", "TEXT"}}));
  finish_batch_options(o, out);
  o.label = "compare";
  o.keep_runs = true;  // the plot reads the time series
  const BatchCount n = run_batch(runs, o, db);
  write_tables(out, runs, db);
  if (!no_plot) plot(out, runs);
  return batch_exit(n, db, "table in " + out + "/table.md");
}

}  // namespace ntrailer
