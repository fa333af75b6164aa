// The batch database: rows keyed by id (replaced, never duplicated), columns checked, runs.csv
// exported with every bit, cells parsed back from runs.csv text.
#include <gtest/gtest.h>
#include <unistd.h>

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
  EXPECT_EQ(std::get<long long>(db.rows()[0].second[0]), 1);
}

// rows() is read once and kept until the next write through the object: every write shows.
TEST(ResultsDb, RowsSeeEveryWrite) {
  ResultsDb db(temp_db("d.db"), {{"v", ""}});
  EXPECT_TRUE(db.rows().empty());
  db.put("b", {1LL});
  ASSERT_EQ(db.rows().size(), 1u);
  db.put("b", {2LL});  // replaced
  EXPECT_EQ(std::get<long long>(db.rows()[0].second[0]), 2);
  EXPECT_TRUE(db.insert_new("a", {3LL}));
  ASSERT_EQ(db.rows().size(), 2u);
  EXPECT_EQ(db.rows()[0].first, "a");
  EXPECT_EQ(db.keep_only({"b"}), 1u);
  ASSERT_EQ(db.rows().size(), 1u);
  EXPECT_EQ(db.rows()[0].first, "b");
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
