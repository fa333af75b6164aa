// The batch database: rows keyed by id (replaced, never duplicated), columns checked, runs.csv
// exported with every bit, cells parsed back from runs.csv text.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "csv.hpp"
#include "ntrailer/error.hpp"
#include "results_db.hpp"
#include "ntrailer/simulator.hpp"
#include "worker.hpp"

using namespace ntrailer;

namespace {
std::filesystem::path temp_db(const std::string& name) {
  const auto d = std::filesystem::path(testing::TempDir()) / ("db_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  std::filesystem::remove(d / name);
  return d / name;
}
const std::vector<Column> kColumns{{"seed", "INTEGER"}, {"x", ""}, {"e", "REAL"}, {"status", "TEXT"}, {kResumeKey, "TEXT"}};
}  // namespace

TEST(ResultsDb, PutReplacesByIdAndExportsEveryBit) {
  const auto file = temp_db("a.db");
  {
    ResultsDb db(file, kColumns);
    db.put("00001", {7LL, 0.1, 1.0 / 3, std::string("ok"), std::string("k1")});
    db.put("00000", {9223372036854775807LL, std::string("{plugin: vfo}"), Cell{}, std::string("a,\"b\""), Cell{}});
    db.put("00001", {7LL, 0.1, 2.0 / 3, std::string("ok"), std::string("k2")});  // rerun: replaced
    db.commit();
    EXPECT_EQ(db.rows().size(), 2u);
    EXPECT_EQ(db.text_column(kResumeKey), (std::map<std::string, std::string>{{"00001", "k2"}}));
    db.export_csv(file.parent_path() / "runs.csv");
  }
  std::ifstream in(file.parent_path() / "runs.csv");
  std::stringstream text;
  text << in.rdbuf();
  const auto rows = read_csv(text.str(), "runs.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"id", "seed", "x", "e", "status"}));  // no resume key
  EXPECT_EQ(rows[1], (std::vector<std::string>{"00000", "9223372036854775807", "{plugin: vfo}", "", "a,\"b\""}));
  EXPECT_EQ(std::strtod(rows[2][3].c_str(), nullptr), 2.0 / 3);
}

TEST(ResultsDb, OtherColumnsAreRefused) {
  const auto file = temp_db("b.db");
  { ResultsDb db(file, kColumns); }
  EXPECT_THROW(ResultsDb(file, {{"seed", "INTEGER"}}), InputError);
}

TEST(ResultsDb, InsertNewRefusesADuplicate) {
  ResultsDb db(temp_db("c.db"), {{"v", ""}});
  EXPECT_TRUE(db.insert_new("a", {1LL}));
  EXPECT_FALSE(db.insert_new("a", {2LL}));
  db.commit();
  EXPECT_EQ(std::get<long long>(db.rows().at("a")[0]), 1);
}

// rows() is read once and kept up to date by the writes through the object: every write shows.
TEST(ResultsDb, RowsSeeEveryWrite) {
  ResultsDb db(temp_db("d.db"), {{"v", ""}});
  EXPECT_TRUE(db.rows().empty());
  db.put("b", {1LL});
  ASSERT_EQ(db.rows().size(), 1u);
  db.put("b", {2LL});  // replaced
  EXPECT_EQ(std::get<long long>(db.rows().at("b")[0]), 2);
  EXPECT_TRUE(db.insert_new("a", {3LL}));
  ASSERT_EQ(db.rows().size(), 2u);
  EXPECT_EQ(db.rows().begin()->first, "a");
  EXPECT_EQ(db.keep_only({"b"}), 1u);
  ASSERT_EQ(db.rows().size(), 1u);
  EXPECT_EQ(db.rows().begin()->first, "b");
}

namespace {
/// A cell's kind and bits (a real's sign of zero included), for comparing rows exactly.
std::string bits(const Cell& c) {
  if (const auto* d = std::get_if<double>(&c)) {
    std::uint64_t u;
    std::memcpy(&u, d, sizeof u);
    return "real " + std::to_string(u);
  }
  if (const auto* i = std::get_if<long long>(&c)) return "integer " + std::to_string(*i);
  if (const auto* t = std::get_if<std::string>(&c)) return "text " + *t;
  return "null";
}
std::vector<std::vector<std::string>> all_bits(const ResultsDb::Rows& rows) {
  std::vector<std::vector<std::string>> out;
  for (const auto& [id, values] : rows) {
    out.push_back({id});
    for (const Cell& c : values) out.back().push_back(bits(c));
  }
  return out;
}
}  // namespace

// The rows kept in memory (and the runs.csv formatted from them while the rows came) are what
// reading the file back gives, bit for bit: SQLite's conversions by column type (a NaN is NULL,
// an integer in a REAL column a real, a real zero there +0; the ones not reproduced, e.g. a number
// in a TEXT column, make the object read the table back).
TEST(ResultsDb, KeptRowsAreWhatTheFileGivesBack) {
  const auto file = temp_db("kept.db");
  const double nan = std::nan(""), inf = HUGE_VAL;
  const std::vector<Column> columns{{"i", "INTEGER"}, {"x", ""}, {"r", "REAL"}, {"t", "TEXT"}, {kResumeKey, "TEXT"}};
  const std::vector<std::vector<Cell>> kinds{
      {7LL, -0.0, -0.0, std::string("a,\"b\""), std::string("k")},
      {Cell{}, nan, nan, Cell{}, Cell{}},
      {-3LL, 5LL, 5LL, std::string("\n"), Cell{}},
      {9223372036854775807LL, 1e300, 9007199254740993LL, std::string(""), Cell{}},
      {0LL, -inf, inf, std::string("x"), Cell{}},
      {1LL, 0.1, 1e20, std::string("y"), Cell{}},
      {2LL, std::string("1.5"), 2.5, std::string("z"), Cell{}},  // text in an untyped column: kept as text
      {3LL, 2.0, 4.0, 12LL, Cell{}},    // a number in a TEXT column: read back
      {4.0, 1LL, 0.5, std::string("w"), Cell{}},  // a real in an INTEGER column: read back
      {5LL, 1LL, std::string("12"), std::string("v"), Cell{}},  // text in a REAL column: read back
  };
  const auto csv = file.parent_path() / "kept.csv";
  ResultsDb db(file, columns);
  db.format_csv_lines();
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    db.put("r" + std::to_string(k), kinds[k]);
    if (k < 6) continue;  // the first 7 kept as they are: compared once; each conversion on its own
    db.commit();
    const auto kept = all_bits(db.rows());
    db.export_csv(csv);
    std::ifstream in(csv);
    std::stringstream text;
    text << in.rdbuf();
    ResultsDb other(file, columns);  // read from the file
    EXPECT_EQ(kept, all_bits(other.rows())) << "after row " << k;
    CsvWriter reference;  // runs.csv of the rows read back, cell by cell through cell_text
    reference.row({"id", "i", "x", "r", "t"});
    for (const auto& [id, values] : other.rows()) {
      reference.text(id);
      for (std::size_t i = 0; i + 1 < values.size(); ++i) reference.text(cell_text(values[i]));
      reference.end_row();
    }
    EXPECT_EQ(text.str(), reference.str()) << "after row " << k;
  }
  db.put("r0", {8LL, 1.5, -0.0, std::string("again"), Cell{}});  // replaced
  EXPECT_EQ(db.keep_only({"r0", "r2"}), kinds.size() - 2);
  db.commit();
  EXPECT_EQ(all_bits(db.rows()), all_bits(ResultsDb(file, columns).rows()));
  ASSERT_EQ(db.rows().size(), 2u);
  EXPECT_EQ(std::get<long long>(db.rows().at("r0")[0]), 8);
}

TEST(ResultsDb, CellsFromText) {
  EXPECT_EQ(cell_from_text("4", ""), Cell{4LL});
  EXPECT_EQ(cell_from_text("4", "REAL"), Cell{4.0});
  EXPECT_EQ(cell_from_text("-0.125", ""), Cell{-0.125});
  EXPECT_EQ(cell_from_text("1e5x", ""), Cell{std::string("1e5x")});
  EXPECT_EQ(cell_from_text("4", "TEXT"), Cell{std::string("4")});
  EXPECT_EQ(cell_from_text("", "REAL"), Cell{});
  EXPECT_EQ(cell_text(Cell{0.1}), "0.1");
}

// --run-timeout reaches the core's wall-clock limit once SimulationOptions has one.
namespace {
struct WithLimit {
  double wall_time_limit = 0;
};
struct WithoutLimit {};
}  // namespace
static_assert(core_has_time_limit<WithLimit>());
static_assert(!core_has_time_limit<WithoutLimit>());

TEST(Batch, KillComesAfterTheCoreLimitWhenThereIsOne) {
  if (core_has_time_limit<SimulationOptions>()) {
    EXPECT_EQ(kill_after(10), 12);
    EXPECT_EQ(kill_after(100), 110);
  } else {
    EXPECT_EQ(kill_after(10), 10);
  }
  EXPECT_EQ(kill_after(0), 0);
}

TEST(ResultsDb, ANewFileIsCreatedWithItsFirstRows) {
  const auto file = temp_db("fresh.db");
  {
    ResultsDb db(file, kColumns);
    EXPECT_FALSE(std::filesystem::exists(file));  // nothing stored yet: no file, no rows
    EXPECT_TRUE(db.text_column(kResumeKey).empty());
    EXPECT_EQ(db.keep_only({}), 0u);
    EXPECT_FALSE(std::filesystem::exists(file));
    db.put("00000", {1LL, 0.5, 0.25, std::string("ok"), std::string("k")});
    EXPECT_TRUE(std::filesystem::exists(file));
    db.commit();
    ResultsDb other(file, kColumns);  // the table and its row, committed together
    EXPECT_EQ(other.text_column(kResumeKey), (std::map<std::string, std::string>{{"00000", "k"}}));
  }
  const auto empty = temp_db("empty.db");
  { ResultsDb db(empty, kColumns); }  // a batch without a row still leaves its table
  EXPECT_TRUE(ResultsDb(empty, kColumns).rows().empty());
  EXPECT_THROW(ResultsDb(empty, {{"seed", "INTEGER"}}), InputError);
}

// A COMMIT that fails while SQLite keeps the transaction open (SQLITE_BUSY: another connection
// reads the file) is committed by the next commit(); the object does not begin a second
// transaction inside the open one (which SQLite refuses).
TEST(ResultsDb, AFailedCommitLeavesTheTransactionAsSqliteHasIt) {
  const auto file = temp_db("busy.db");
  ResultsDb db(file, kColumns);
  db.set_busy_timeout(50);  // ms: the reader below holds its lock for good
  db.put("00000", {1LL, 0.5, 0.25, std::string("ok"), std::string("k0")});
  db.commit();
  sqlite3* reader = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &reader), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(reader, "BEGIN; SELECT count(*) FROM runs", nullptr, nullptr, nullptr), SQLITE_OK);  // a shared lock
  db.put("00001", {2LL, 0.5, 0.25, std::string("ok"), std::string("k1")});
  EXPECT_THROW(db.commit(), std::runtime_error);  // busy: SQLite keeps the transaction
  ASSERT_EQ(sqlite3_exec(reader, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(reader);
  db.put("00002", {3LL, 0.5, 0.25, std::string("ok"), std::string("k2")});  // in the same transaction
  db.commit();
  EXPECT_EQ(db.rows().size(), 3u);
  ResultsDb other(file, kColumns);  // every row in the file
  EXPECT_EQ(other.text_column(kResumeKey),
            (std::map<std::string, std::string>{{"00000", "k0"}, {"00001", "k1"}, {"00002", "k2"}}));
}
