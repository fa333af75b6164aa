#include "columns.hpp"

#include <cmath>

#include "run_output.hpp"

namespace ntrailer::python {

ColumnSink::ColumnSink(int trailers, const std::vector<std::string>& signals, std::size_t expected_rows) {
  columns_.names = timeseries_columns(trailers, signals);  // timeseries.csv's header, signals last
  columns_.values.resize(columns_.names.size());
  for (auto& c : columns_.values) c.reserve(expected_rows);
}

void ColumnSink::record(const LogRecord& r) {
  auto col = columns_.values.begin();
  const auto put = [&](double x) { (col++)->push_back(x); };
  put(r.t);
  for (double x : r.q) put(x);
  put(r.ref.theta), put(r.ref.x), put(r.ref.y);
  for (double x : r.beta_t) put(x);
  const double en = std::sqrt(r.e.theta * r.e.theta + r.e.x * r.e.x + r.e.y * r.e.y);  // as RunOutput::record
  put(r.e.theta), put(r.e.x), put(r.e.y), put(en), put(r.omega0), put(r.v0);
  for (double x : r.beta_d) put(x);
  for (double x : r.signals) put(x);
}

}  // namespace ntrailer::python
