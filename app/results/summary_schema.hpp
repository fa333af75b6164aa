// The results schema: one declared table of the fields of a run's summary. It drives summary.json
// (written and read with nlohmann-json), the columns of the batch database (results.db) and of its
// runs.csv export, compare's table.md/table.csv, sweep's aggregate.* and docs/results.md
// (`ntrailer_results_schema --markdown` prints the field reference; a test compares the doc).
// A new summary field is one row of summary_fields() in summary_schema.cpp: nothing else changes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ntrailer/simulator.hpp"

namespace ntrailer {

enum class FieldType { Text, Real, Integer, RealList, TextList };

/// The spelling of a type in the docs and in SQL (TEXT, REAL, INTEGER; a list is not a column).
const char* to_string(FieldType t);
const char* sql_type(FieldType t);

struct SummaryField {
  const char* name;     // key in summary.json; "detail.time" is the field time of the object detail
  FieldType type;
  const char* unit;     // "s", "rad", "" (none; ‖ē‖ mixes rad and m)
  const char* doc;      // one line for the docs
  bool column;          // a column of results.db / runs.csv (false: summary.json only)
  const char* table;    // printf format in compare's table.md/table.csv; nullptr: not in the table
  bool quantiles;       // aggregate.* gives its quantiles over the ok runs
  nlohmann::json (*value)(const RunSummary&, const std::string& name);  // null when absent
};

/// Every field, in the order of summary.json and of the columns.
const std::vector<SummaryField>& summary_fields();

/// How a batch run ended: a Termination's spelling, or one of these when it never simulated.
inline constexpr const char* kInvalidInput = "invalid_input";  // the config or an override was refused
inline constexpr const char* kCrashed = "crashed";             // the run's process died (signal, exit)
inline constexpr const char* kError = "error";                 // an internal error (e.g. a write failed)
/// Whether a termination value means the run was simulated (ok … time_limit).
bool simulated(const std::string& termination);

/// summary.json's object (fields in schema order; absent optional values are null).
nlohmann::ordered_json summary_object(const RunSummary& s, const std::string& name);
/// summary.json's text (indented, ending with a newline). Control characters are escaped.
std::string summary_json(const RunSummary& s, const std::string& name);

/// The value of field `f` in a parsed summary (nested names followed); null when absent.
nlohmann::json field_value(const nlohmann::json& summary, const SummaryField& f);

/// The field reference as Markdown (docs/results.md holds it between markers).
std::string results_schema_markdown();

}  // namespace ntrailer
