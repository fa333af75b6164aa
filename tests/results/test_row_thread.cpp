// The rows of timeseries.csv on a writer thread (row_thread.hpp, output.writer_thread): the same
// bytes as the synchronous writer (whole runs, and a queue of one small block that makes the loop
// wait), the same summary, and a failure in the thread (a full disk, a throwing reference) ending
// the run with its own message instead of a hang.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <thread>

#include "config.hpp"
#include "fresh_folder.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/path_reference.hpp"
#include "row_thread.hpp"
#include "run_output.hpp"

using namespace ntrailer;

namespace {

std::filesystem::path temp(const std::string& name) { return test::fresh_folder("rows", name); }

std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// An S path from its cruise speed to rest at its end (the held β_t after it).
PathReference s_path() {
  return PathReference({{{{0, 0}, {1, 0.3}, {2, -0.2}, {3.5, 0.4}, {4, 1.5}, {5, 2}}, false}}, {0.3, 0.2, 0.5});
}

/// `n` records every 10 ms from `start` for N = 3 with two signals, the values of the sample index.
struct Records {
  explicit Records(int n, double start = 0.0) : start(start), q(n, std::vector<double>(6)), beta_d(n, std::vector<double>(3)), signals(n, {0, 0}) {
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < 6; ++i) q[k][i] = 0.1 * k + i / 3.0;
      for (int i = 0; i < 3; ++i) beta_d[k][i] = -0.01 * k * (i + 1);
      signals[k] = {k / 7.0, 1e-300 * k};
    }
  }
  LogRecord at(int k, std::span<const double> beta_t = {}) const {
    const double t = start + 0.01 * k;
    LogRecord r{t, q[k], {t, 2 * t, 3 * t}, beta_t, {1e-3 * k, -t, 1.0 / (k + 1)}, 0.5, -t, beta_d[k]};
    r.signals = signals[k];
    r.commanded = ControlOutput{t / 3, -t};
    r.tau = t;
    return r;
  }
  double start;
  std::vector<std::vector<double>> q, beta_d, signals;
};

/// The synchronous rows: β_t computed on the caller's thread, as SampleLog does.
std::string synchronous_rows(const Reference& ref, const std::vector<double>& L, const Records& recs, int n) {
  CsvWriter csv;
  RestingChain chain(ref, L);
  for (int k = 0; k < n; ++k) write_timeseries_row(csv, recs.at(k, chain.beta(recs.at(k).tau)));
  return csv.str();
}

const std::string kSource = NTRAILER_SOURCE_DIR;

/// `ntrailer run` of `config` (with `sets`) into `out`, the rows on a writer thread or not.
RunSummary run(const std::string& config, std::vector<std::string> sets, const std::filesystem::path& out,
               bool threaded) {
  const Config c = load_config(kSource + "/" + config, sets, {});
  return run_to_folder(c, instantiate(c), out, threaded);
}

}  // namespace

// A queue of one block of one or a few rows: the loop waits on the thread at almost every row; the
// path comes to rest halfway, so the thread's chain holds its last moving values as the loop's would.
TEST(RowThread, SmallBlocksWriteTheSynchronousBytes) {
  const PathReference ref = s_path();
  const std::vector<double> L{0.25, 0.25, 0.25};
  const int n = 200;
  const Records recs(n, ref.duration() - 1.0);
  const std::string expected = synchronous_rows(ref, L, recs, n);
  for (std::size_t rows : {1, 7, 256}) {
    CsvWriter csv;
    RowThread thread(csv, RowLayout(3, 2, true, false), ref, L, rows, 1);
    for (int k = 0; k < n; ++k) thread.record(recs.at(k));
    thread.close();
    EXPECT_EQ(csv.str(), expected) << rows << " rows per block";
  }
}

// Whole runs, threaded against synchronous: timeseries.csv byte for byte and the summary's values
// (e_beta_norm_final needs the loop's chain passed at the logged times; the off-tracking, which the
// thread measures from the rows, in the returned summary and in summary.json; so the swept path of
// the runs with a footprint). Sim1 (no actuator, no footprint: the loop computes no segments at
// all), the lane change with the actuator and the
// governor (the command and the clock in the rows; the path ends within the horizon, so β_t is held
// at the end) and the reverse docking past its cusp at 26.2 s (the gear change restarts the traces).
TEST(RowThread, ThreadedRunsWriteTheSynchronousFiles) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> runs{
      {"configs/paper/sim1.yaml", {"horizon=3"}},
      {"configs/scenarios/lane-change-governor.yaml",  // faster, so that the path ends at τ = 10.2 s of t = 14 s
       {"reference.params.speed=0.5", "reference.params.acceleration=0.5", "reference.params.lateral_acceleration=0.5",
        "horizon=14"}},
      {"configs/scenarios/reverse-docking.yaml", {"horizon=30"}}};
  for (const auto& [config, sets] : runs) {
    const auto d = temp("files");
    const RunSummary a = run(config, sets, d / "sync", false), b = run(config, sets, d / "thread", true);
    const std::string rows = slurp(d / "sync" / "timeseries.csv");
    EXPECT_GT(rows.size(), 10000u) << config;
    EXPECT_EQ(rows, slurp(d / "thread" / "timeseries.csv")) << config;
    EXPECT_EQ(slurp(d / "sync" / "config.yaml"), slurp(d / "thread" / "config.yaml")) << config;
    EXPECT_EQ(a.e_norm_final, b.e_norm_final) << config;
    EXPECT_EQ(a.e_beta_norm_final, b.e_beta_norm_final) << config;
    EXPECT_EQ(a.e_norm_integral, b.e_norm_integral) << config;
    ASSERT_TRUE(b.off_tracking_max) << config;
    EXPECT_EQ(a.off_tracking_max, b.off_tracking_max) << config;
    EXPECT_EQ(a.cross_track_max, b.cross_track_max) << config;
    const auto summary = [&](const char* run, const char* key) {
      return nlohmann::json::parse(slurp(d / run / "summary.json")).at(key);
    };
    const auto off_tracking = [&](const char* run) { return summary(run, "off_tracking_max"); };
    EXPECT_EQ(off_tracking("thread"), *b.off_tracking_max) << config;
    EXPECT_EQ(off_tracking("sync"), off_tracking("thread")) << config;
    ASSERT_EQ(a.swept_area.has_value(), config != runs[0].first) << config;  // the scenarios have footprints
    EXPECT_EQ(a.swept_area, b.swept_area) << config;
    EXPECT_EQ(a.swept_width_max, b.swept_width_max) << config;
    for (const char* key : {"swept_area", "swept_width_max"}) EXPECT_EQ(summary("sync", key), summary("thread", key)) << config;
  }
}

// A full disk under the writer thread: the run ends with the write's own message (exit 1 in
// `ntrailer run`, as without the thread), no summary, no time series that looks complete.
TEST(RowThread, FullDiskEndsTheRunWithTheWritersMessage) {
  const auto d = temp("full");
  std::filesystem::create_symlink("/dev/full", d / "timeseries.csv.partial");
  const PathReference ref = s_path();
  const Records recs(2);
  std::string error;
  try {
    RunOutput out(d, 3, "name: x\n", {"a", "b"}, true);
    const StandardNTrailer plant({0.25, 0.25, 0.25});
    out.write_on_thread(ref, plant);
    ASSERT_EQ(out.beta_t(), LogBetaT::BySink);
    for (int i = 0; i < 1000000; ++i) out.record(recs.at(i % 2));
    out.finish(RunSummary{}, "x");
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  EXPECT_EQ(error, "cannot write " + (d / "timeseries.csv.partial").string() + ": No space left on device");
  EXPECT_FALSE(std::filesystem::exists(d / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(d / "timeseries.csv"));
}

namespace {
/// A reference whose motion fails beyond t = 1 s: an exception in the writer thread's β_t.
class FailingReference final : public Reference {
 public:
  Posture<double> posture(double t) const override { return base_.posture(t); }
  ReferenceJets jets(double t, int order) const override { return base_.jets(t, order); }
  void motion(double t, int order, std::span<double> omega, std::span<double> v) const override {
    if (t > 1.0) throw std::domain_error("no motion beyond 1 s");
    base_.motion(t, order, omega, v);
  }
  ReferenceSample<double> sample(double t) const override { return base_.sample(t); }
  double sigma(double t) const override { return base_.sigma(t); }

 private:
  PathReference base_ = s_path();
};
}  // namespace

// Whatever the thread throws reaches the simulation thread (at a later hand-over or at close),
// and rows written before it stay.
TEST(RowThread, AnExceptionInTheThreadReachesTheLoop) {
  const FailingReference ref;
  const Records recs(1000);
  CsvWriter csv;
  std::string error;
  {
    RowThread thread(csv, RowLayout(3, 2, true, false), ref, {0.25, 0.25, 0.25}, 16, 2);
    try {
      for (int k = 0; k < 1000; ++k) thread.record(recs.at(k));
      thread.close();
    } catch (const std::domain_error& e) {
      error = e.what();
    }
  }
  EXPECT_EQ(error, "no motion beyond 1 s");
  EXPECT_EQ(std::count(csv.str().begin(), csv.str().end(), '\n'), 101);  // every row up to t = 1 s
}

// output.writer_thread: auto is on for a single run with two hardware threads, off in batches;
// true and false are written back to config.yaml, auto is not.
TEST(RowThread, TheConfigKeyChoosesTheThread) {
  const std::string sim1 = kSource + "/configs/paper/sim1.yaml";
  const Config automatic = load_config(sim1, {}, {});
  EXPECT_EQ(writer_thread(automatic, true), std::thread::hardware_concurrency() >= 2);
  EXPECT_FALSE(writer_thread(automatic, false));
  EXPECT_EQ(to_yaml(automatic).find("writer_thread"), std::string::npos);
  const Config on = load_config(sim1, {"output.writer_thread=true"}, {});
  EXPECT_TRUE(writer_thread(on, false));
  EXPECT_NE(to_yaml(on).find("writer_thread: true"), std::string::npos) << to_yaml(on);
  const Config off = load_config(sim1, {"output.writer_thread=false"}, {});
  EXPECT_FALSE(writer_thread(off, true));
  EXPECT_THROW(load_config(sim1, {"output.writer_thread=maybe"}, {}), InputError);
}
