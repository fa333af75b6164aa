// The batch results database (SQLite, file results.db in a sweep's or compare's --out folder):
// one table `runs`, primary key `id`, whose columns are the batch's own (a sweep's seed and
// parameters, compare's scenario and variant), the results schema's (summary_schema.hpp) and the
// resume key. Rows are written in transactions as runs finish: a run is in the table completely or
// not at all, and never twice. Query it with `sqlite3 results.db 'select * from runs'` or
// pandas.read_sql('select * from runs', sqlite3.connect('results.db')).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

struct sqlite3;

namespace ntrailer {

/// A value of the table: NULL, integer, real or text.
using Cell = std::variant<std::monostate, long long, double, std::string>;

/// The runs.csv text of a cell: empty for NULL, the shortest round trip for a real.
std::string cell_text(const Cell& c);
/// A cell from runs.csv text for a column of SQL type `type` (TEXT, REAL, INTEGER, or "" for a
/// parameter: an integer if the whole text is one, else a real, else text). Empty text is NULL.
Cell cell_from_text(std::string_view text, std::string_view type);
/// A cell from a JSON value (null, number, string; anything else as its JSON text).
Cell cell_from_json(const nlohmann::json& v);
/// `c` as a column of SQL type `type` stores it, i.e. as reading it back gives it: a NaN is NULL,
/// an integer in a REAL column a real, a real zero in a REAL column +0 (SQLite keeps an integral
/// real there as an integer). False for a conversion not reproduced here (a number in a TEXT
/// column, text in a REAL or INTEGER one, a real in an INTEGER one): then read it back instead.
bool stored_cell(Cell& c, std::string_view type);

class CsvWriter;
/// A cell as runs.csv writes it: csv.text(cell_text(c)) without the text in between.
void write_cell(CsvWriter& csv, const Cell& c);

struct Column {
  std::string name;
  std::string type;  // TEXT, REAL, INTEGER, or "" (any)
};

/// The schema's columns (summary_schema.hpp, fields with `column`).
std::vector<Column> schema_columns();
/// The column of the resume key (not exported to runs.csv).
inline constexpr const char* kResumeKey = "resume_key";

class ResultsDb {
 public:
  /// Opens or creates `file` with table runs(id TEXT PRIMARY KEY, columns...). An existing table
  /// with other columns is refused (InputError: a different kind of batch used this --out). A
  /// file that does not exist yet is created when the first row is written or the rows are read
  /// (at the latest by the destructor), in the first rows' transaction: its creation, a sync to
  /// disk of milliseconds, then overlaps a batch's first runs instead of preceding its workers.
  ResultsDb(const std::filesystem::path& file, std::vector<Column> columns);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  const std::vector<Column>& columns() const { return columns_; }
  const std::filesystem::path& file() const { return file_; }

  /// Writes a row (values aligned with columns()), replacing one with the same id. Rows are
  /// grouped into transactions: commit_if_due() commits one open for 0.25 s, commit() any.
  /// `tail`, when given, is the runs.csv text of values[from...] (each cell after a ',', as
  /// write_cell writes the stored cell: a worker formats its result's cells so) for the row's line.
  void put(const std::string& id, std::vector<Cell> values, std::string_view tail = {}, std::size_t from = 0);
  void commit_if_due();
  /// Adds a row; false (and nothing written) if the id is already there.
  bool insert_new(const std::string& id, std::vector<Cell> values);
  /// Commits the open transaction, if any. When COMMIT fails, the object follows SQLite: a
  /// transaction SQLite keeps open (SQLITE_BUSY: another process reads the file) is committed by
  /// the next commit(); one it rolled back is not (its rows are read back from the file).
  void commit();
  /// How long a write waits for another connection's lock before it fails (default 10 s).
  void set_busy_timeout(int ms);
  /// Deletes every row whose id is not in `ids`; returns how many.
  std::size_t keep_only(const std::set<std::string>& ids);

  /// The text of one column per id (NULLs left out).
  std::map<std::string, std::string> text_column(const std::string& column);
  using Rows = std::map<std::string, std::vector<Cell>>;
  /// Every row by id: the values aligned with columns(), as reading them back gives them (the
  /// column's affinity applied, stored_cell). Read from the file once (a new file: none), then
  /// kept up to date by the writes through this object (the folder's lock keeps other writers
  /// out): a sweep's end takes them for runs.csv, the aggregate and the statistics without
  /// reading the table again.
  const Rows& rows();
  /// Writes runs.csv (ordered by id, without the resume key) atomically, after a commit: it never
  /// has a row the file lacks.
  void export_csv(const std::filesystem::path& file);
  /// runs.csv will be exported: each row's line is formatted as the row is written (during a
  /// batch's runs), so an export only joins the lines.
  void format_csv_lines() { format_lines_ = true; }

 private:
  void exec(const std::string& sql);
  bool write_row(const char* verb, const std::string& id, std::vector<Cell>& values);
  // The written row in rows_ and its line (its tail as put() has it, if any).
  void remember(const std::string& id, std::vector<Cell>&& values, std::string_view tail = {}, std::size_t from = 0);
  std::string csv_line(const std::string& id, const std::vector<Cell>& values, std::string_view tail = {},
                       std::size_t from = 0) const;
  void begin_if_needed();
  void follow_transaction();  // in_transaction_ as SQLite has it (after a failed statement)
  class Statement;  // a prepared statement (results_db.cpp)

  std::filesystem::path file_;
  std::vector<Column> columns_;
  void open();                  // opens (and creates) the file, if not yet
  void open_table(bool fresh);  // creates or checks the table runs (open's part after sqlite3_open)
  sqlite3* db_ = nullptr;
  bool in_transaction_ = false;
  int busy_timeout_ms_ = 10000;
  double transaction_start_ = 0;  // steady clock, s
  std::map<std::string, std::unique_ptr<Statement>, std::less<>> prepared_;  // write_row's, by verb: prepared once
  std::optional<Rows> rows_;  // rows(): every row as stored (none: read at the next rows())
  std::map<std::string, std::string> lines_;  // runs.csv's line of a row, by id (formatted once)
  bool format_lines_ = false;  // format_csv_lines()
};

}  // namespace ntrailer
