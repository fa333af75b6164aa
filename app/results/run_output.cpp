#include "run_output.hpp"

#include <cmath>
#include <thread>

namespace ntrailer {

std::vector<std::string> timeseries_columns(int N, const std::vector<std::string>& signals, bool commanded,
                                            bool clock) {
  std::vector<std::string> h{"t"};
  for (int i = 1; i <= N; ++i) h.push_back("beta_" + std::to_string(i));
  for (const char* c : {"theta_N", "x_N", "y_N", "theta_t", "x_t", "y_t"}) h.emplace_back(c);
  for (int i = 1; i <= N; ++i) h.push_back("beta_t_" + std::to_string(i));
  for (const char* c : {"e_theta", "e_x", "e_y", "e_norm", "omega_0", "v_0"}) h.emplace_back(c);
  for (int i = 1; i <= N; ++i) h.push_back("beta_d_" + std::to_string(i));
  if (commanded) h.insert(h.end(), {"omega_0_cmd", "v_0_cmd"});  // plant.actuator: the controller's command
  if (clock) h.insert(h.end(), {"tau", "s"});  // plant.actuator.governor: the reference clock τ_k, s_k
  h.insert(h.end(), signals.begin(), signals.end());  // the controller's signals, appended
  return h;
}

void write_timeseries_row(CsvWriter& f, const LogRecord& r) {
  const double en = std::sqrt(r.e.theta * r.e.theta + r.e.x * r.e.x + r.e.y * r.e.y);
  const double ref[3] = {r.ref.theta, r.ref.x, r.ref.y};
  const double errors[6] = {r.e.theta, r.e.x, r.e.y, en, r.omega0, r.v0};
  f.number(r.t).numbers(r.q).numbers(ref).numbers(r.beta_t).numbers(errors).numbers(r.beta_d);
  if (r.commanded) f.number(r.commanded->omega0).number(r.commanded->v0);
  if (r.clock) f.number(r.clock->tau).number(r.clock->s);
  f.numbers(r.signals).end_row();
}

RunOutput::RunOutput(std::filesystem::path dir, int trailers, const std::string& resolved_config,
                     const std::vector<std::string>& signals, bool commanded, bool clock)
    : dir_(std::move(dir)), lock_(dir_), signals_(signals.size()), commanded_(commanded), clock_(clock) {
  // Remove what a previous run left, summary first: no stale file may look like this run's result.
  for (const char* f : {"summary.json", "timeseries.csv", "config.yaml"}) std::filesystem::remove(dir_ / f);
  write_atomically(dir_ / "config.yaml", resolved_config);
  csv_ = std::make_unique<CsvWriter>(dir_ / "timeseries.csv.partial");
  csv_->row(timeseries_columns(trailers, signals, commanded, clock));
}

void RunOutput::write_on_thread(const Reference& ref, const Plant& plant, const std::optional<Footprint>& footprint) {
  rows_ = std::make_unique<RowThread>(*csv_, RowLayout(plant.trailers(), signals_, commanded_, clock_), ref,
                                      plant.lengths(), 256, 8, &plant, footprint);
}

void RunOutput::record(const LogRecord& r) {
  if (rows_) rows_->record(r);
  else write_timeseries_row(*csv_, r);
}

RunSummary RunOutput::finish(RunSummary s, const std::string& name) {
  if (rows_) {
    rows_->close();
    s.off_tracking_max = rows_->off_tracking_max();
    s.swept_area = rows_->swept_area();
    s.swept_width_max = rows_->swept_width_max();
  }
  csv_->close();
  std::filesystem::rename(dir_ / "timeseries.csv.partial", dir_ / "timeseries.csv");
  write_atomically(dir_ / "summary.json", summary_json(s, name));
  return s;
}

bool writer_thread(const Config& c, bool single_run) {
  if (c.writer_thread == WriterThread::Auto) return single_run && std::thread::hardware_concurrency() >= 2;
  return c.writer_thread == WriterThread::On;
}

RunSummary run_to_folder(const Config& c, const RunSetup& setup, const std::filesystem::path& out, bool threaded) {
  RunOutput writer(out, c.trailers(), to_yaml(c), setup.active().signal_names(), c.actuator.has_value(),
                   setup.governor.has_value());
  const ClosedLoop loop = setup.loop();
  if (threaded) writer.write_on_thread(loop.reference, loop.plant, loop.footprint);
  const RunSummary s = simulate(loop, [&](const LogRecord& r) { writer.record(r); }, writer.beta_t());
  return writer.finish(s, c.name);
}

}  // namespace ntrailer
