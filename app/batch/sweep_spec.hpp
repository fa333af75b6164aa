// A sweep file (docs/configuration.md §10): a base config, grid axes (single or zipped keys) and
// random dimensions, fixed overrides, the success rule of the per-grid-point statistics; and the
// plan of its runs (ids, seeds, overrides, the parameter columns of each row).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "batch.hpp"
#include "grid_values.hpp"
#include "point_stats.hpp"

namespace ntrailer {

/// One axis of the grid: one key, or several keys zipped (varied together: value i of every key
/// at grid index i), e.g. the T_F of all three modules.
struct Axis {
  std::string name;           // the key, or the zipped axis' name in the sweep file
  std::vector<GridKey> keys;  // one unless zipped; all with equally many values
  std::size_t size() const { return keys.front().values.size(); }
};
struct Draw {
  std::string key, kind;  // kind: uniform | normal
  double a, b;
};
struct SweepSpec {
  std::filesystem::path base;
  std::string name;
  std::uint64_t seed = 0;
  long samples = 1;
  std::vector<Axis> grid;
  std::vector<Draw> random;
  std::vector<std::string> sets;
  std::string seed_key = "noise.seed";
  PointSuccess success;  // what counts as a success in the per-grid-point statistics (point_stats.hpp)
  std::size_t runs = 1;  // samples × ∏ grid sizes, checked against kMaxSweepRuns
};

/// The largest number of runs one sweep file may plan (every run is planned in memory).
inline constexpr std::size_t kMaxSweepRuns = 10'000'000;

/// Reads and checks a sweep file. Throws InputError with `file:line:col: key.path: message`.
SweepSpec read_sweep(const std::string& file);

/// The batch's own columns: seed, then the grid keys' columns (grid_values.hpp), then one per random key.
std::vector<Column> sweep_columns(const SweepSpec& s);
/// The columns that identify a grid point (the grid keys' columns).
std::vector<std::string> grid_columns(const SweepSpec& s);

/// The runs of a sweep (folders under out/runs), with their columns' values; with `shard` = {I, N}
/// only the runs k with k mod N = I. Without `folders` (no --keep-runs) the runs' folders are left
/// empty: a path and its components are most of a planned run's heap, and the plan is serial.
std::vector<BatchRun> plan(const SweepSpec& s, const std::filesystem::path& out, std::size_t shard_i = 0,
                           std::size_t shard_n = 1, bool folders = true);

}  // namespace ntrailer
