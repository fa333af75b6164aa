#include "result_cells.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "csv.hpp"
#include "summary_schema.hpp"

namespace ntrailer {

namespace {

enum Tag : char { kNull = 0, kInteger = 1, kReal = 2, kText = 3 };

template <class T>
void put(std::string& out, T v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  out.append(b, sizeof v);
}

template <class T>
T take(std::string_view& in) {
  T v;
  if (in.size() < sizeof v) throw std::runtime_error("batch: a worker's result cells are cut short");
  std::memcpy(&v, in.data(), sizeof v);
  in.remove_prefix(sizeof v);
  return v;
}

}  // namespace

std::vector<Cell> result_cells(const nlohmann::ordered_json& summary) {
  const nlohmann::json tree(summary);
  std::vector<Cell> cells;
  for (const SummaryField& f : summary_fields()) {
    if (!f.column) continue;
    const nlohmann::json v = field_value(tree, f);
    if (v.is_null() || v.is_number_integer()) cells.push_back(cell_from_json(v));
    else if (v.is_number_float()) cells.push_back(std::isfinite(v.get<double>()) ? Cell{v.get<double>()} : Cell{});
    else  // text (invalid UTF-8 replaced as in summary.json), or a structure's JSON text
      cells.push_back(cell_from_json(nlohmann::json::parse(v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))));
  }
  return cells;
}

std::string encode_cells(const std::vector<Cell>& cells) {
  std::string out;
  out.reserve(cells.size() * 9);
  for (const Cell& c : cells) {
    if (const auto* i = std::get_if<long long>(&c)) {
      out += kInteger;
      put<std::int64_t>(out, *i);
    } else if (const auto* d = std::get_if<double>(&c)) {
      out += kReal;
      put<double>(out, *d);
    } else if (const auto* t = std::get_if<std::string>(&c)) {
      out += kText;
      put<std::uint32_t>(out, static_cast<std::uint32_t>(t->size()));
      out += *t;
    } else {
      out += kNull;
    }
  }
  return out;
}

std::string encode_result(std::vector<Cell> cells) {
  static const std::vector<Column> columns = schema_columns();
  bool exact = cells.size() == columns.size();
  for (std::size_t i = 0; i < cells.size() && i < columns.size(); ++i) exact = stored_cell(cells[i], columns[i].type) && exact;
  const std::string bytes = encode_cells(cells);
  std::string out;
  put<std::uint32_t>(out, static_cast<std::uint32_t>(bytes.size()));
  out += bytes;
  if (!exact) return out;
  CsvWriter csv;
  csv.empty();  // the row's fields before these (the batch process's)
  for (const Cell& c : cells) write_cell(csv, c);
  return out += csv.str();
}

std::string_view decode_result(std::string_view in, std::vector<Cell>& cells) {
  const auto n = take<std::uint32_t>(in);
  if (in.size() < n) throw std::runtime_error("batch: a worker's result cells are cut short");
  decode_cells(in.substr(0, n), cells);
  return in.substr(n);
}

std::vector<Cell> decode_cells(std::string_view in) {
  std::vector<Cell> cells;
  decode_cells(in, cells);
  return cells;
}

void decode_cells(std::string_view in, std::vector<Cell>& cells) {
  while (!in.empty()) {
    const char tag = take<char>(in);
    if (tag == kNull) cells.emplace_back();
    else if (tag == kInteger) cells.emplace_back(static_cast<long long>(take<std::int64_t>(in)));
    else if (tag == kReal) cells.emplace_back(take<double>(in));
    else if (tag == kText) {
      const std::uint32_t n = take<std::uint32_t>(in);
      if (in.size() < n) throw std::runtime_error("batch: a worker's result cells are cut short");
      cells.emplace_back(std::string(in.substr(0, n)));
      in.remove_prefix(n);
    } else {
      throw std::runtime_error("batch: a worker's result cells have an unknown tag");
    }
  }
}

}  // namespace ntrailer
