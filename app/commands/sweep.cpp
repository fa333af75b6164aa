// ntrailer sweep SWEEP.yaml [--out DIR] [--jobs J] [--shard I/N] [--keep-runs] [--run-timeout S]
//                [--lanes 1|4|auto] [--plugin-path DIR]...
// ntrailer merge OUT SHARD_DIR...
//
// A sweep file varies config keys over a base config (app/batch/sweep_spec.hpp):
//   base: ../configs/paper/sim1.yaml      # relative to the sweep file
//   name: my-sweep                        # default: the sweep file's stem (and results/<name>)
//   seed: 1                               # master seed; run k gets seed splitmix64(seed, k)
//   samples: 1000                         # random draws per grid point (default 1)
//   grid:   {controller.gains.0: [30, 50, 70]}                # cartesian product of the axes
//           T_F: {zip: {controller.estimators.0.params.T_F: [0.02, 0.05], ...}}  # keys varied together
//   success: {below: 1e-3, field: e_norm_tail_max}  # per-grid-point success (samples > 1)
//   random: {plant.initial.x: {uniform: [-0.5, 0.5]}, plant.initial.theta: {normal: [1.57, 0.1]}}
//   set:    [horizon=20]                  # fixed overrides
//   seed_key: noise.seed                  # where each run's seed is written (default noise.seed)
// Output (docs/results.md): DIR/results.db (SQLite, table runs: id, seed, parameters, the results
// schema's fields, written as runs finish), DIR/runs.csv (its export, refreshed every few seconds),
// DIR/aggregate.md and aggregate.json (and DIR/points.csv with samples > 1); DIR/runs/<id>/ only
// with --keep-runs.
#include <boost/program_options.hpp>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "aggregate.hpp"
#include "atomic_file.hpp"
#include "batch_command.hpp"
#include "command_line.hpp"
#include "compare.hpp"
#include "csv.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/lane_scalar.hpp"
#include "ntrailer/plant_lanes.hpp"
#include "sweep_spec.hpp"
#include "timeline.hpp"

namespace po = boost::program_options;

namespace ntrailer {
namespace {

/// "I/N" with 0 <= I < N.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& shard) {
  if (shard.empty()) return {0, 1};
  const auto slash = shard.find('/');
  std::size_t i = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no /");
    i = std::stoul(shard.substr(0, slash));
    n = std::stoul(shard.substr(slash + 1));
  } catch (const std::exception&) {
    n = 0;
  }
  if (n == 0 || i >= n) throw InputError("--shard " + shard + ": expected I/N with 0 <= I < N");
  return {i, n};
}

/// --lanes: 1, 4 (AVX2), auto (4 with AVX2, else 1); 8 would need AVX-512 and 8-wide lane kernels.
int parse_lanes(const std::string& lanes) {
  const bool avx2 = lanes::available();
  if (lanes == "1") return 1;
  if (lanes == "auto") {
    if (!avx2) std::cerr << "sweep: --lanes auto: this CPU (or build) has no AVX2; the runs run one by one\n";
    return avx2 ? kLaneWidth : 1;
  }
  if (lanes == "4") {
    if (!avx2) throw InputError("--lanes 4: needs AVX2, which this CPU (or build) lacks; use --lanes auto or 1");
    return kLaneWidth;
  }
  if (lanes == "8")
    throw InputError(__builtin_cpu_supports("avx512f")
                         ? "--lanes 8: the 8-lane (AVX-512) kernels are not built; use --lanes 4"
                         : "--lanes 8: needs AVX-512, which this CPU lacks; use --lanes 4 or auto");
  throw InputError("--lanes " + lanes + ": expected 1, 4, 8 or auto");
}

}  // namespace

int cmd_sweep(const std::vector<std::string>& args) {
  timeline_mark("sweep");
  std::string file, out, shard, lanes = "1";
  BatchOptions o;
  bool help = false, quiet = false;
  po::options_description d("options");
  d.add_options()("help,h", po::bool_switch(&help), "show this help")(
      "out,o", po::value(&out), "output folder (default results/<sweep name>)")(
      "shard", po::value(&shard), "I/N: run only the I-th (0-based) of N disjoint parts (job arrays)")(
      "keep-runs", po::bool_switch(&o.keep_runs), "keep each run's folder runs/<id>/ (config, time series, summary)")(
      "quiet,q", po::bool_switch(&quiet), "no progress output")(
      "lanes", po::value(&lanes), "1, 4 or auto: runs of one shape (differing in plant.initial and the seed) "
      "simulated 4 at a time in SIMD lanes (AVX2; auto: 4 when the CPU has it)");
  add_batch_options(d, o);
  parse_with_positional(args, d, "sweep", file);
  if (help) {
    std::cout << "usage: ntrailer sweep SWEEP.yaml [options]\n\nExit status: 0 when every run was simulated "
                 "(whatever its termination), 3 when some run was not (invalid input, crash), 2 for invalid input "
                 "of the sweep itself, 1 for an internal error.\n\n" << d;
    return 0;
  }
  if (file.empty()) throw InputError("ntrailer sweep: missing SWEEP.yaml (see --help)");
  const SweepSpec spec = read_sweep(file);
  o.lanes = parse_lanes(lanes);
  o.lane_keys = {"plant.initial", spec.seed_key};
  if (o.lanes > 1 && o.keep_runs) {
    std::cerr << "sweep: --lanes: --keep-runs writes each run's time series, which runs in lanes do not; the runs run "
                 "one by one\n";
    o.lanes = 1;
  }
  const std::filesystem::path dir = out.empty() ? std::filesystem::path("results") / spec.name : std::filesystem::path(out);
  const auto [shard_i, shard_n] = parse_shard(shard);
  FolderLock lock(dir);
  const std::vector<BatchRun> runs = plan(spec, dir, shard_i, shard_n, o.keep_runs);
  timeline_mark("planned");
  ResultsDb db(dir / "results.db", batch_columns(sweep_columns(spec)));
  finish_batch_options(o, dir);
  o.progress = !quiet;
  o.label = spec.name + (shard_n > 1 ? " shard " + shard : "");
  o.csv = dir / "runs.csv";
  const BatchCount n = run_batch(runs, o, db);  // its last act: runs.csv exported (o.csv)
  const PointStats points{grid_columns(spec), spec.success};  // with several runs per grid point
  std::cout << write_aggregate(dir, db, spec.samples > 1 ? &points : nullptr);
  timeline_mark("aggregated");
  const int code = batch_exit(n, db, std::to_string(runs.size()) + " of " + std::to_string(spec.runs) +
                                         " in this shard; rows in " + (dir / "results.db").string() + " and runs.csv");
  timeline_cpu();
#ifndef __SANITIZE_ADDRESS__  // (under ASan the normal exit, so its leak check runs)
  // Every file is written and results.db committed (its journal gone): the process ends here
  // without freeing the plan, the rows and the connection one by one (half of the exit's time).
  db.commit();  // (a batch without rows: its table)
  std::cout.flush();
  std::fflush(nullptr);
  std::_Exit(code);
#endif
  return code;
}

namespace {

/// The columns of a runs.csv header (after id): the schema's types, seed an integer, the rest any.
std::vector<Column> csv_columns(const std::vector<std::string>& header) {
  const std::vector<Column> schema = schema_columns();
  std::vector<Column> c;
  for (std::size_t i = 1; i < header.size(); ++i) {
    const auto it = std::find_if(schema.begin(), schema.end(), [&](const Column& s) { return s.name == header[i]; });
    c.push_back({header[i], it != schema.end() ? it->type : header[i] == "seed" ? "INTEGER" : ""});
  }
  return c;
}

/// Reads SHARD/runs.csv: its header (checked against `header` once known) and its rows (each as
/// long as the header).
std::vector<std::vector<std::string>> read_shard(const std::filesystem::path& shard, std::vector<std::string>& header) {
  const auto f = shard / "runs.csv";
  std::ifstream in(f, std::ios::binary);
  if (!in) throw InputError(f.string() + ": cannot open (is it a sweep output folder?)");
  std::stringstream text;
  text << in.rdbuf();
  auto rows = read_csv(text.str(), f.string());
  if (rows.empty() || rows[0].empty() || rows[0][0] != "id" ||
      std::find(rows[0].begin(), rows[0].end(), "termination") == rows[0].end())
    throw InputError(f.string() + ": not a runs.csv of a sweep (its header needs id and termination)");
  if (header.empty()) header = rows[0];
  else if (rows[0] != header) throw InputError(f.string() + ": its columns differ from the first shard's");
  for (std::size_t r = 1; r < rows.size(); ++r)
    if (rows[r].size() != header.size())
      throw InputError(f.string() + ": row " + std::to_string(r) + " has " + std::to_string(rows[r].size()) +
                       " fields, the header " + std::to_string(header.size()));
  rows.erase(rows.begin());
  return rows;
}

/// The per-grid-point settings of a shard's aggregate.json, when it has statistics per point.
std::optional<PointStats> shard_point_stats(const std::filesystem::path& shard) {
  std::ifstream in(shard / "aggregate.json");
  if (!in) return std::nullopt;
  const nlohmann::json a = nlohmann::json::parse(in, nullptr, false);
  if (a.is_discarded() || !a.contains("per_point")) return std::nullopt;
  try {
    return point_stats_from_json(a["per_point"]);
  } catch (const nlohmann::json::exception& e) {
    throw InputError((shard / "aggregate.json").string() + ": per_point: " + e.what());
  }
}

/// OUT must not be (or hold) one of the shards.
void check_merge_target(const std::filesystem::path& out, const std::vector<std::string>& shards) {
  for (const auto& s : shards) {
    const auto a = std::filesystem::weakly_canonical(out), b = std::filesystem::weakly_canonical(s);
    if (a == b) throw InputError("ntrailer merge: OUT " + out.string() + " is one of its shards; choose a new folder");
  }
}

}  // namespace

int cmd_merge(const std::vector<std::string>& args) {
  if (args.size() < 2 || args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: ntrailer merge OUT SHARD_DIR...\n\nCombines the runs.csv of sweep shards into OUT/results.db "
                 "and OUT/runs.csv (sorted by id; duplicate ids, rows with missing fields and an OUT that is a shard "
                 "refused) and recomputes OUT/aggregate.*\n";
    return args.size() < 2 && !(args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) ? 2 : 0;
  }
  const std::filesystem::path out = args[0];
  const std::vector<std::string> shards(args.begin() + 1, args.end());
  check_merge_target(out, shards);
  FolderLock lock(out);
  std::vector<std::string> header;
  std::vector<std::vector<std::vector<std::string>>> parts;
  for (const auto& s : shards) parts.push_back(read_shard(s, header));
  const auto partial = out / ("results.db.partial-" + std::to_string(::getpid()));
  std::filesystem::remove(partial);
  std::size_t rows = 0;
  try {
    ResultsDb db(partial, csv_columns(header));
    for (std::size_t s = 0; s < parts.size(); ++s)
      for (const auto& row : parts[s]) {
        std::vector<Cell> values;
        for (std::size_t i = 1; i < row.size(); ++i) values.push_back(cell_from_text(row[i], db.columns()[i - 1].type));
        if (!db.insert_new(row[0], values))
          throw InputError(shards[s] + "/runs.csv: run " + row[0] + " appears in two shards");
        ++rows;
      }
    db.commit();
    db.export_csv(out / "runs.csv");
    const auto points = shard_point_stats(shards[0]);
    write_aggregate(out, db, points ? &*points : nullptr);
  } catch (...) {
    std::filesystem::remove(partial);  // nothing that looks like a merged result
    throw;
  }
  std::filesystem::rename(partial, out / "results.db");
  std::cerr << rows << " rows merged into " << (out / "results.db").string() << " and runs.csv\n";
  return 0;
}

}  // namespace ntrailer
