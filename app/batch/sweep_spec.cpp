#include "sweep_spec.hpp"

#include <algorithm>
#include <map>
#include <random>

#include "config.hpp"
#include "first_draws.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/random.hpp"
#include "ntrailer/shortest.hpp"
#include "summary_schema.hpp"
#include "yaml_view.hpp"

namespace ntrailer {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A zipped axis NAME: {zip: {KEY.PATH: [values], ...}}: every key with equally many values.
Axis read_zip(const std::string& name, const YamlView& v) {
  v.expect_map({"zip"});
  const YamlView z = v.at("zip");
  if (!z.node().IsMap() || z.node().size() == 0) z.fail("expected a map KEY.PATH: [values] of the keys varied together");
  Axis a{name, {}};
  for (const auto& [key, list] : z.entries()) {
    a.keys.push_back(grid_key(key, list));
    const GridKey& first = a.keys.front();
    if (a.keys.back().values.size() != first.values.size())
      list.fail("has " + std::to_string(a.keys.back().values.size()) + " values, " + first.key + " has " +
                std::to_string(first.values.size()) + ": zipped keys vary together and need equally many values");
  }
  return a;
}

/// Each key and column once: a key varied on two axes (or in grid and random) is refused at `at`.
void claim(std::map<std::string, std::string>& seen, const std::string& name, const std::string& where,
           const YamlView& at) {
  const auto [it, fresh] = seen.emplace(name, where);
  if (!fresh) at.fail(name + " is varied twice (also by " + it->second + ")");
}

void read_grid(const YamlView& g, SweepSpec& s, std::map<std::string, std::string>& seen) {
  if (!g.node().IsMap()) g.fail("expected a map KEY.PATH: [values] (or NAME: {zip: {KEY.PATH: [values], ...}})");
  for (const auto& [name, v] : g.entries()) {
    s.grid.push_back(v.node().IsMap() ? read_zip(name, v) : Axis{name, {grid_key(name, v)}});
    for (const GridKey& k : s.grid.back().keys) {
      claim(seen, k.key, v.path(), v);
      for (const std::string& c : k.columns)
        if (c != k.key) claim(seen, c, v.path() + " (its column)", v);
    }
  }
}

/// success: {below: X, field: NAME}: what counts as a success in the per-grid-point statistics.
PointSuccess read_success(const YamlView& v) {
  v.expect_map({"below", "field"});
  PointSuccess p;
  if (auto f = v.maybe("field")) {
    p.field = f->text();
    const auto& fs = summary_fields();
    if (std::none_of(fs.begin(), fs.end(), [&](const SummaryField& x) { return x.name == p.field && x.column && x.type == FieldType::Real; }))
      f->fail("not a real column of the results schema (docs/results.md), e.g. e_norm_tail_max, e_norm_wrapped_tail_max");
  }
  if (auto b = v.maybe("below")) p.below = b->real();
  return p;
}

void read_random(const YamlView& r, SweepSpec& s, std::map<std::string, std::string>& seen) {
  if (!r.node().IsMap()) r.fail("expected a map KEY.PATH: {uniform: [lo, hi]} or {normal: [mean, sd]}");
  for (auto it = r.node().begin(); it != r.node().end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::optional<YamlView> found = r.maybe(key.c_str());  // (a NUL in the key ends it there)
    if (!found) r.fail("a key with a NUL character: expected KEY.PATH");
    const YamlView spec = *found;
    spec.expect_map({"uniform", "normal"});
    if (spec.node().size() != 1) spec.fail("give exactly one of uniform, normal");
    const bool uni = spec.has("uniform");
    const YamlView ab = spec.at(uni ? "uniform" : "normal");
    const auto p = ab.reals(2);
    if (uni && !(p[0] < p[1])) ab.fail("uniform: [lo, hi] needs lo < hi");
    if (!uni && !(p[1] >= 0)) ab.fail("normal: [mean, sd] needs sd >= 0");
    claim(seen, key, spec.path(), spec);
    s.random.push_back({key, uni ? "uniform" : "normal", p[0], p[1]});
  }
}

/// samples × ∏ grid sizes, refused (at `where`) when it overflows or exceeds kMaxSweepRuns.
std::size_t run_count(const SweepSpec& s, const YamlView& where) {
  std::size_t n = static_cast<std::size_t>(s.samples);
  for (const Axis& a : s.grid)
    if (__builtin_mul_overflow(n, a.size(), &n)) n = kMaxSweepRuns + 1;
  if (n > kMaxSweepRuns)
    where.fail("the sweep has more than " + std::to_string(kMaxSweepRuns) +
               " runs (samples x grid sizes); split it into several sweep files");
  return n;
}

}  // namespace

SweepSpec read_sweep(const std::string& file) {
  auto src = std::make_shared<YamlSource>();
  YAML::Node root = load_yaml(file, {}, *src);
  const YamlView v(root, "", src);
  v.expect_map({"base", "name", "seed", "samples", "grid", "random", "set", "seed_key", "success"});
  SweepSpec s;
  const auto dir = std::filesystem::path(file).parent_path();
  s.base = (dir / v.at("base").text()).lexically_normal();
  std::error_code ec;  // a name too long or a folder without permission is an input error, not a crash
  if (!std::filesystem::is_regular_file(s.base, ec))
    v.at("base").fail("no such config: " + s.base.string() + (ec ? " (" + ec.message() + ")" : ""));
  s.name = v.has("name") ? v.at("name").text() : std::filesystem::path(file).stem().string();
  if (const std::string why = validate_run_name(s.name); !why.empty()) {  // results/<name>: never outside
    if (v.has("name")) v.at("name").fail(why);
    throw InputError(file + ": name: the default name, the file's stem, " + why + "; give a name: key");
  }
  if (auto x = v.maybe("seed")) {
    const long seed = x->integer();
    if (seed < 0) x->fail("must be >= 0");
    s.seed = static_cast<std::uint64_t>(seed);
  }
  if (auto x = v.maybe("samples")) {
    s.samples = x->integer();
    if (s.samples < 1) x->fail("must be >= 1");
  }
  std::map<std::string, std::string> seen{{"id", "the run id"}, {"seed", "the run's seed"}};  // every column once
  if (auto g = v.maybe("grid")) read_grid(*g, s, seen);
  if (auto r = v.maybe("random")) read_random(*r, s, seen);
  if (auto x = v.maybe("success")) s.success = read_success(*x);
  if (auto x = v.maybe("set")) s.sets = x->texts();
  if (auto x = v.maybe("seed_key")) s.seed_key = x->text();
  s.runs = run_count(s, v.maybe("samples") ? *v.maybe("samples") : v);
  return s;
}

std::vector<Column> sweep_columns(const SweepSpec& s) {
  std::vector<Column> c{{"seed", "INTEGER"}};
  for (const std::string& g : grid_columns(s)) c.push_back({g, ""});
  for (const auto& r : s.random) c.push_back({r.key, ""});
  return c;
}

std::vector<std::string> grid_columns(const SweepSpec& s) {
  std::vector<std::string> c;
  for (const Axis& a : s.grid)
    for (const GridKey& k : a.keys) c.insert(c.end(), k.columns.begin(), k.columns.end());
  return c;
}

std::vector<BatchRun> plan(const SweepSpec& s, const std::filesystem::path& out, std::size_t shard_i,
                           std::size_t shard_n, bool folders) {
  const std::size_t total = s.runs;
  const int width = std::max<int>(5, static_cast<int>(std::to_string(total).size()));
  std::vector<BatchRun> p;
  p.reserve(total / shard_n + 1);
  const SharedPath base(s.base);  // one path for every run, not a copy each
  const std::filesystem::path runs_dir = out / "runs";  // (a path is parsed again at each /)
  std::size_t grid_keys = 0, grid_cells = 0;  // a run's overrides and columns, reserved at once (no regrowth)
  for (const Axis& a : s.grid)
    for (const GridKey& key : a.keys) {
      ++grid_keys;
      grid_cells += key.columns.size();
    }
  for (std::size_t k = shard_i; k < total; k += shard_n) {
    BatchRun& b = p.emplace_back();
    const std::uint64_t seed = splitmix64(s.seed ^ splitmix64(k)) >> 1;  // fits a YAML integer
    FirstDraws g(seed);  // std::mt19937_64's numbers
    const std::string id = std::to_string(k);
    b.id = std::string(width - id.size(), '0') + id;
    b.config = base;
    if (folders) b.out = runs_dir / b.id;
    b.sets.reserve(s.sets.size() + grid_keys + s.random.size() + 1);
    b.sets = s.sets;
    b.columns.reserve(1 + grid_cells + s.random.size());
    b.columns.push_back(static_cast<long long>(seed));
    std::size_t g_index = k / static_cast<std::size_t>(s.samples);
    std::vector<std::size_t> at(s.grid.size());
    for (std::size_t i = s.grid.size(); i-- > 0;) {  // last axis fastest
      at[i] = g_index % s.grid[i].size();
      g_index /= s.grid[i].size();
    }
    for (std::size_t i = 0; i < s.grid.size(); ++i)
      for (const GridKey& key : s.grid[i].keys) {
        b.sets.push_back(key.key + "=" + key.values[at[i]]);
        b.columns.insert(b.columns.end(), key.cells[at[i]].begin(), key.cells[at[i]].end());
      }
    for (const auto& d : s.random) {
      const std::string v = shortest(d.kind == "uniform" ? d.a + (d.b - d.a) * uniform01(g) : d.a + d.b * standard_normal(g));
      b.sets.push_back(d.key + "=" + v);
      b.columns.push_back(cell_from_text(v, ""));
    }
    b.sets.push_back(s.seed_key + "=" + std::to_string(seed));
  }
  return p;
}

}  // namespace ntrailer
