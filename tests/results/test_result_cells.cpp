// A run's result as the worker sends it (result_cells.hpp): the same cells as summary.json's text
// parsed again by the batch process, and the binary layout read back bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "batch.hpp"
#include "csv.hpp"
#include "result_cells.hpp"
#include "summary_schema.hpp"

using namespace ntrailer;

namespace {

/// The same kind and the same bits (a NaN equals itself).
bool same(const Cell& a, const Cell& b) {
  if (a.index() != b.index()) return false;
  if (const auto* d = std::get_if<double>(&a)) return std::memcmp(d, &std::get<double>(b), sizeof *d) == 0;
  return a == b;
}

/// How the batch process made the cells from the JSON text before (message R).
std::vector<Cell> via_text(const nlohmann::ordered_json& summary) {
  const auto parsed = nlohmann::json::parse(summary.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  std::vector<Cell> cells;
  for (const SummaryField& f : summary_fields())
    if (f.column) cells.push_back(cell_from_json(field_value(parsed, f)));
  return cells;
}

/// A summary object whose schema columns take every kind of value in turn (nested at the dots).
nlohmann::ordered_json every_kind() {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<nlohmann::ordered_json> kinds{
      0.1, -0.0, 3.0, std::nan(""), inf, -inf, 1e300, 5e-324, -7, 42u, std::numeric_limits<unsigned long>::max(),
      "ok", "bad \xff utf-8", true, nullptr, nlohmann::ordered_json::array({1, 2.5, "x", std::nan("")}),
      nlohmann::ordered_json{{"z", 1}, {"a", 2}}};
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  std::size_t k = 0;
  for (const SummaryField& f : summary_fields()) {
    if (!f.column) continue;
    const std::string name = f.name;
    const auto dot = name.find('.');
    nlohmann::ordered_json& slot = dot == std::string::npos ? o[name] : o[name.substr(0, dot)][name.substr(dot + 1)];
    slot = kinds[k++ % kinds.size()];
  }
  return o;
}

}  // namespace

TEST(ResultCells, SameCellsAsTheJsonTextParsedAgain) {
  ASSERT_GE(schema_columns().size(), 17u);  // every kind above lands in some column
  const auto o = every_kind();
  const auto expected = via_text(o), got = result_cells(o);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_TRUE(same(got[i], expected[i])) << "column " << i;
  // A failure object has only some of the fields: the others are NULL.
  const auto failure = failure_object("crashed: signal 11 (SEGV)", kCrashed);
  const auto f_expected = via_text(failure), f_got = result_cells(failure);
  ASSERT_EQ(f_got.size(), f_expected.size());
  for (std::size_t i = 0; i < f_got.size(); ++i) EXPECT_TRUE(same(f_got[i], f_expected[i])) << "column " << i;
}

TEST(ResultCells, LayoutReadBackBitForBit) {
  const std::vector<Cell> cells{Cell{}, Cell{-0.0}, Cell{std::nan("1")}, Cell{5e-324}, Cell{std::numeric_limits<long long>::min()},
                                Cell{0LL}, Cell{std::string("a\nb\0c", 5)}, Cell{std::string()}, Cell{}};
  const auto back = decode_cells(encode_cells(cells));
  ASSERT_EQ(back.size(), cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_TRUE(same(back[i], cells[i])) << "cell " << i;
  EXPECT_TRUE(decode_cells("").empty());
}

TEST(ResultCells, BytesNotInTheLayoutAreRefused) {
  const std::string bytes = encode_cells({Cell{1.5}, Cell{std::string("text")}});
  for (std::size_t n = 1; n < bytes.size(); ++n) {
    if (n == 9) continue;  // the first cell whole
    EXPECT_THROW(decode_cells(std::string_view(bytes).substr(0, n)), std::runtime_error) << n << " bytes";
  }
  EXPECT_THROW(decode_cells(std::string(1, '\x07')), std::runtime_error);
}

// Message C: the cells as the table stores them, and their runs.csv text formatted by the worker,
// the same text the batch process writes for the stored cells; none when a cell is one the table
// would convert in a way not reproduced (here: text in a REAL column), so the batch process falls
// back to formatting what the table gives back.
TEST(ResultCells, ResultMessageHasTheStoredCellsAndTheirText) {
  const auto columns = schema_columns();
  const auto check = [&](const nlohmann::ordered_json& object, bool with_text) {
    const std::vector<Cell> cells = result_cells(object);
    std::vector<Cell> back{Cell{7LL}};  // a row's own column before them
    const std::string bytes = encode_result(cells);
    const std::string_view text = decode_result(bytes, back);
    ASSERT_EQ(back.size(), cells.size() + 1);
    EXPECT_TRUE(same(back[0], Cell{7LL}));
    CsvWriter expected;
    expected.empty();
    for (std::size_t i = 0; i < cells.size(); ++i) {
      Cell stored = cells[i];
      stored_cell(stored, columns[i].type);
      EXPECT_TRUE(same(back[i + 1], stored)) << "column " << i;
      expected.text(cell_text(stored));
    }
    EXPECT_EQ(text, with_text ? expected.str() : std::string()) << object.dump();
  };
  nlohmann::ordered_json ok = failure_object("a,\"b\"", "ok");
  ok["t_end"] = 3;             // an integer in a REAL column: a real
  ok["e_norm_final"] = -0.0;  // a real zero in a REAL column: +0
  ok["e_norm_tail_max"] = std::nan("");
  check(ok, true);
  check(every_kind(), false);
  std::vector<Cell> row;
  const std::string bytes = encode_result({Cell{1.5}});
  EXPECT_THROW(decode_result(std::string_view(bytes).substr(0, 6), row), std::runtime_error);
}
