#include "results_db.hpp"

#include <sqlite3.h>

#include <charconv>
#include <cmath>
#include <chrono>
#include <stdexcept>

#include "atomic_file.hpp"
#include "csv.hpp"
#include "ntrailer/error.hpp"
#include "summary_schema.hpp"
#include "timeline.hpp"

namespace ntrailer {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
std::string quoted(const std::string& name) {
  std::string o = "\"";
  for (char c : name) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

}  // namespace

/// A prepared statement, finalized on scope exit.
class ResultsDb::Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("results database: ") + sqlite3_errmsg(db) + " in: " + sql);
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  /// Binds `c` without a copy: it must outlive the next step().
  void bind(int i, const Cell& c) {
    int rc = SQLITE_OK;
    if (const auto* v = std::get_if<long long>(&c)) rc = sqlite3_bind_int64(s_, i, *v);
    else if (const auto* d = std::get_if<double>(&c)) rc = sqlite3_bind_double(s_, i, *d);
    else if (const auto* t = std::get_if<std::string>(&c)) rc = sqlite3_bind_text(s_, i, t->data(), static_cast<int>(t->size()), SQLITE_STATIC);
    else rc = sqlite3_bind_null(s_, i);
    if (rc != SQLITE_OK) throw std::runtime_error(std::string("results database: ") + sqlite3_errmsg(db_));
  }
  void bind_text(int i, std::string_view t) {  // (also without a copy)
    if (sqlite3_bind_text(s_, i, t.data(), static_cast<int>(t.size()), SQLITE_STATIC) != SQLITE_OK)
      throw std::runtime_error(std::string("results database: ") + sqlite3_errmsg(db_));
  }
  /// Ready to run again (the bindings kept: a text bound stays the caller's until the next step).
  void reset() { sqlite3_reset(s_); }
  /// Steps once: true while a row is available.
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("results database: ") + sqlite3_errmsg(db_));
  }
  Cell cell(int i) const {
    switch (sqlite3_column_type(s_, i)) {
      case SQLITE_INTEGER: return static_cast<long long>(sqlite3_column_int64(s_, i));
      case SQLITE_FLOAT: return sqlite3_column_double(s_, i);
      case SQLITE_NULL: return std::monostate{};
      default: return std::string(reinterpret_cast<const char*>(sqlite3_column_text(s_, i)),
                                  static_cast<std::size_t>(sqlite3_column_bytes(s_, i)));
    }
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

std::string cell_text(const Cell& c) {
  if (const auto* v = std::get_if<long long>(&c)) return std::to_string(*v);
  if (const auto* d = std::get_if<double>(&c)) {
    std::string s;
    append_shortest(s, *d);
    return s;
  }
  if (const auto* t = std::get_if<std::string>(&c)) return *t;
  return {};
}

Cell cell_from_text(std::string_view text, std::string_view type) {
  if (text.empty()) return std::monostate{};
  const char* const end = text.data() + text.size();
  if (type != "TEXT" && type != "REAL") {
    long long i = 0;
    if (const auto r = std::from_chars(text.data(), end, i); r.ec == std::errc() && r.ptr == end) return i;
  }
  if (type != "TEXT") {
    double d = 0;
    if (const auto r = std::from_chars(text.data(), end, d); r.ec == std::errc() && r.ptr == end) return d;
  }
  return std::string(text);
}

bool stored_cell(Cell& c, std::string_view type) {
  if (const auto* d = std::get_if<double>(&c)) {
    if (std::isnan(*d)) c = std::monostate{};  // SQLite binds a NaN as NULL
    else if (type == "REAL" && *d == 0) c = 0.0;  // stored as the integer 0: read back +0
    return type != "INTEGER" && type != "TEXT";
  }
  if (const auto* i = std::get_if<long long>(&c)) {
    if (type == "REAL") c = static_cast<double>(*i);
    return type != "TEXT";
  }
  return !std::holds_alternative<std::string>(c) || type == "TEXT" || type.empty();
}

Cell cell_from_json(const nlohmann::json& v) {
  if (v.is_null()) return std::monostate{};
  if (v.is_number_integer()) return v.get<long long>();
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::vector<Column> schema_columns() {
  std::vector<Column> c;
  for (const SummaryField& f : summary_fields())
    if (f.column) c.push_back({f.name, sql_type(f.type)});
  return c;
}

ResultsDb::ResultsDb(const std::filesystem::path& file, std::vector<Column> columns)
    : file_(file), columns_(std::move(columns)) {
  if (std::filesystem::exists(file)) open();  // an existing table is checked at once
  else rows_.emplace();  // a new file: no rows yet
}

void ResultsDb::open() {
  if (db_) return;
  const bool fresh = !std::filesystem::exists(file_);
  timeline_mark("open db");
  // One thread uses the connection: no mutex around each call (a row's 40 binds and its step).
  if (sqlite3_open_v2(file_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot open " + file_.string() + ": " + why);
  }
  try {
    open_table(fresh);
    timeline_mark("db opened");
  } catch (...) {
    in_transaction_ = false;
    sqlite3_close(db_);  // (a transaction open is rolled back)
    db_ = nullptr;
    throw;
  }
}

void ResultsDb::open_table(bool fresh) {
  sqlite3_busy_timeout(db_, busy_timeout_ms_);
  exec("PRAGMA synchronous=NORMAL");
  if (fresh) begin_if_needed();  // created in the first rows' transaction: one sync to disk for both
  std::string create = "CREATE TABLE IF NOT EXISTS runs (id TEXT PRIMARY KEY";
  for (const Column& c : columns_) create += ", " + quoted(c.name) + (c.type.empty() ? "" : " " + c.type);
  exec(create + ")");
  std::vector<std::string> have;
  Statement info(db_, "PRAGMA table_info(runs)");
  while (info.step()) have.push_back(cell_text(info.cell(1)));
  std::vector<std::string> want{"id"};
  for (const Column& c : columns_) want.push_back(c.name);
  if (have != want)
    throw InputError(file_.string() + ": its table runs has other columns (a different sweep or command wrote "
                     "this --out folder); use another --out or remove the folder");
}

ResultsDb::~ResultsDb() {
  try {
    open();  // a batch without a row still leaves its (empty) table
    commit();
  } catch (...) {  // a destructor does not throw; the rows since the last commit are rerun on resume
  }
  prepared_.clear();  // finalized before the connection closes
  sqlite3_close(db_);
}

void ResultsDb::exec(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error("cannot write " + file_.string() + ": " + why);
  }
}

void ResultsDb::begin_if_needed() {
  if (in_transaction_) return;
  exec("BEGIN IMMEDIATE");
  in_transaction_ = true;
  transaction_start_ = now_s();
}

void ResultsDb::follow_transaction() {
  in_transaction_ = db_ && !sqlite3_get_autocommit(db_);
}

void ResultsDb::commit() {
  if (!in_transaction_) return;
  timeline_mark("commit");
  try {
    exec("COMMIT");
  } catch (...) {  // the rows kept here may not be in the file: read again (and no export follows)
    // SQLite keeps the transaction open after some failures (SQLITE_BUSY: a reader's lock; the
    // next commit tries again) and rolls it back after others: the state is SQLite's.
    follow_transaction();
    rows_.reset();
    lines_.clear();
    throw;
  }
  in_transaction_ = false;
  timeline_mark("committed");
}

void ResultsDb::set_busy_timeout(int ms) {
  busy_timeout_ms_ = ms;
  if (db_) sqlite3_busy_timeout(db_, ms);
}

bool ResultsDb::write_row(const char* verb, const std::string& id, std::vector<Cell>& values) {
  if (values.size() != columns_.size())
    throw std::runtime_error(file_.string() + ": a row of " + std::to_string(values.size()) + " values for " +
                             std::to_string(columns_.size()) + " columns");
  open();
  begin_if_needed();
  auto found = prepared_.find(std::string_view(verb));
  if (found == prepared_.end()) {
    std::string sql = std::string(verb) + " INTO runs VALUES (?";
    for (std::size_t i = 0; i < columns_.size(); ++i) sql += ", ?";
    found = prepared_.emplace(verb, std::make_unique<Statement>(db_, sql + ")")).first;
  }
  Statement& s = *found->second;
  s.reset();
  s.bind_text(1, id);
  for (std::size_t i = 0; i < values.size(); ++i) s.bind(static_cast<int>(i) + 2, values[i]);
  try {
    s.step();
  } catch (...) {
    follow_transaction();  // (an I/O error or a full disk may have rolled the transaction back)
    rows_.reset();  // whatever the file has now is read again
    lines_.erase(id);
    throw;
  }
  s.reset();  // not left pending on the connection (COMMIT)
  return sqlite3_changes(db_) == 1;
}

void ResultsDb::remember(const std::string& id, std::vector<Cell>&& values, std::string_view tail, std::size_t from) {
  bool exact = true;
  for (std::size_t i = 0; i < values.size(); ++i) exact = stored_cell(values[i], columns_[i].type) && exact;
  if (!exact) {  // a conversion of SQLite's own: the row is read back
    rows_.reset();
    lines_.erase(id);
    return;
  }
  if (format_lines_) lines_[id] = csv_line(id, values, tail, from);
  else lines_.erase(id);
  if (rows_) (*rows_)[id] = std::move(values);
}

void ResultsDb::put(const std::string& id, std::vector<Cell> values, std::string_view tail, std::size_t from) {
  if (write_row("INSERT OR REPLACE", id, values)) {
    remember(id, std::move(values), tail, from);
  } else {  // (a replace always changes one row)
    rows_.reset();
    lines_.erase(id);
  }
  commit_if_due();
}

void ResultsDb::commit_if_due() {
  if (in_transaction_ && now_s() - transaction_start_ >= 0.25) commit();
}

bool ResultsDb::insert_new(const std::string& id, std::vector<Cell> values) {
  if (!write_row("INSERT OR IGNORE", id, values)) return false;
  remember(id, std::move(values));
  return true;
}

std::size_t ResultsDb::keep_only(const std::set<std::string>& ids) {
  if (!db_) return 0;  // not created yet: no rows
  std::vector<std::string> gone;
  for (const auto& [id, values] : rows())
    if (!ids.count(id)) gone.push_back(id);
  begin_if_needed();
  for (const auto& id : gone) {
    Statement s(db_, "DELETE FROM runs WHERE id = ?");
    s.bind_text(1, id);
    try {
      s.step();
    } catch (...) {
      follow_transaction();
      rows_.reset();
      throw;
    }
    if (rows_) rows_->erase(id);
    lines_.erase(id);
  }
  commit();
  return gone.size();
}

std::map<std::string, std::string> ResultsDb::text_column(const std::string& column) {
  std::map<std::string, std::string> out;
  if (!db_) return out;  // not created yet: no rows
  Statement s(db_, "SELECT id, " + quoted(column) + " FROM runs WHERE " + quoted(column) + " IS NOT NULL");
  while (s.step()) out[cell_text(s.cell(0))] = cell_text(s.cell(1));
  return out;
}

const ResultsDb::Rows& ResultsDb::rows() {
  open();  // (a new file is created by reading its rows too)
  if (rows_) return *rows_;
  Rows& out = rows_.emplace();
  Statement s(db_, "SELECT * FROM runs");
  while (s.step()) {
    std::vector<Cell>& values = out[cell_text(s.cell(0))];
    for (std::size_t i = 0; i < columns_.size(); ++i) values.push_back(s.cell(static_cast<int>(i) + 1));
  }
  return out;
}

void write_cell(CsvWriter& csv, const Cell& c) {
  if (const auto* v = std::get_if<long long>(&c)) csv.integer(*v);
  else if (const auto* d = std::get_if<double>(&c)) csv.number(*d);
  else if (const auto* t = std::get_if<std::string>(&c)) csv.text(*t);
  else csv.empty();
}

std::string ResultsDb::csv_line(const std::string& id, const std::vector<Cell>& values, std::string_view tail,
                                std::size_t from) const {
  CsvWriter csv;
  csv.text(id);
  const std::size_t end = tail.empty() ? columns_.size() : from;  // the tail has the rest
  for (std::size_t i = 0; i < end; ++i)
    if (columns_[i].name != kResumeKey) write_cell(csv, values[i]);
  std::string line = csv.take();
  line.reserve(line.size() + tail.size() + 1);
  line.append(tail) += '\n';
  return line;
}

void ResultsDb::export_csv(const std::filesystem::path& file) {
  commit();
  timeline_mark("export");
  CsvWriter header;
  header.text("id");
  for (const Column& c : columns_)
    if (c.name != kResumeKey) header.text(c.name);
  header.end_row();
  const std::string head = header.str();
  const Rows& all = rows();
  std::vector<std::string_view> text{head};  // the lines where they are kept (not joined: no copy)
  text.reserve(all.size() + 1);
  auto line = lines_.begin();  // both ordered by id; a row without its line yet gets it here
  for (const auto& [id, values] : all) {
    while (line != lines_.end() && line->first < id) ++line;
    if (line == lines_.end() || line->first != id) line = lines_.emplace_hint(line, id, csv_line(id, values));
    text.push_back(line->second);
    ++line;
  }
  write_atomically(file, text);
  timeline_mark("exported");
}

}  // namespace ntrailer
