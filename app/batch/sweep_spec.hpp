// A sweep file (docs/configuration.md §10): a base config, grid and random dimensions, fixed
// overrides; and the plan of its runs (ids, seeds, overrides, the parameter columns of each row).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "batch.hpp"

namespace ntrailer {

struct Dimension {
  std::string key;
  std::vector<std::string> values;  // grid values as YAML text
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
  std::vector<Dimension> grid;
  std::vector<Draw> random;
  std::vector<std::string> sets;
  std::string seed_key = "noise.seed";
  std::size_t runs = 1;  // samples × ∏ grid sizes, checked against kMaxSweepRuns
};

/// The largest number of runs one sweep file may plan (every run is planned in memory).
inline constexpr std::size_t kMaxSweepRuns = 10'000'000;

/// Reads and checks a sweep file. Throws InputError with `file:line:col: key.path: message`.
SweepSpec read_sweep(const std::string& file);

/// The batch's own columns: seed, then one per grid key and random key.
std::vector<Column> sweep_columns(const SweepSpec& s);

/// The runs of a sweep (folders under out/runs), with their columns' values; with `shard` = {I, N}
/// only the runs k with k mod N = I.
std::vector<BatchRun> plan(const SweepSpec& s, const std::filesystem::path& out, std::size_t shard_i = 0,
                           std::size_t shard_n = 1);

}  // namespace ntrailer
