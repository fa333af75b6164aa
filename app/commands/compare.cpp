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

#include "batch.hpp"
#include "command_line.hpp"
#include "compare.hpp"
#include "ntrailer/error.hpp"
#include "run_output.hpp"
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

int cmd_compare(const std::vector<std::string>& args) {
  std::vector<std::string> configs, variant_texts, sets, plugin_paths;
  std::string out = "results/compare", spec;
  int jobs = 0;
  bool help = false, no_plot = false;
  po::options_description d("options");
  d.add_options()("help,h", po::bool_switch(&help), "show this help")(
      "variant,V", po::value(&variant_texts)->composing(),
      "a variant 'LABEL: KEY=VALUE; KEY=VALUE' applied to every config (repeatable)")(
      "spec", po::value(&spec), "a YAML file with scenarios:, variants: [{label, set: [...]}] and set:")(
      "set,s", po::value(&sets)->composing(), "override applied to every run")(
      "out,o", po::value(&out), "output folder (default results/compare)")(
      "jobs,j", po::value(&jobs), "parallel runs (default: all cores)")(
      "plugin-path,p", po::value(&plugin_paths)->composing(), "plugin folder (repeatable)")(
      "no-plot", po::bool_switch(&no_plot), "do not draw e_norm.png");
  parse_with_positional(args, d, "config", configs);
  if (help) {
    std::cout << "usage: ntrailer compare CONFIG... [options]\n\n"
              << "Runs configs x variants in parallel; writes table.md, table.csv and e_norm.png.\n\n"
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

  std::vector<BatchRun> runs;
  std::vector<std::pair<std::string, std::string>> labels;  // scenario, variant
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
      runs.push_back(r);
      labels.emplace_back(scenario, v.label);
    }
  BatchOptions o;
  o.jobs = jobs;
  o.plugin_paths = plugin_paths;
  o.label = "compare";
  o.rerun_changed = true;  // a comparison reflects the command given now
  run_batch(runs, o);

  const char* cols[] = {"status", "e_norm_tail_max", "settle_time_1e-2", "e_norm_integral", "max_abs_beta",
                        "max_abs_omega0", "max_abs_v0", "wall_s"};
  std::ostringstream csv, md;
  csv << "scenario,variant";
  md << "| scenario | variant |";
  for (const char* c : cols) {
    csv << "," << c;
    md << " " << c << " |";
  }
  csv << "\n";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < std::size(cols); ++i) md << "---|";
  md << "\n";
  std::size_t failed = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SummaryFields f = read_result(runs[i].out);
    csv << labels[i].first << "," << labels[i].second;
    md << "| " << labels[i].first << " | " << labels[i].second << " |";
    for (const char* c : cols) {
      auto it = f.find(c);
      std::string v = it == f.end() ? "" : json_text(it->second);
      if (std::string(c) == "status" && v != "ok") ++failed;
      if (v != "null" && std::string(c) != "status" && !v.empty()) {
        char b[32];
        std::snprintf(b, sizeof b, std::string(c) == "wall_s" ? "%.3f" : "%.3g", std::atof(v.c_str()));
        v = b;
      }
      std::string quoted = v;
      if (v.find(',') != std::string::npos) quoted = "\"" + v + "\"";
      csv << "," << quoted;
      std::string cell;
      for (char ch : v) cell += ch == '|' ? std::string("\\|") : std::string(1, ch);
      md << " " << cell << " |";
    }
    csv << "\n";
    md << "\n";
  }
  write_atomically(std::filesystem::path(out) / "table.csv", csv.str());
  write_atomically(std::filesystem::path(out) / "table.md", md.str());
  std::cout << md.str();
  std::cerr << runs.size() << " runs, " << failed << " not ok; table in " << out << "/table.md\n";

  if (!no_plot) {
    std::string cmd = "python3 '" + tools_dir() + "/plot.py' fig6";
    std::string lab;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (!std::filesystem::exists(runs[i].out / "timeseries.csv")) continue;
      cmd += " '" + runs[i].out.string() + "'";
      lab += " '" + labels[i].first + " " + labels[i].second + "'";
    }
    cmd += " --labels" + lab + " --out '" + out + "/e_norm' > /dev/null 2>&1";
    if (!lab.empty() && std::system(cmd.c_str()) != 0)
      std::cerr << "note: e_norm.png not drawn (python3 with matplotlib needed: " << tools_dir() << "/plot.py)\n";
  }
  return 0;
}

}  // namespace ntrailer
