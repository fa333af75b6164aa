// Per-grid-point statistics of a sweep with several runs per grid point (samples > 1: random
// initial conditions, noise seeds): per point the number of runs, of `ok` runs and of successes,
// the success rate, and the quantiles p05, p50, p95 of the main metrics (the schema's fields marked
// `quantiles`, and the success field) over the point's ok runs. A success is a run that terminated
// `ok` with the success field (default e_norm_tail_max) below the threshold the sweep declares
// (`success: {below: 1e-3}`); without a threshold every ok run is one.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "results_db.hpp"

namespace ntrailer {

struct PointSuccess {
  std::string field = "e_norm_tail_max";  // a real column of the results schema
  std::optional<double> below;            // none: every ok run is a success
};

struct PointStats {
  std::vector<std::string> columns;  // the columns that identify a grid point
  PointSuccess success;
};

/// The statistics of the rows of `db`, one per grid point in the order of the rows, as the object
/// {columns, success: {field, below}, points: [{COLUMN: value…, runs, ok, success, success_rate,
/// FIELD: {p05, p50, p95}…}]} (aggregate.json's per_point).
nlohmann::ordered_json point_statistics(const PointStats& p, ResultsDb& db);

/// Writes OUT/points.csv (one row per point: its columns, runs, ok, success, success_rate and
/// FIELD_p05, FIELD_p50, FIELD_p95 per metric) from point_statistics' object; returns its Markdown.
std::string write_points(const std::filesystem::path& out, const nlohmann::ordered_json& stats);

/// The settings of point_statistics' object read back (merge recomputes a sweep's statistics).
PointStats point_stats_from_json(const nlohmann::json& stats);

}  // namespace ntrailer
