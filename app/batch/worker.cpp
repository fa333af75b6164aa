#include "worker.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ntrailer/error.hpp"
#include "lane_groups.hpp"
#include "result_cells.hpp"
#include "resume_key.hpp"
#include "run_output.hpp"
#include "summary_schema.hpp"
#include "timeline.hpp"
#include "yaml_view.hpp"

namespace ntrailer {

bool write_all(int fd, std::string_view s) {
  while (!s.empty()) {
    const ssize_t n = ::write(fd, s.data(), s.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    s.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

std::string reason_line(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("error: ", 0) == 0 || line.rfind("internal error: ", 0) == 0) return line;
    if (!line.empty()) last = line;
  }
  return last;
}

std::filesystem::path worker_log(const BatchOptions& o, pid_t pid) {
  return o.scratch / ("worker-" + std::to_string(pid) + ".log");
}

std::optional<WorkerMessage> take_message(std::string_view received, std::size_t& at) {
  const std::string_view rest = received.substr(at);
  const std::size_t nl = rest.find('\n');
  if (nl == std::string_view::npos) return std::nullopt;
  const char* const end = rest.data() + nl;
  WorkerMessage m{rest[0], -1, {}};
  std::size_t length = 0;
  const auto a = std::from_chars(rest.data() + std::min<std::size_t>(2, nl), end, m.index);
  if (nl < 2 || rest[1] != ' ' || a.ec != std::errc() || a.ptr == end || *a.ptr != ' ' ||
      std::from_chars(a.ptr + 1, end, length).ec != std::errc())
    throw std::runtime_error("batch: unexpected answer from a worker");
  if (rest.size() < nl + 1 + length) return std::nullopt;
  m.payload = rest.substr(nl + 1, length);
  at += nl + 1 + length;
  return m;
}

double kill_after(double run_timeout) {
  if (!core_has_time_limit<SimulationOptions>() || run_timeout <= 0) return run_timeout;
  return run_timeout + std::max(2.0, 0.1 * run_timeout);
}

namespace {

/// Hands --run-timeout to the run as simulation.wall_time_limit when the core has that limit; set
/// after the resume key is taken, so changing --run-timeout does not rerun finished runs.
template <class Options>
void limit_wall_time(Options& o, double run_timeout) {
  if constexpr (core_has_time_limit<Options>())
    if (run_timeout > 0) o.wall_time_limit = run_timeout;
}

void send(int fd, char type, long index, const std::string& payload) {
  if (!write_all(fd, std::string(1, type) + " " + std::to_string(index) + " " + std::to_string(payload.size()) + "\n" +
                         payload))
    ::_exit(0);  // the batch process is gone
}

/// Points stderr at `file` (truncated): the run's own stderr.
void redirect_stderr(const std::filesystem::path& file) {
  std::fflush(stderr);
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return;
  ::dup2(fd, STDERR_FILENO);
  ::close(fd);
}

/// The run's stderr in the worker's log, emptied for each run (opened once, then cut back only
/// when the previous run wrote something: most runs write nothing, and an open with O_TRUNC per
/// run was 2 % of a sweep of short runs).
void restart_worker_log(const std::filesystem::path& file, bool& opened) {
  std::fflush(stderr);
  if (!opened) {
    redirect_stderr(file);
    opened = true;
    return;
  }
  if (::lseek(STDERR_FILENO, 0, SEEK_CUR) > 0 && ::ftruncate(STDERR_FILENO, 0) == 0) ::lseek(STDERR_FILENO, 0, SEEK_SET);
}

nlohmann::ordered_json refused(const InputError& e) {
  std::fprintf(stderr, "error: %s\n", e.what());
  return failure_object(std::string("invalid input: error: ") + e.what(), kInvalidInput);
}
nlohmann::ordered_json failed(const std::exception& e) {
  std::fprintf(stderr, "internal error: %s\n", e.what());
  return failure_object(std::string("error: ") + e.what(), kError);
}

/// Simulates a loaded config: summary.json's object, or a failure object.
nlohmann::ordered_json simulate_run(const Config& c, const BatchRun& r, const BatchOptions& o) {
  try {
    const RunSetup setup = instantiate(c);
    const RunSummary s = o.keep_runs ? run_to_folder(c, setup, r.out, writer_thread(c, false)) : simulate(setup.loop());
    return summary_object(s, c.name);
  } catch (const InputError& e) {
    return refused(e);
  } catch (const std::exception& e) {
    return failed(e);
  }
}

/// What a worker keeps between its runs: the plugins, loaded once, and the last config file it
/// read, parsed once (a sweep's runs all override the same base; parsed again after 10,000 runs
/// that added keys to it, to bound its memory).
struct Kept {
  PluginRegistry registry;
  std::unique_ptr<ParsedYaml> base;
  ReadCache read;  // the last run's keys: a run that changes only leaves reads just those again
  bool log_opened = false;  // stderr points at the worker's log (runs without a folder)

  const ParsedYaml& parsed(const std::filesystem::path& file) {
    if (!base || base->file() != file.string() || base->added() > 10000) {
      base.reset();
      base = std::make_unique<ParsedYaml>(file.string());
    }
    return *base;
  }
};

/// A run loaded inside the worker: its config (none when it did not load: `result` says why), or
/// kept (the stored key is still right; answered with S).
struct Loaded {
  std::optional<Config> config;
  nlohmann::ordered_json result;
  bool kept = false;
};

/// Loads a run and sends its K (or S) on `up`.
Loaded load_run(long index, const BatchRun& r, const BatchOptions& o, Kept& kept, const std::string& stored, int up) {
  Loaded run;
  std::string key;
  try {
    std::string tree;
    run.config.emplace(load_config(kept.parsed(r.config), r.sets, {o.plugin_paths.begin(), o.plugin_paths.end()},
                                   &kept.registry, [&](const YAML::Node& root) { tree = tree_text(root); }, &kept.read));
    key = resume_key(*run.config, tree, r, o);
  } catch (const InputError& e) {
    run.result = refused(e);
  } catch (const std::exception& e) {
    run.result = failed(e);
  }
  if (!run.config) key = refused_key(r, o);
  timeline_mark("loaded", index);
  if (key == stored) {
    send(up, 'S', index, "");
    run.kept = true;
    return run;
  }
  send(up, 'K', index, key);
  if (run.config) limit_wall_time(run.config->simulation, o.run_timeout);
  return run;
}

/// A result as its row's cells and their runs.csv text (C, result_cells.hpp: no JSON text written
/// here nor parsed by the batch process, and the formatting done here, in parallel); as
/// summary.json's object (R) only when the batch process writes a failure.json.
/// The run's notices go first, each as an N.
void send_result(long index, const nlohmann::ordered_json& result, const BatchOptions& o, int up) {
  std::fflush(stderr);
  if (const auto n = result.find("notices"); n != result.end() && n->is_array())  // the batch prints each once
    for (const auto& text : *n) send(up, 'N', index, std::string("note: ").append(text.get_ref<const std::string&>()));
  if (o.keep_runs && !simulated(result.value("termination", std::string(kError))))
    send(up, 'R', index, result.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  else
    send(up, 'C', index, encode_result(result_cells(result)));
}

/// One run inside the worker, answered on `up`.
void run_one(long index, const BatchRun& r, const BatchOptions& o, Kept& kept, const std::string& stored, int up) {
  if (o.keep_runs) std::filesystem::create_directories(r.out);
  if (o.keep_runs) redirect_stderr(r.out / "stderr.log");
  else restart_worker_log(worker_log(o, ::getpid()), kept.log_opened);
  timeline_mark("run", index);
  Loaded run = load_run(index, r, o, kept, stored, up);
  if (run.kept) return;
  send_result(index, run.config ? simulate_run(*run.config, r, o) : run.result, o, up);
  timeline_mark("ran", index);
}

/// A group of runs of one shape (lane_groups.hpp), in the lanes of one simulation when they can;
/// else one by one, with a notice (N) that says why. Every K or S first, then the Rs.
void run_group(const std::vector<std::pair<long, std::string>>& group, const std::vector<BatchRun>& runs,
               const BatchOptions& o, Kept& kept, int up) {
  restart_worker_log(worker_log(o, ::getpid()), kept.log_opened);
  std::vector<std::pair<long, Loaded>> todo;
  for (const auto& [index, stored] : group)
    if (Loaded run = load_run(index, runs[index], o, kept, stored, up); !run.kept) todo.emplace_back(index, std::move(run));
  std::vector<Config> configs;
  for (const auto& [index, run] : todo)
    if (run.config) configs.push_back(*run.config);
  std::string notice;
  std::vector<nlohmann::ordered_json> lanes;
  if (configs.size() > 1) lanes = simulate_in_lanes(configs, notice);
  if (!notice.empty()) send(up, 'N', todo.front().first, notice);
  std::size_t next = 0;
  for (const auto& [index, run] : todo) {
    if (!run.config) send_result(index, run.result, o, up);
    else if (!lanes.empty()) send_result(index, lanes[next++], o, up);
    else send_result(index, simulate_run(*run.config, runs[index], o), o, up);
  }
}

/// Reads one request line: the runs to do and their stored keys ("" for "-"); false at the end.
bool read_request(FILE* in, std::vector<std::pair<long, std::string>>& group) {
  char* line = nullptr;
  std::size_t capacity = 0;
  const ssize_t n = ::getline(&line, &capacity, in);
  group.clear();
  if (n > 0) {
    std::istringstream is(std::string(line, static_cast<std::size_t>(n)));
    long index;
    std::string stored;
    while (is >> index >> stored) group.emplace_back(index, stored == "-" ? std::string() : stored);
  }
  std::free(line);
  return !group.empty();
}

/// Closes every file the batch process had open except stdin/out/err and `keep`: the other
/// workers' pipes, the database, and the output folder's lock (which must end with the batch
/// process, not live on in a worker).
void close_inherited(std::initializer_list<int> keep) {
  std::vector<int> fds;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) fds.push_back(std::stoi(e.path().filename()));
  for (int fd : fds)
    if (fd > 2 && std::find(keep.begin(), keep.end(), fd) == keep.end()) ::close(fd);
}

}  // namespace

Worker start_worker(const std::vector<BatchRun>& runs, const BatchOptions& o) {
  int down[2], up[2];
  if (::pipe(down) != 0 || ::pipe(up) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);
    close_inherited({down[0], up[1]});
    timeline_mark("worker");
    const int devnull = ::open("/dev/null", O_RDWR);
    ::dup2(devnull, STDIN_FILENO);
    ::dup2(devnull, STDOUT_FILENO);
    FILE* in = ::fdopen(down[0], "r");
    Kept kept{PluginRegistry({o.plugin_paths.begin(), o.plugin_paths.end()}), nullptr, {}, false};
    std::vector<std::pair<long, std::string>> group;
    timeline_mark("worker ready");
    while (read_request(in, group))
      if (group.size() == 1) run_one(group[0].first, runs[group[0].first], o, kept, group[0].second, up[1]);
      else run_group(group, runs, o, kept, up[1]);
    timeline_cpu();
    ::_exit(0);
  }
  timeline_mark("forked");  // (the fork's own cost, in the batch process)
  ::close(down[0]);
  ::close(up[1]);
  Worker w;
  w.pid = pid;
  w.to = down[1];
  w.from = up[0];
  return w;
}

}  // namespace ntrailer
