// A run's result as the worker sends it to the batch process (message C, worker.hpp): the cells of
// the summary schema's columns (summary_fields() with `column`, in that order) in a fixed binary
// layout instead of summary.json's text, so neither side writes or parses JSON per run. Each cell
// is one tag byte (0 NULL, 1 integer, 2 real, 3 text) followed by 8 bytes (the integer, or the
// real's IEEE-754 bits) or by a 4-byte length and the text. Both sides are the same binary (a
// forked worker), so the host's byte order is the layout's.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "results_db.hpp"

namespace ntrailer {

/// The schema's column cells of a summary (or failure) object: the same cells the batch process
/// gets from the object's JSON text parsed again (cell_from_json of field_value): a real that
/// is not finite is NULL (JSON has no NaN), anything but a number or NULL goes through its text.
std::vector<Cell> result_cells(const nlohmann::ordered_json& summary);

/// The layout above, and back; decode_cells throws std::runtime_error on bytes not in it.
std::string encode_cells(const std::vector<Cell>& cells);
std::vector<Cell> decode_cells(std::string_view bytes);
/// The same, appended to `cells` (a row's own columns before them).
void decode_cells(std::string_view bytes, std::vector<Cell>& cells);

/// A result's message C: its cells as the table stores them (stored_cell by the schema's column
/// types) in the layout above, after their length (4 bytes), then their runs.csv text (write_cell,
/// each cell after a ','; none when a cell is one stored_cell does not reproduce): the worker
/// formats its row, and the batch process neither converts nor formats it.
std::string encode_result(std::vector<Cell> cells);
/// The cells of a message C appended to `cells`; returns their runs.csv text (a view into `bytes`,
/// empty when there is none).
std::string_view decode_result(std::string_view bytes, std::vector<Cell>& cells);

}  // namespace ntrailer
