// The time series of a run kept in memory, column by column (one vector per CSV column, the
// same names and order as timeseries.csv, the controller's signals last), filled by the
// simulator's LogSink.
#pragma once

#include <string>
#include <vector>

#include "ntrailer/simulator.hpp"

namespace ntrailer::python {

struct Columns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // values[c][row]
};

/// A LogSink target: names the columns for N trailers and appends one row per logged sample.
class ColumnSink {
 public:
  ColumnSink(int trailers, const std::vector<std::string>& signals, std::size_t expected_rows);
  void record(const LogRecord& r);
  Columns take() { return std::move(columns_); }

 private:
  Columns columns_;
};

}  // namespace ntrailer::python
