// The CSV writer and reader (RFC 4180), the buffered writer's failure on a full disk, atomic files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "atomic_file.hpp"
#include "csv.hpp"
#include "fresh_folder.hpp"
#include "ntrailer/error.hpp"
#include "run_output.hpp"

using namespace ntrailer;

namespace {
std::filesystem::path temp(const std::string& name) { return test::fresh_folder("results", name); }
}  // namespace

TEST(Csv, QuotesWhatNeedsQuotingAndReadsItBack) {
  CsvWriter w;
  const std::vector<std::string> fields{"plain", "a,b", "say \"hi\"", "two\nlines", "", "cr\rx", "|pipe|"};
  w.row(fields);
  w.number(0.1).number(-0.0).integer(-42).empty().end_row();
  EXPECT_EQ(w.str().substr(0, w.str().find('\n', 40)),
            "plain,\"a,b\",\"say \"\"hi\"\"\",\"two\nlines\",,\"cr\rx\",|pipe|");
  const auto rows = read_csv(w.str(), "mem");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], fields);
  EXPECT_EQ(rows[1], (std::vector<std::string>{"0.1", "-0", "-42", ""}));
}

TEST(Csv, NumbersReadBackToTheSameBits) {
  for (double x : {0.1, 1.0 / 3, 2.0, 1e-300, -5e-324, 6.02214076e23, 1.7976931348623157e308}) {
    std::string s;
    append_shortest(s, x);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
  }
  CsvWriter w;
  w.number(NAN).number(INFINITY).end_row();
  EXPECT_EQ(w.str(), "nan,inf\n");
}

TEST(Csv, ReaderRefusesMalformedText) {
  EXPECT_THROW(read_csv("a,\"b\n", "x.csv"), InputError);      // unterminated quote
  EXPECT_THROW(read_csv("a,\"b\"c\n", "x.csv"), InputError);   // text after the closing quote
  EXPECT_THROW(read_csv("a,b\"c\n", "x.csv"), InputError);     // a quote in an unquoted field
  try {
    read_csv("a\nb\n\"c\n", "x.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.csv:3: unterminated"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_csv("a,\r\nb,c", "x.csv"), (std::vector<std::vector<std::string>>{{"a", ""}, {"b", "c"}}));
  EXPECT_EQ(read_csv("a,", "x.csv"), (std::vector<std::vector<std::string>>{{"a", ""}}));
}

// Issue 10, defect 2: the first failed write throws "cannot write FILE: No space left on device"
// (and keeps throwing); nothing is closed twice.
TEST(Csv, FullDiskThrowsOnTheFirstFailedWrite) {
  CsvWriter w("/dev/full");
  std::string error;
  try {
    for (int i = 0; i < 100000; ++i) w.number(i).number(0.5).end_row();
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  EXPECT_EQ(error, "cannot write /dev/full: No space left on device");
  EXPECT_THROW(w.end_row(), std::runtime_error);
  EXPECT_THROW(w.close(), std::runtime_error);
}

TEST(AtomicFile, FullDiskLeavesNoFile) {
  const auto d = temp("atomic");
  std::filesystem::create_symlink("/dev/full", d / ("x.json.partial-" + std::to_string(::getpid())));
  try {
    write_atomically(d / "x.json", "{}\n");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), ("cannot write " + (d / "x.json").string() + ": No space left on device").c_str());
  }
  EXPECT_FALSE(std::filesystem::exists(d / "x.json"));
}

// runs.csv is written from its kept lines (writev, 256 pieces a call): more pieces than one call
// takes, empty ones among them, give the file they make one after the other.
TEST(AtomicFile, PiecesMakeTheFileInOrder) {
  const auto d = temp("pieces");
  std::vector<std::string> texts;
  std::string joined;
  for (int i = 0; i < 700; ++i) {
    texts.push_back(i % 7 == 3 ? std::string() : std::to_string(i) + std::string(static_cast<std::size_t>(i % 97), 'x') + "\n");
    joined += texts.back();
  }
  const std::vector<std::string_view> pieces(texts.begin(), texts.end());
  write_atomically(d / "runs.csv", pieces);
  std::ifstream in(d / "runs.csv", std::ios::binary);
  const std::string back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(back, joined);
  EXPECT_FALSE(std::filesystem::exists(d / ("runs.csv.partial-" + std::to_string(::getpid()))));
  write_atomically(d / "empty.csv", std::vector<std::string_view>{"", ""});
  EXPECT_EQ(std::filesystem::file_size(d / "empty.csv"), 0u);
}

// A run whose time series hits a full disk: the error ends it, no summary.json, no double close.
TEST(RunOutputFaults, FullDiskEndsTheRunWithoutASummary) {
  const auto d = temp("run");
  std::filesystem::create_symlink("/dev/full", d / "timeseries.csv.partial");
  std::string error;
  try {
    RunOutput out(d, 1, "name: x\n");
    double q[4] = {0, 0, 0, 0}, b[1] = {0};
    for (int i = 0; i < 100000; ++i) out.record(LogRecord{0.001 * i, q, {0, 0, 0}, b, {0, 0, 0}, 0, 0, b});
    out.finish(RunSummary{}, "x");
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(d / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(d / "timeseries.csv"));
}

// Issue 10, defect 10: a second writer of a folder is refused while the first holds it.
TEST(FolderLock, SecondHolderIsRefused) {
  const auto d = temp("lock");
  {
    FolderLock first(d);
    try {
      FolderLock second(d);
      FAIL();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("in use by another ntrailer process (pid " + std::to_string(::getpid())),
                std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(FolderLock again(d));  // released with the first
}

TEST(Csv, NumbersInPlaceWriteWhatNumberWrites) {
  const std::vector<double> xs{-2.2250738585072014e-308, -1.7976931348623157e308, 0.1, -0.0, 1.0 / 3, 5e-324,
                               std::nan(""), -std::numeric_limits<double>::infinity(), 1e21, -1.2345678901234567e-100};
  CsvWriter one, many;
  one.text("a");
  for (double x : xs) one.number(x);
  one.end_row();
  many.text("a").numbers(xs).numbers({}).end_row();
  EXPECT_EQ(many.str(), one.str());
  CsvWriter first;
  first.numbers(std::span(xs).first(2)).end_row();  // no separator before a row's first field
  EXPECT_EQ(first.str(), "-2.2250738585072014e-308,-1.7976931348623157e+308\n");
}
