#include "csv.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "ntrailer/error.hpp"

namespace ntrailer {

namespace {
constexpr std::size_t kFlushAt = 1 << 16;  // bytes buffered before a write(2)
constexpr std::size_t kLongestNumber = 26;  // ',' and std::to_chars's longest double (24: -2.2250738585072014e-308)
}

void append_shortest(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

CsvWriter::CsvWriter(std::filesystem::path file) : file_(std::move(file)) {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(errno);
  buffer_.reserve(kFlushAt + 4096);
}

CsvWriter::~CsvWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvWriter::fail(int error) {
  error_ = error;
  throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(error));
}

void CsvWriter::separator() {
  if (error_) fail(error_);
  if (row_started_) buffer_ += ',';
  row_started_ = true;
}

CsvWriter& CsvWriter::text(std::string_view v) {
  separator();
  if (v.find_first_of(",\"\r\n") == std::string_view::npos) {
    buffer_ += v;
    return *this;
  }
  buffer_ += '"';
  for (char c : v) {
    if (c == '"') buffer_ += '"';  // doubled
    buffer_ += c;
  }
  buffer_ += '"';
  return *this;
}

CsvWriter& CsvWriter::number(double x) {
  separator();
  append_shortest(buffer_, x);
  return *this;
}

CsvWriter& CsvWriter::numbers(std::span<const double> xs) {
  if (error_) fail(error_);
  const std::size_t at = buffer_.size();
  buffer_.resize(at + xs.size() * kLongestNumber);  // room for the longest, cut back below
  char* p = buffer_.data() + at;
  for (double x : xs) {
    if (row_started_) *p++ = ',';
    row_started_ = true;
    p = std::to_chars(p, p + kLongestNumber - 1, x).ptr;
  }
  buffer_.resize(static_cast<std::size_t>(p - buffer_.data()));
  return *this;
}

CsvWriter& CsvWriter::integer(long long x) {
  separator();
  char buf[24];
  buffer_.append(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
  return *this;
}

CsvWriter& CsvWriter::empty() {
  separator();
  return *this;
}

void CsvWriter::end_row() {
  if (error_) fail(error_);
  buffer_ += '\n';
  row_started_ = false;
  drain_if_full();
}

void CsvWriter::row(const std::vector<std::string>& fields) {
  for (const auto& f : fields) text(f);
  end_row();
}

void CsvWriter::drain_if_full() {
  if (fd_ >= 0 && buffer_.size() >= kFlushAt) drain();
}

void CsvWriter::drain() {
  std::string_view rest = buffer_;
  while (!rest.empty()) {
    const ssize_t n = ::write(fd_, rest.data(), rest.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(n < 0 ? errno : EIO);
    rest.remove_prefix(static_cast<std::size_t>(n));
  }
  buffer_.clear();
}

void CsvWriter::close() {
  if (fd_ < 0) return;
  if (error_) fail(error_);
  drain();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(errno);
}

std::vector<std::vector<std::string>> read_csv(std::string_view text, const std::string& source) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  std::size_t line = 1;
  auto error = [&](const std::string& what) { throw InputError(source + ":" + std::to_string(line) + ": " + what); };
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '"') {  // a quoted field, up to its closing quote
      const std::size_t first_line = line;
      for (++i;; ++i) {
        if (i >= text.size()) line = first_line, error("unterminated quoted field");
        if (text[i] == '\n') ++line;
        if (text[i] != '"') field += text[i];
        else if (i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
        else break;
      }
      ++i;
      if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') error("text after a closing quote");
    }
    for (; i < text.size() && text[i] != ',' && text[i] != '\n'; ++i) {
      if (text[i] == '"') error("a quote inside an unquoted field");
      if (text[i] != '\r' || (i + 1 < text.size() && text[i + 1] != '\n')) field += text[i];
    }
    row.push_back(std::move(field));
    field.clear();
    if (i < text.size() && text[i] == '\n') {
      rows.push_back(std::move(row));
      row.clear();
      ++line;
    }
    ++i;
  }
  if (!text.empty() && text.back() == ',') row.emplace_back();  // "a," ends with an empty field
  if (!row.empty()) rows.push_back(std::move(row));
  return rows;
}

}  // namespace ntrailer
