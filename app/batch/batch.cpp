#include "batch.hpp"

#include <signal.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "ntrailer/error.hpp"
#include "config.hpp"
#include "run_output.hpp"

namespace ntrailer {

std::string json_text(std::string_view raw) {
  if (raw.size() < 2 || raw.front() != '"') return std::string(raw);
  std::string o;
  for (std::size_t i = 1; i + 1 < raw.size(); ++i) {
    if (raw[i] == '\\' && i + 2 < raw.size()) {
      ++i;
      o += raw[i] == 'n' ? '\n' : raw[i];
    } else {
      o += raw[i];
    }
  }
  return o;
}

namespace {
std::string contents(std::ifstream& in) {
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Whether a result file's text holds a field (else the run has not finished).
bool has_fields(std::string_view text) {
  bool any = false;
  for_each_field(text, [&](std::string_view, std::string_view) { any = true; });
  return any;
}
}  // namespace

std::string result_text(const std::filesystem::path& dir) {
  for (const char* name : {"summary.json", "failure.json"})
    if (std::ifstream in(dir / name, std::ios::binary); in) return contents(in);
  return {};
}

void for_each_field(std::string_view text, const std::function<void(std::string_view, std::string_view)>& f) {
  // The files are written by ntrailer itself: one "key": value per line.
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    const std::string_view line = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    const auto q1 = line.find('"');
    const auto q2 = q1 == line.npos ? q1 : line.find('"', q1 + 1);
    const auto colon = q2 == line.npos ? q2 : line.find(':', q2);
    if (colon == line.npos) continue;
    std::string_view value = line.substr(colon + 1);
    while (!value.empty() && (value.back() == ',' || value.back() == ' ' || value.back() == '\r')) value.remove_suffix(1);
    while (!value.empty() && value.front() == ' ') value.remove_prefix(1);
    f(line.substr(q1 + 1, q2 - q1 - 1), value);
  }
}

SummaryFields read_result(const std::filesystem::path& dir) {
  SummaryFields f;
  for_each_field(result_text(dir), [&](std::string_view key, std::string_view value) { f[std::string(key)] = value; });
  return f;
}

std::string status_class(const std::string& s) {
  for (const char* c : {"ok", "jack-knife", "diverged", "non-finite", "plugin error", "crashed", "invalid input"})
    if (s.rfind(c, 0) == 0) return c;
  return "error";
}

double quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return std::nan("");
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - i) * (v[i + 1] - v[i]);
}

namespace {

/// The first "error: ..." line of a run's stderr (the reason), else its last line.
std::string reason_line(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("error: ", 0) == 0 || line.rfind("internal error: ", 0) == 0) return line;
    if (!line.empty()) last = line;
  }
  return last;
}

void write_failure(const BatchRun& r, const std::string& status) {
  std::string esc;
  for (char c : status) {
    if (c == '"' || c == '\\') esc += '\\';
    esc += c == '\n' ? ' ' : c;
  }
  write_atomically(r.out / "failure.json", "{\n  \"status\": \"" + esc + "\"\n}\n");
}

bool write_all(int fd, std::string_view s) {
  while (!s.empty()) {
    const ssize_t n = ::write(fd, s.data(), s.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    s.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

class Progress {
 public:
  Progress(std::size_t total, bool enabled, std::string label)
      : total_(total), enabled_(enabled), tty_(isatty(STDERR_FILENO)), label_(std::move(label)),
        t0_(std::chrono::steady_clock::now()), last_(t0_) {}
  void update(std::size_t done, bool final = false) {
    if (!enabled_ || total_ == 0) return;
    const auto now = std::chrono::steady_clock::now();
    const double el = std::chrono::duration<double>(now - t0_).count();
    const double eta = done ? el / done * (total_ - done) : 0.0;
    if (tty_) {
      const int width = 30, fill = static_cast<int>(width * done / total_);
      std::fprintf(stderr, "\r%s [%s%s] %zu/%zu %5.1f%% elapsed %s ETA %s ", label_.c_str(),
                   std::string(fill, '#').c_str(), std::string(width - fill, '.').c_str(), done, total_,
                   100.0 * done / total_, clock(el).c_str(), clock(eta).c_str());
      if (final) std::fputc('\n', stderr);
    } else if (final || std::chrono::duration<double>(now - last_).count() >= 10.0) {
      std::fprintf(stderr, "%s: %zu/%zu done (%.1f%%), elapsed %s, ETA %s\n", label_.c_str(), done, total_,
                   100.0 * done / total_, clock(el).c_str(), clock(eta).c_str());
      last_ = now;
    }
    std::fflush(stderr);
  }

 private:
  static std::string clock(double s) {
    const long t = std::lround(s);
    char b[32];
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    return b;
  }
  std::size_t total_;
  bool enabled_, tty_;
  std::string label_;
  std::chrono::steady_clock::time_point t0_, last_;
};

/// What a run was asked to do; a finished run is reused only for the same request.
std::string request_of(const BatchRun& r, const BatchOptions& o) {
  std::string s = "config " + std::filesystem::absolute(r.config).lexically_normal().string() + "\n";
  for (const auto& x : r.sets) s += "set " + x + "\n";
  for (const auto& p : o.plugin_paths) s += "plugin-path " + p + "\n";
  return s;
}
std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return contents(in);
}

/// One run inside a worker process: stderr goes to the run's stderr.log; the result is the run's
/// summary.json, or failure.json with the reason when the input is refused or the run throws.
/// Returns the text of that result file.
std::string run_in_worker(const BatchRun& r, const BatchOptions& o, PluginRegistry& registry) {
  std::filesystem::create_directories(r.out);
  write_atomically(r.out / "request.txt", request_of(r, o));
  const int fd = ::open((r.out / "stderr.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
  }
  try {
    const Config c = load_config(r.config, r.sets, {o.plugin_paths.begin(), o.plugin_paths.end()}, &registry);
    const RunSetup setup = instantiate(c);
    run_to_folder(c, setup, r.out);
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    write_failure(r, std::string("invalid input: error: ") + e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    write_failure(r, std::string("error: ") + e.what());
  }
  std::string result = result_text(r.out);
  if (!has_fields(result)) {
    write_failure(r, "error: the run wrote no result: " + reason_line(r.out / "stderr.log"));
    result = result_text(r.out);
  }
  std::fflush(stderr);
  return result;
}

/// A forked worker: reads run indices from `in`, runs them, answers each on `out` with
/// "INDEX LENGTH\n" and the LENGTH bytes of the run's result file, so the batch process need not
/// read the file again. It dies with the batch process (PR_SET_PDEATHSIG), so a killed batch
/// leaves no stray runs.
struct Worker {
  pid_t pid = -1;
  int to = -1, from = -1;   // parent's ends of the two pipes
  long current = -1;        // index (in runs) of the run it is on, −1 when idle
  std::string received;     // the answer read so far
};

/// Takes the result text of a complete answer to run `index` off the front of `received`.
std::optional<std::string> take_answer(std::string& received, long index) {
  const std::size_t nl = received.find('\n');
  if (nl == std::string::npos) return std::nullopt;
  const char* const end = received.data() + nl;
  long got = -1;
  std::size_t length = 0;
  const auto a = std::from_chars(received.data(), end, got);
  if (a.ec != std::errc() || got != index || a.ptr == end || *a.ptr != ' ' ||
      std::from_chars(a.ptr + 1, end, length).ec != std::errc())
    throw std::runtime_error("batch: unexpected answer from a worker");
  if (received.size() < nl + 1 + length) return std::nullopt;
  received.erase(0, nl + 1);
  std::string text;
  if (received.size() == length) text.swap(received);  // the usual case: nothing more was sent
  else text = received.substr(0, length), received.erase(0, length);
  return text;
}

Worker start_worker(const std::vector<BatchRun>& runs, const BatchOptions& o, std::vector<Worker>& others) {
  int down[2], up[2];
  if (::pipe(down) != 0 || ::pipe(up) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);
    for (const Worker& w : others) {  // not the other workers' pipes
      ::close(w.to);
      ::close(w.from);
    }
    ::close(down[1]);
    ::close(up[0]);
    const int devnull = ::open("/dev/null", O_RDWR);
    ::dup2(devnull, STDIN_FILENO);
    ::dup2(devnull, STDOUT_FILENO);
    FILE* in = ::fdopen(down[0], "r");
    PluginRegistry registry({o.plugin_paths.begin(), o.plugin_paths.end()});  // plugins stay loaded across runs
    long index;
    while (std::fscanf(in, "%ld", &index) == 1) {
      const std::string result = run_in_worker(runs[index], o, registry);
      if (!write_all(up[1], std::to_string(index) + " " + std::to_string(result.size()) + "\n" + result)) break;
    }
    ::_exit(0);
  }
  ::close(down[0]);
  ::close(up[1]);
  return {pid, down[1], up[0], -1, {}};
}

}  // namespace


std::size_t run_batch(const std::vector<BatchRun>& runs, const BatchOptions& o, std::vector<std::string>* results) {
  ::signal(SIGPIPE, SIG_IGN);  // a worker that died is noticed on its pipe, not by a signal
  std::vector<std::string> texts(runs.size());  // of the runs' result files
  std::vector<std::size_t> todo;  // indices into runs
  std::filesystem::path folder;   // the parent folder of the last run checked, and whether it exists:
  bool folder_exists = false;     // a fresh batch needs no look into each run's folder
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const BatchRun& r = runs[i];
    if (const auto p = r.out.has_parent_path() ? r.out.parent_path() : "."; p != folder) {
      std::error_code ec;
      folder_exists = std::filesystem::exists(folder = p, ec) || ec;  // on doubt, look
    }
    if (folder_exists) texts[i] = result_text(r.out);
    if (has_fields(texts[i])) {
      if (slurp(r.out / "request.txt") == request_of(r, o)) continue;  // finished, same request: resume skips it
      if (!o.rerun_changed)
        throw InputError(r.out.string() + " holds a finished run of a different request (config, --set or plugin "
                         "paths changed); use another --out or remove the folder");
      for (const char* f : {"summary.json", "failure.json"}) std::filesystem::remove(r.out / f);
    }
    texts[i].clear();  // to be run
    todo.push_back(i);
  }
  const std::size_t finished_before = runs.size() - todo.size();
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  Progress progress(runs.size(), o.progress, o.label);
  if (finished_before && o.progress)
    std::fprintf(stderr, "%s: %zu of %zu runs already finished, resuming\n", o.label.c_str(), finished_before,
                 runs.size());
  std::vector<Worker> workers;
  std::size_t next = 0, done = finished_before;
  progress.update(done);
  auto assign = [&](Worker& w) {
    if (next >= todo.size()) return;
    w.current = static_cast<long>(todo[next++]);
    if (!write_all(w.to, std::to_string(w.current) + "\n")) w.current = -1;  // noticed as a dead worker below
  };
  auto retire = [&](std::size_t k) {  // close a worker and reap it; a run it died on gets a failure
    Worker& w = workers[k];
    ::close(w.to);
    ::close(w.from);
    int status = 0;
    ::waitpid(w.pid, &status, 0);
    if (w.current >= 0) {
      const BatchRun& r = runs[w.current];
      if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        write_failure(r, std::string("crashed: signal ") + std::to_string(sig) + " (" + sigabbrev_np(sig) + ")");
      } else {
        write_failure(r, "error: the run's process ended (exit " + std::to_string(WEXITSTATUS(status)) + "): " +
                             reason_line(r.out / "stderr.log"));
      }
      texts[w.current] = result_text(r.out);  // summary.json if the run got that far
      progress.update(++done);
    }
    workers.erase(workers.begin() + static_cast<long>(k));
  };
  const std::size_t n_workers = std::min<std::size_t>(jobs, todo.size());
  while (workers.size() < n_workers) {
    workers.push_back(start_worker(runs, o, workers));
    assign(workers.back());
  }
  std::vector<pollfd> fds;
  while (!workers.empty()) {
    fds.clear();
    for (const Worker& w : workers) fds.push_back({w.from, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    }
    for (std::size_t k = workers.size(); k-- > 0;) {
      if (!fds[k].revents) continue;
      Worker& w = workers[k];
      char buf[8192];
      const ssize_t n = ::read(w.from, buf, sizeof buf);
      if (n <= 0) {  // the worker is gone: crashed on its run (a plugin's segfault, abort, ...)
        retire(k);
        if (next < todo.size()) {
          workers.push_back(start_worker(runs, o, workers));
          assign(workers.back());
        }
        continue;
      }
      w.received.append(buf, static_cast<std::size_t>(n));
      auto result = take_answer(w.received, w.current);
      if (!result) continue;
      // One answer per assignment: the worker is idle again.
      texts[w.current] = std::move(*result);
      w.current = -1;
      progress.update(++done);
      assign(w);
      if (w.current < 0) retire(k);  // nothing left for it
    }
  }
  progress.update(done, true);
  if (results) *results = std::move(texts);
  return todo.size();
}

}  // namespace ntrailer
