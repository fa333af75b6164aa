// aggregate.md and aggregate.json of a batch: the number of runs per termination and, for each
// schema field marked `quantiles`, its quantiles 0, 5, 25, 50, 75, 95, 100 % over the ok runs;
// for a sweep with several runs per grid point also the per-point statistics (point_stats.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "point_stats.hpp"
#include "results_db.hpp"

namespace ntrailer {

/// q-quantile (0..1) of sorted values, linear interpolation.
double quantile(const std::vector<double>& sorted, double q);

/// The index of column `name` in the database's columns (its values' index in a row).
std::size_t column_index(const ResultsDb& db, const std::string& name);

/// Writes OUT/aggregate.md and OUT/aggregate.json from the database's rows; returns the markdown.
/// With `points`: also the per-grid-point statistics (aggregate.json's per_point, OUT/points.csv).
std::string write_aggregate(const std::filesystem::path& out, ResultsDb& db, const PointStats* points = nullptr);

/// The number of rows whose termination says the run was not simulated (invalid_input, crashed, error).
std::size_t not_simulated(ResultsDb& db);

}  // namespace ntrailer
