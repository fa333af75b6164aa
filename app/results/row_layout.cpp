#include "row_layout.hpp"

#include <limits>

namespace ntrailer {

void RowLayout::append(const LogRecord& r, std::vector<double>& b) const {
  b.insert(b.end(), {r.tau, r.t, r.sampled ? 1.0 : 0.0});
  b.insert(b.end(), r.q.begin(), r.q.end());
  b.insert(b.end(), {r.ref.theta, r.ref.x, r.ref.y});
  if (r.beta_t.size() == N_) b.insert(b.end(), r.beta_t.begin(), r.beta_t.end());
  else b.insert(b.end(), N_, std::numeric_limits<double>::quiet_NaN());  // LogBetaT::BySink: filled later
  b.insert(b.end(), {r.e.theta, r.e.x, r.e.y, r.omega0, r.v0});
  b.insert(b.end(), r.beta_d.begin(), r.beta_d.end());
  if (commanded_) b.insert(b.end(), {r.commanded->omega0, r.commanded->v0});
  if (clock_) b.insert(b.end(), {r.clock->tau, r.clock->s});
  b.insert(b.end(), r.signals.begin(), r.signals.end());
}

LogRecord RowLayout::view(std::span<const double> row) const {
  const double* p = row.data();
  auto take = [&](std::size_t n) {
    const std::span<const double> s(p, n);
    p += n;
    return s;
  };
  LogRecord r{};
  r.tau = *p++;
  r.t = *p++;
  r.sampled = *p++ != 0.0;
  r.q = take(N_ + 3);
  r.ref = {p[0], p[1], p[2]};
  p += 3;
  r.beta_t = take(N_);
  r.e = {p[0], p[1], p[2]};
  r.omega0 = p[3];
  r.v0 = p[4];
  p += 5;
  r.beta_d = take(N_);
  if (commanded_) r.commanded = ControlOutput{p[0], p[1]}, p += 2;
  if (clock_) r.clock = LogRecord::Clock{p[0], p[1]}, p += 2;
  r.signals = take(signals_);
  return r;
}

}  // namespace ntrailer
