// A logged sample (LogRecord, whose spans point into the loop's state) copied into a flat row of
// doubles that owns its values, and read back as a LogRecord whose spans point into the row: how
// the rows of timeseries.csv travel to the output thread (row_thread.hpp) in blocks. The row:
//   τ, t, sampled (1 or 0: LogRecord::sampled), q (N+3), q̄_t (3), β_t (N, a slot the output thread fills), ē (3), ω_0, v_0, β_d (N),
//   [ω_0 cmd, v_0 cmd], [τ, s of the clock], the controller's signals.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "ntrailer/loop_observers.hpp"

namespace ntrailer {

class RowLayout {
 public:
  RowLayout(int trailers, std::size_t signals, bool commanded, bool clock)
      : N_(static_cast<std::size_t>(trailers)), signals_(signals), commanded_(commanded), clock_(clock) {}
  /// Doubles per row.
  std::size_t width() const { return 3 + (N_ + 3) + 3 + N_ + 5 + N_ + (commanded_ ? 2 : 0) + (clock_ ? 2 : 0) + signals_; }
  /// Appends r's values (its β_t, when given, into the slot) to `block`.
  void append(const LogRecord& r, std::vector<double>& block) const;
  /// The row at `row` (width() doubles) as a record; beta_t() is its β_t slot.
  LogRecord view(std::span<const double> row) const;
  std::span<double> beta_t(std::span<double> row) const { return row.subspan(beta_t_at(), N_); }
  /// τ of the row.
  static double tau(std::span<const double> row) { return row[0]; }

 private:
  std::size_t beta_t_at() const { return 3 + (N_ + 3) + 3; }

  std::size_t N_, signals_;
  bool commanded_, clock_;
};

}  // namespace ntrailer
