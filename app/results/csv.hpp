// The one CSV dialect of ntrailer (RFC 4180): fields separated by ',', rows ended by '\n', a field
// quoted ("...", with '"' doubled) when it holds ',', '"', '\r' or '\n'. Numbers are written as the
// shortest text that reads back as the same double (std::to_chars), so a reader gets every bit.
// Used for timeseries.csv, runs.csv and table.csv; read back by `merge`.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ntrailer {

/// A buffered CSV writer into a file (or into memory). The first failed write throws
/// std::runtime_error("cannot write FILE: REASON") and every later call throws again: a row is
/// never silently lost.
class CsvWriter {
 public:
  /// Into memory: text() holds what was written.
  CsvWriter() = default;
  /// Creates (truncates) `file`.
  explicit CsvWriter(std::filesystem::path file);
  ~CsvWriter();  // closes without throwing (a writer not close()d leaves its file as it is)
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  CsvWriter& text(std::string_view field);  // quoted when needed
  CsvWriter& number(double x);              // shortest round trip ("nan", "inf" when not finite)
  CsvWriter& numbers(std::span<const double> xs);  // the same for each, formatted in place
  CsvWriter& integer(long long x);
  CsvWriter& empty();                       // an empty field
  void end_row();
  void row(const std::vector<std::string>& fields);

  /// Flushes and closes the file; throws on failure.
  void close();
  /// What was written into memory (the in-memory writer only).
  const std::string& str() const { return buffer_; }
  /// The same, moved out (the in-memory writer then starts empty).
  std::string take() { return std::exchange(buffer_, {}); }
  const std::filesystem::path& file() const { return file_; }

 private:
  void separator();
  void drain_if_full();
  void drain();
  [[noreturn]] void fail(int error);

  std::filesystem::path file_;
  int fd_ = -1;
  int error_ = 0;            // errno of the first failed write, 0 while none failed
  bool row_started_ = false;
  std::string buffer_;
};

/// Appends `x` as its shortest round-trip text.
void append_shortest(std::string& out, double x);

/// Parses RFC 4180 text into rows of fields. A quote inside an unquoted field, text after a
/// closing quote or an unterminated quoted field throw InputError("SOURCE:LINE: ...").
std::vector<std::vector<std::string>> read_csv(std::string_view text, const std::string& source);

}  // namespace ntrailer
