// ntrailer sweep SWEEP.yaml [--out DIR] [--jobs J] [--shard I/N] [--plugin-path DIR]...
// ntrailer merge OUT SHARD_DIR...
//
// A sweep file varies config keys over a base config:
//   base: ../configs/paper/sim1.yaml      # relative to the sweep file
//   name: my-sweep                        # default: the sweep file's stem (and results/<name>)
//   seed: 1                               # master seed; run k gets seed splitmix64(seed, k)
//   samples: 1000                         # random draws per grid point (default 1)
//   grid:   {controller.gains.0: [30, 50, 70]}                # cartesian product
//   random: {plant.initial.x: {uniform: [-0.5, 0.5]}, plant.initial.theta: {normal: [1.57, 0.1]}}
//   set:    [horizon=20]                  # fixed overrides
//   seed_key: noise.seed                  # where each run's seed is written (default noise.seed)
// Output: DIR/runs/<id>/ (each run), DIR/runs.csv (one row per run: id, seed, parameters, summary
// fields), DIR/aggregate.md and aggregate.json (counts per status, quantiles of e_norm_tail_max).
// runs.csv is rebuilt from the runs' own atomically written result files (their text sent back by
// the workers, read for runs finished earlier), so rerunning an interrupted sweep (even after
// kill -9) resumes it without losing or duplicating a row.
#include <boost/program_options.hpp>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <set>

#include "batch.hpp"
#include "command_line.hpp"
#include "compare.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/random.hpp"
#include "run_output.hpp"
#include "yaml_view.hpp"

namespace po = boost::program_options;

namespace ntrailer {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}


struct Dimension {
  std::string key;
  std::vector<std::string> values;  // grid values as YAML text
};
struct Draw {
  std::string key, kind;
  double a, b;
};
struct SweepSpec {
  std::filesystem::path base;
  std::string name;
  std::uint64_t seed = 0;
  long samples = 1;
  std::vector<Dimension> grid;
  std::vector<Draw> random;
  std::vector<std::string> sets;
  std::string seed_key = "noise.seed";
};

SweepSpec read_sweep(const std::string& file) {
  auto src = std::make_shared<YamlSource>();
  YAML::Node root = load_yaml(file, {}, *src);
  const YamlView v(root, "", src);
  v.expect_map({"base", "name", "seed", "samples", "grid", "random", "set", "seed_key"});
  SweepSpec s;
  const auto dir = std::filesystem::path(file).parent_path();
  s.base = (dir / v.at("base").text()).lexically_normal();
  if (!std::filesystem::exists(s.base)) v.at("base").fail("no such config: " + s.base.string());
  s.name = v.has("name") ? v.at("name").text() : std::filesystem::path(file).stem().string();
  if (auto x = v.maybe("seed")) {
    const long seed = x->integer();
    if (seed < 0) x->fail("must be >= 0");
    s.seed = static_cast<std::uint64_t>(seed);
  }
  if (auto x = v.maybe("samples")) {
    s.samples = x->integer();
    if (s.samples < 1) x->fail("must be >= 1");
  }
  if (auto g = v.maybe("grid")) {
    if (!g->node().IsMap()) g->fail("expected a map KEY.PATH: [values]");
    for (auto it = g->node().begin(); it != g->node().end(); ++it) {
      const std::string key = it->first.Scalar();
      const YamlView list = *g->maybe(key.c_str());
      Dimension d{key, {}};
      for (std::size_t i = 0; i < list.size(); ++i) {
        YAML::Emitter e;
        e << YAML::Flow << list.item(i).node();
        d.values.push_back(e.c_str());
      }
      if (d.values.empty()) list.fail("a grid dimension needs at least one value");
      s.grid.push_back(d);
    }
  }
  if (auto r = v.maybe("random")) {
    if (!r->node().IsMap()) r->fail("expected a map KEY.PATH: {uniform: [lo, hi]} or {normal: [mean, sd]}");
    for (auto it = r->node().begin(); it != r->node().end(); ++it) {
      const std::string key = it->first.Scalar();
      const YamlView spec = *r->maybe(key.c_str());
      spec.expect_map({"uniform", "normal"});
      if (spec.node().size() != 1) spec.fail("give exactly one of uniform, normal");
      const bool uni = spec.has("uniform");
      const YamlView ab = spec.at(uni ? "uniform" : "normal");
      const auto p = ab.reals(2);
      if (uni && !(p[0] < p[1])) ab.fail("uniform: [lo, hi] needs lo < hi");
      if (!uni && !(p[1] >= 0)) ab.fail("normal: [mean, sd] needs sd >= 0");
      s.random.push_back({key, uni ? "uniform" : "normal", p[0], p[1]});
    }
  }
  if (auto x = v.maybe("set")) s.sets = x->texts();
  if (auto x = v.maybe("seed_key")) s.seed_key = x->text();
  return s;
}

struct PlannedRun {
  std::uint64_t seed;
  std::vector<std::string> values;  // one per parameter column
};
/// The runs of a sweep: what each runs, and its row's seed and parameters (same order).
struct Plan {
  std::vector<BatchRun> batch;
  std::vector<PlannedRun> rows;
};

std::vector<std::string> parameter_columns(const SweepSpec& s) {
  std::vector<std::string> c;
  for (const auto& d : s.grid) c.push_back(d.key);
  for (const auto& r : s.random) c.push_back(r.key);
  return c;
}

Plan plan(const SweepSpec& s, const std::filesystem::path& out) {
  std::size_t grid_size = 1;
  for (const auto& d : s.grid) grid_size *= d.values.size();
  const std::size_t total = grid_size * static_cast<std::size_t>(s.samples);
  const int width = std::max<int>(5, static_cast<int>(std::to_string(total).size()));
  const std::filesystem::path runs_dir = out / "runs";
  Plan p;
  p.batch.reserve(total);
  p.rows.reserve(total);
  for (std::size_t k = 0; k < total; ++k) {
    PlannedRun& r = p.rows.emplace_back();
    BatchRun& b = p.batch.emplace_back();
    r.seed = splitmix64(s.seed ^ splitmix64(k)) >> 1;  // fits a YAML integer
    std::mt19937_64 g(r.seed);
    std::string id = std::to_string(k);
    b.id = std::string(width - id.size(), '0') + id;
    b.config = s.base;
    b.out = runs_dir / b.id;
    b.sets.reserve(s.sets.size() + s.grid.size() + s.random.size() + 1);
    b.sets = s.sets;
    std::size_t g_index = k / s.samples;
    r.values.reserve(s.grid.size() + s.random.size());
    r.values.resize(s.grid.size());
    for (std::size_t i = s.grid.size(); i-- > 0;) {  // last dimension fastest
      r.values[i] = s.grid[i].values[g_index % s.grid[i].values.size()];
      g_index /= s.grid[i].values.size();
    }
    for (std::size_t i = 0; i < s.grid.size(); ++i) b.sets.push_back(s.grid[i].key + "=" + r.values[i]);
    for (const auto& d : s.random) {
      double x;
      x = d.kind == "uniform" ? d.a + (d.b - d.a) * uniform01(g) : d.a + d.b * standard_normal(g);
      r.values.push_back(shortest(x));
      b.sets.push_back(d.key + "=" + r.values.back());
    }
    b.sets.push_back(s.seed_key + "=" + std::to_string(r.seed));
  }
  return p;
}

const char* kSummaryColumns[] = {"status", "t_end", "e_norm_final", "e_norm_tail_max", "e_beta_norm_final",
                                 "max_abs_beta", "settle_time_1e-2", "e_norm_integral", "max_abs_omega0",
                                 "max_abs_v0", "steps", "wall_s"};

/// Appends ",FIELD" to a CSV line (quoted when needed).
void append_field(std::string& csv, std::string_view v) {
  csv += ',';
  if (v.find_first_of(",\"\n") == v.npos) {
    csv += v;
    return;
  }
  csv += '"';
  for (char c : v) {
    if (c == '"') csv += '"';  // doubled
    csv += c;
  }
  csv += '"';
}

/// A result's fields as views into its text.
using FieldViews = std::vector<std::pair<std::string_view, std::string_view>>;

/// The runs.csv text of a result field: JSON strings unquoted, null and absent fields empty.
std::string cell(const FieldViews& f, std::string_view key) {
  // The last one counts, as in read_result.
  const auto it = std::find_if(f.rbegin(), f.rend(), [&](const auto& kv) { return kv.first == key; });
  return it == f.rend() || it->second == "null" ? std::string() : json_text(it->second);
}

/// A run's status and e_norm_tail_max, as runs.csv holds them.
struct Outcome {
  std::string status, e_norm_tail_max;
};

/// Rows from the texts of the runs' result files (unfinished runs have none); `outcomes` gets
/// each row's outcome.
std::string rows_csv(const std::vector<std::string>& params, const Plan& runs, const std::vector<std::string>& results,
                     std::vector<Outcome>& outcomes) {
  std::string csv = "id,seed";
  for (const auto& p : params) append_field(csv, p);
  for (const char* c : kSummaryColumns) (csv += ',') += c;
  csv += "\n";
  FieldViews f;
  for (std::size_t i = 0; i < runs.rows.size(); ++i) {
    f.clear();
    for_each_field(results[i], [&](std::string_view key, std::string_view value) { f.emplace_back(key, value); });
    if (f.empty()) continue;
    const PlannedRun& r = runs.rows[i];
    ((csv += runs.batch[i].id) += ',') += std::to_string(r.seed);
    for (const auto& v : r.values) append_field(csv, v);
    for (const char* c : kSummaryColumns) append_field(csv, cell(f, c));
    csv += "\n";
    outcomes.push_back({cell(f, "status"), cell(f, "e_norm_tail_max")});
  }
  return csv;
}

/// Parses the runs.csv this file writes (quoted fields allowed).
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1);
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().push_back(field), field.clear();
    } else if (c == '\n') {
      rows.back().push_back(field), field.clear();
      rows.emplace_back();
    } else {
      field += c;
    }
  }
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

/// The outcomes of the rows of a runs.csv text.
std::vector<Outcome> outcomes(const std::string& csv) {
  const auto rows = parse_csv(csv);
  if (rows.empty()) return {};
  const auto& h = rows[0];
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  const std::size_t cs = col("status"), ce = col("e_norm_tail_max");
  std::vector<Outcome> o;
  for (std::size_t i = 1; i < rows.size(); ++i) o.push_back({rows[i][cs], rows[i][ce]});
  return o;
}

/// Writes aggregate.md and aggregate.json (counts per status, quantiles of e_norm_tail_max over
/// the ok runs); returns the markdown.
std::string write_aggregate(const std::filesystem::path& out, const std::vector<Outcome>& runs) {
  std::map<std::string, std::size_t> counts;
  std::vector<double> e;
  for (const Outcome& r : runs) {
    ++counts[status_class(r.status)];
    if (r.status == "ok" && !r.e_norm_tail_max.empty()) e.push_back(std::stod(r.e_norm_tail_max));
  }
  std::sort(e.begin(), e.end());
  std::ostringstream md, js;
  md << "| status | runs |\n|---|---|\n";
  js << "{\n  \"runs\": " << runs.size() << ",\n  \"status\": {";
  bool first = true;
  for (const auto& [k, n] : counts) {
    md << "| " << k << " | " << n << " |\n";
    js << (first ? "" : ", ") << "\"" << k << "\": " << n;
    first = false;
  }
  js << "},\n  \"e_norm_tail_max_quantiles\": {";
  md << "\ne_norm_tail_max over the ok runs (" << e.size() << "):\n\n| quantile | value |\n|---|---|\n";
  const double qs[] = {0.0, 0.05, 0.25, 0.5, 0.75, 0.95, 1.0};
  for (std::size_t i = 0; i < std::size(qs); ++i) {
    const double v = quantile(e, qs[i]);
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    md << "| " << qs[i] << " | " << (e.empty() ? "-" : b) << " |\n";
    js << (i ? ", " : "") << "\"" << qs[i] << "\": " << (e.empty() ? "null" : shortest(v));
  }
  js << "}\n}\n";
  write_atomically(out / "aggregate.md", md.str());
  write_atomically(out / "aggregate.json", js.str());
  return md.str();
}

}  // namespace

int cmd_sweep(const std::vector<std::string>& args) {
  std::string file, out, shard;
  std::vector<std::string> plugin_paths;
  int jobs = 0;
  bool help = false, quiet = false;
  po::options_description d("options");
  d.add_options()("help,h", po::bool_switch(&help), "show this help")(
      "out,o", po::value(&out), "output folder (default results/<sweep name>)")(
      "jobs,j", po::value(&jobs), "parallel runs (default: all cores)")(
      "shard", po::value(&shard), "I/N: run only the I-th (0-based) of N disjoint parts (job arrays)")(
      "plugin-path,p", po::value(&plugin_paths)->composing(), "plugin folder (repeatable)")(
      "quiet,q", po::bool_switch(&quiet), "no progress output");
  parse_with_positional(args, d, "sweep", file);
  if (help) {
    std::cout << "usage: ntrailer sweep SWEEP.yaml [options]\n\n" << d;
    return 0;
  }
  if (file.empty()) throw InputError("ntrailer sweep: missing SWEEP.yaml (see --help)");
  const SweepSpec spec = read_sweep(file);
  if (out.empty()) out = (std::filesystem::path("results") / spec.name).string();
  std::size_t shard_i = 0, shard_n = 1;
  if (!shard.empty()) {
    const auto slash = shard.find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument("no /");
      shard_i = std::stoul(shard.substr(0, slash));
      shard_n = std::stoul(shard.substr(slash + 1));
    } catch (const std::exception&) {
      throw InputError("--shard " + shard + ": expected I/N with 0 <= I < N");
    }
    if (shard_n == 0 || shard_i >= shard_n) throw InputError("--shard " + shard + ": expected I/N with 0 <= I < N");
  }
  Plan runs = plan(spec, out);
  const std::size_t total = runs.rows.size();
  if (shard_n > 1) {
    Plan mine;
    for (std::size_t k = shard_i; k < total; k += shard_n) {
      mine.batch.push_back(std::move(runs.batch[k]));
      mine.rows.push_back(std::move(runs.rows[k]));
    }
    runs = std::move(mine);
  }
  std::filesystem::create_directories(out);
  BatchOptions o;
  o.jobs = jobs;
  o.plugin_paths = plugin_paths;
  o.progress = !quiet;
  o.label = spec.name + (shard_n > 1 ? " shard " + shard : "");
  std::vector<std::string> results;
  const std::size_t ran = run_batch(runs.batch, o, &results);
  std::vector<Outcome> finished;
  const std::string csv = rows_csv(parameter_columns(spec), runs, results, finished);
  write_atomically(std::filesystem::path(out) / "runs.csv", csv);
  std::cout << write_aggregate(out, finished);
  std::cerr << runs.rows.size() << " runs (" << ran << " run now) of " << total << "; rows in " << out << "/runs.csv\n";
  return 0;
}

int cmd_merge(const std::vector<std::string>& args) {
  if (args.size() < 2 || args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: ntrailer merge OUT SHARD_DIR...\n\nCombines the runs.csv of sweep shards into OUT/runs.csv "
                 "(sorted by id, duplicates refused) and recomputes OUT/aggregate.*\n";
    return args.size() < 2 && !(args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) ? 2 : 0;
  }
  const std::filesystem::path out = args[0];
  std::string header;
  std::map<std::string, std::string> rows;  // id -> line
  for (std::size_t i = 1; i < args.size(); ++i) {
    const auto f = std::filesystem::path(args[i]) / "runs.csv";
    std::ifstream in(f);
    if (!in) throw InputError(f.string() + ": cannot open (is it a sweep output folder?)");
    std::string h;
    std::getline(in, h);
    if (header.empty()) header = h;
    else if (h != header) throw InputError(f.string() + ": columns differ from " + args[1] + "/runs.csv");
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      const std::string id = line.substr(0, line.find(','));
      if (!rows.emplace(id, line).second) throw InputError(f.string() + ": run " + id + " appears in two shards");
    }
  }
  std::string csv = header + "\n";
  for (const auto& [id, line] : rows) csv += line + "\n";
  std::filesystem::create_directories(out);
  write_atomically(out / "runs.csv", csv);
  write_aggregate(out, outcomes(csv));
  std::cerr << rows.size() << " rows merged into " << (out / "runs.csv").string() << "\n";
  return 0;
}

}  // namespace ntrailer
