#include "columns.hpp"

#include <cmath>

namespace ntrailer::python {

// The column names of timeseries.csv (RunOutput's header), in its order, the signals last.
ColumnSink::ColumnSink(int trailers, const std::vector<std::string>& signals, std::size_t expected_rows) {
  auto& n = columns_.names;
  const auto indexed = [&](const std::string& stem) {
    for (int i = 1; i <= trailers; ++i) n.push_back(stem + std::to_string(i));
  };
  n.push_back("t");
  indexed("beta_");
  n.insert(n.end(), {"theta_N", "x_N", "y_N", "theta_t", "x_t", "y_t"});
  indexed("beta_t_");
  n.insert(n.end(), {"e_theta", "e_x", "e_y", "e_norm", "omega_0", "v_0"});
  indexed("beta_d_");
  n.insert(n.end(), signals.begin(), signals.end());  // e.g. tracker.theta_a
  columns_.values.resize(n.size());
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
