#include "run_output.hpp"

#include <cmath>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "ntrailer/error.hpp"
#include "ntrailer/shortest.hpp"

namespace ntrailer {

void write_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path tmp = file.string() + ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

namespace {
std::string num(double x) {
  return std::isfinite(x) ? shortest(x) : "null";
}
std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') { o += "\\n"; continue; }
    o += c;
  }
  return o + "\"";
}
}  // namespace

std::string summary_json(const RunSummary& s, const std::string& name) {
  std::ostringstream o;
  o << "{\n";
  o << "  \"name\": " << quoted(name) << ",\n";
  o << "  \"status\": " << quoted(s.status) << ",\n";
  o << "  \"t_end\": " << num(s.t_end) << ",\n";
  o << "  \"e_norm_final\": " << num(s.e_norm_final) << ",\n";
  o << "  \"e_norm_tail_max\": " << (s.e_norm_tail_max ? num(*s.e_norm_tail_max) : "null") << ",\n";
  o << "  \"e_beta_norm_final\": " << num(s.e_beta_norm_final) << ",\n";
  o << "  \"beta_final\": [";
  for (std::size_t i = 0; i < s.beta_final.size(); ++i) o << (i ? ", " : "") << num(s.beta_final[i]);
  o << "],\n";
  o << "  \"max_abs_beta\": " << num(s.max_abs_beta) << ",\n";
  o << "  \"settle_time_1e-2\": " << (s.settle_time_1e2 ? num(*s.settle_time_1e2) : "null") << ",\n";
  o << "  \"e_norm_integral\": " << num(s.e_norm_integral) << ",\n";
  o << "  \"max_abs_omega0\": " << num(s.max_abs_omega0) << ",\n";
  o << "  \"max_abs_v0\": " << num(s.max_abs_v0) << ",\n";
  o << "  \"steps\": " << s.steps << ",\n";
  o << "  \"wall_s\": " << num(s.wall_s) << "\n";
  o << "}\n";
  return o.str();
}

RunOutput::RunOutput(std::filesystem::path dir, int trailers, const std::string& resolved_config,
                     const std::vector<std::string>& signals)
    : dir_(std::move(dir)), N_(trailers) {
  std::filesystem::create_directories(dir_);
  // Remove what a previous run left, summary first: no stale file may look like this run's result.
  for (const char* f : {"summary.json", "timeseries.csv", "config.yaml"}) std::filesystem::remove(dir_ / f);
  write_atomically(dir_ / "config.yaml", resolved_config);
  const std::filesystem::path partial = dir_ / "timeseries.csv.partial";
  csv_ = std::fopen(partial.c_str(), "w");
  if (!csv_) throw std::runtime_error("cannot write " + partial.string());
  std::string h = "t";
  for (int i = 1; i <= N_; ++i) h += ",beta_" + std::to_string(i);
  h += ",theta_N,x_N,y_N,theta_t,x_t,y_t";
  for (int i = 1; i <= N_; ++i) h += ",beta_t_" + std::to_string(i);
  h += ",e_theta,e_x,e_y,e_norm,omega_0,v_0";
  for (int i = 1; i <= N_; ++i) h += ",beta_d_" + std::to_string(i);
  for (const std::string& s : signals) h += "," + s;  // the controller's signals, appended
  std::fprintf(csv_, "%s\n", h.c_str());
}

RunOutput::~RunOutput() {
  if (csv_) std::fclose(csv_);  // left as .partial: the run did not finish
}

void RunOutput::record(const LogRecord& r) {
  std::FILE* f = csv_;
  std::fprintf(f, "%.17g", r.t);
  for (double x : r.q) std::fprintf(f, ",%.17g", x);
  std::fprintf(f, ",%.17g,%.17g,%.17g", r.ref.theta, r.ref.x, r.ref.y);
  for (double x : r.beta_t) std::fprintf(f, ",%.17g", x);
  const double en = std::sqrt(r.e.theta * r.e.theta + r.e.x * r.e.x + r.e.y * r.e.y);
  std::fprintf(f, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", r.e.theta, r.e.x, r.e.y, en, r.omega0, r.v0);
  for (double x : r.beta_d) std::fprintf(f, ",%.17g", x);
  for (double x : r.signals) std::fprintf(f, ",%.17g", x);
  std::fputc('\n', f);
}

void RunOutput::finish(const RunSummary& s, const std::string& name) {
  if (std::fclose(csv_) != 0) throw std::runtime_error("cannot write the time series in " + dir_.string());
  csv_ = nullptr;
  std::filesystem::rename(dir_ / "timeseries.csv.partial", dir_ / "timeseries.csv");
  write_atomically(dir_ / "summary.json", summary_json(s, name));
}

RunSummary run_to_folder(const Config& c, const RunSetup& setup, const std::filesystem::path& out) {
  RunOutput writer(out, c.trailers(), to_yaml(c), setup.active().signal_names());
  const RunSummary s = simulate(setup.loop(), [&](const LogRecord& r) { writer.record(r); });
  writer.finish(s, c.name);
  return s;
}

}  // namespace ntrailer
