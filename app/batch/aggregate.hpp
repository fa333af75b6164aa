// aggregate.md and aggregate.json of a batch: the number of runs per termination and, for each
// schema field marked `quantiles`, its quantiles 0, 5, 25, 50, 75, 95, 100 % over the ok runs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "results_db.hpp"

namespace ntrailer {

/// q-quantile (0..1) of sorted values, linear interpolation.
double quantile(const std::vector<double>& sorted, double q);

/// Writes OUT/aggregate.md and OUT/aggregate.json from the database's rows; returns the markdown.
std::string write_aggregate(const std::filesystem::path& out, ResultsDb& db);

/// The number of rows whose termination says the run was not simulated (invalid_input, crashed, error).
std::size_t not_simulated(ResultsDb& db);

}  // namespace ntrailer
