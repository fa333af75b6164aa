#include "batch.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <thread>

#include "ntrailer/shortest.hpp"
#include "atomic_file.hpp"
#include "lane_groups.hpp"
#include "progress.hpp"
#include "result_cells.hpp"
#include "summary_schema.hpp"
#include "timeline.hpp"
#include "worker.hpp"

namespace ntrailer {

std::vector<Column> batch_columns(std::vector<Column> own) {
  for (Column& c : schema_columns()) own.push_back(std::move(c));
  own.push_back({kResumeKey, "TEXT"});
  return own;
}

nlohmann::ordered_json failure_object(const std::string& status, const char* termination) {
  nlohmann::ordered_json o;
  o["status"] = status;
  o["termination"] = termination;
  return o;
}

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The parent side of run_batch: hands runs to workers, records their answers in the database.
class Pool {
 public:
  Pool(const std::vector<BatchRun>& runs, const BatchOptions& o, ResultsDb& db)
      : runs_(runs), o_(o), db_(db), progress_(runs.size(), o.progress, o.label) {
    const auto stored = db.text_column(kResumeKey);
    stored_.resize(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (const auto it = stored.find(runs[i].id); it != stored.end()) stored_[i] = it->second;
    groups_ = lane_groups(runs, o.lanes, o.lane_keys);
    if (!o.csv.empty()) db.format_csv_lines();  // each row's runs.csv line formatted during the runs
  }
  BatchCount run();

 private:
  static constexpr double kNapMax = 0.002, kNapMin = 0.00025;  // s (nap_length)
  static constexpr double kAhead = 16;  // groups handed ahead at most (assign)
  void assign(Worker& w);
  void start_next(Worker& w);
  double nap_length() const;
  bool take(std::vector<long>& slot, std::string& request);
  std::size_t groups_left() const { return groups_.size() - next_ + requeued_.size(); }
  bool left() const { return groups_left() > 0; }
  void record(long index, const nlohmann::json& result, const std::string& key);  // + its failure.json
  void record_cells(long index, std::string_view result, const std::string& key);  // result: encode_result
  void on_message(Worker& w, const WorkerMessage& m);
  void retire(std::size_t k);
  void read_from(std::size_t k);
  int poll_timeout_ms();
  void kill_overdue();
  void export_now_and_then(bool final);

  const std::vector<BatchRun>& runs_;
  const BatchOptions& o_;
  ResultsDb& db_;
  std::vector<std::string> stored_;  // resume key per run ("" when none)
  std::vector<std::vector<long>> groups_;  // what one worker is handed at once (lane_groups)
  std::vector<Worker> workers_;
  std::size_t next_ = 0, done_ = 0;  // next_: the next group
  std::vector<std::vector<long>> requeued_;  // groups queued ahead for a worker that died first (next: back)
  std::vector<pid_t> finished_;  // workers that finished their runs, not reaped yet
  const std::size_t schema_columns_ = schema_columns().size();
  BatchCount count_;
  Progress progress_;
  double last_export_ = now_s(), export_cost_ = 0;
  std::set<std::string> notices_;  // printed once each
  bool unexported_ = false;
  long wakeups_ = 0;  // polls that returned (timeline: "wakeups")
  std::vector<char> buffer_ = std::vector<char>(1 << 16);  // a read takes what a nap left in a pipe
};

/// Takes the next group (one given back first) into `slot` and appends its request line to
/// `request`; false when none is left.
bool Pool::take(std::vector<long>& slot, std::string& request) {
  if (!requeued_.empty()) {
    slot = std::move(requeued_.back());
    requeued_.pop_back();
  } else if (next_ < groups_.size()) {
    slot = groups_[next_++];
  } else {
    return false;
  }
  for (std::size_t j = 0; j < slot.size(); ++j) {
    const long i = slot[j];
    if (j) request += ' ';
    request.append(std::to_string(i)).append(" ").append(stored_[i].empty() ? "-" : stored_[i]);
  }
  request += '\n';
  timeline_mark("assign", slot.front());
  return true;
}

/// The next group of `w` becomes current: its first queued one, else none (assign hands one).
void Pool::start_next(Worker& w) {
  w.keys.clear();
  w.current.clear();
  if (w.queued.empty()) return;
  w.current = std::move(w.queued.front());
  w.queued.pop_front();
  w.started = now_s();
}

// A worker whose groups take under 50 ms (the round trip through the batch process, ~0.1 ms, is
// then a share worth hiding) is handed groups ahead: enough for three times the batch process's nap
// (kNapMax), at most kAhead, and no more than every worker can have of what is left (the tail is
// still shared out evenly); longer runs are handed one at a time, so none waits behind a long run.
void Pool::assign(Worker& w) {
  if (w.timed_out) return;  // killed: retired when its pipe closes
  std::string request;  // what is handed now, in one write
  if (w.current.empty()) start_next(w);  // (a queued group first)
  const bool fresh = w.current.empty();
  if (fresh && take(w.current, request)) w.started = now_s();
  std::size_t queued = 0;  // groups queued by this call
  if (!w.current.empty() && w.last_group >= 0 && w.last_group < 0.05) {
    const auto want = static_cast<std::size_t>(std::clamp(std::ceil(3 * kNapMax / std::max(w.last_group, 1e-6)), 1.0, kAhead));
    std::vector<long> slot;
    while (w.queued.size() < want && groups_left() >= workers_.size() * (w.queued.size() + 1) && take(slot, request)) {
      w.queued.push_back(std::move(slot));
      ++queued;
    }
  }
  if (request.empty() || write_all(w.to, request)) return;
  // The worker is gone (noticed on its pipe): what this write handed goes to the next one, in order.
  for (; queued > 0; --queued) {
    requeued_.push_back(std::move(w.queued.back()));
    w.queued.pop_back();
  }
  if (!fresh || w.current.empty()) return;  // (a group it had begun is its own: retire records it)
  requeued_.push_back(std::move(w.current));
  w.current.clear();
}

// The batch process naps before it polls while every worker has work queued: half the time until
// the first of them runs out (its queued groups times its group time), at most kNapMax, so that
// the answers wait in the pipes and are taken a few at a time instead of waking the batch process
// (and with 2 jobs on 2 cores, pre-empting a worker) at every message; 0 (a poll that wakes at the
// first message) when that is under kNapMin or a worker's group time is not known yet.
double Pool::nap_length() const {
  if (workers_.empty()) return 0;
  double until = std::numeric_limits<double>::infinity();
  for (const Worker& w : workers_) {
    if (w.current.empty() || w.last_group < 0) return 0;
    until = std::min(until, static_cast<double>(w.queued.size()) * w.last_group);
  }
  const double nap = std::min(until / 2, kNapMax);
  return nap >= kNapMin ? nap : 0;
}

void Pool::record(long index, const nlohmann::json& result, const std::string& key) {
  std::vector<Cell> cells;
  for (const SummaryField& f : summary_fields())
    if (f.column) cells.push_back(cell_from_json(field_value(result, f)));
  record_cells(index, encode_result(cells), key);
  if (o_.keep_runs && !simulated(result.value("termination", std::string(kError)))) {
    const BatchRun& r = runs_[index];
    std::filesystem::create_directories(r.out);  // the reason beside the run's stderr.log
    write_atomically(r.out / "failure.json", result.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  }
}

void Pool::record_cells(long index, std::string_view result, const std::string& key) {
  const BatchRun& r = runs_[index];
  std::vector<Cell> row;
  row.reserve(r.columns.size() + schema_columns_ + 1);
  row = r.columns;
  const std::string_view text = decode_result(result, row);  // after the run's own columns
  if (row.size() != r.columns.size() + schema_columns_)
    throw std::runtime_error("batch: a worker's result has another number of cells");
  row.push_back(key.empty() ? Cell{} : Cell{key});
  db_.put(r.id, std::move(row), text, r.columns.size());
  ++(stored_[index].empty() ? count_.fresh : count_.changed);
  unexported_ = true;
}

void Pool::on_message(Worker& w, const WorkerMessage& m) {
  if (w.timed_out) return;  // killed: whatever it still sent, its run is recorded as timed out
  const auto it = std::find(w.current.begin(), w.current.end(), m.index);
  if (it == w.current.end()) throw std::runtime_error("batch: a worker answered for another run");
  if (m.type == 'K') {
    w.keys[m.index].assign(m.payload);
    return;
  }
  if (m.type == 'N') {  // a notice for the user (e.g. why runs did not go into lanes), each text once
    if (notices_.emplace(m.payload).second)
      std::fprintf(stderr, "%s: %.*s\n", o_.label.c_str(), static_cast<int>(m.payload.size()), m.payload.data());
    return;
  }
  timeline_mark("answer", m.index);
  if (m.type == 'C') record_cells(m.index, m.payload, w.keys[m.index]);
  else if (m.type == 'R') record(m.index, nlohmann::json::parse(m.payload), w.keys[m.index]);
  else ++count_.kept;
  progress_.update(++done_);
  w.current.erase(it);
  if (!w.current.empty()) return;
  ++w.finished_in_read;
  start_next(w);
}

void Pool::retire(std::size_t k) {  // close a worker and reap it; a run it died on gets a failure row
  Worker& w = workers_[k];
  ::close(w.to);
  ::close(w.from);
  if (w.current.empty() && !w.timed_out) {  // done: it exits on its own, reaped at the end (the others' answers do not wait)
    finished_.push_back(w.pid);
    workers_.erase(workers_.begin() + static_cast<long>(k));
    return;
  }
  int status = 0;
  ::waitpid(w.pid, &status, 0);
  for (const long run : w.current) {  // a group in lanes: each of its runs may have crashed it
    std::string why;
    const char* termination = kCrashed;
    if (w.timed_out) {
      termination = to_string(Termination::TimeLimit);
      why = "time limit: the run took longer than --run-timeout " + shortest(o_.run_timeout) + " s and was stopped";
    } else if (WIFSIGNALED(status)) {
      why = std::string("crashed: signal ") + std::to_string(WTERMSIG(status)) + " (" + sigabbrev_np(WTERMSIG(status)) + ")";
    } else {
      const auto log = o_.keep_runs ? runs_[run].out / "stderr.log" : worker_log(o_, w.pid);
      why = "crashed: the run's process ended (exit " + std::to_string(WEXITSTATUS(status)) + "): " + reason_line(log);
    }
    record(run, failure_object(why, termination), w.keys[run]);
    progress_.update(++done_);
  }
  for (auto it = w.queued.rbegin(); it != w.queued.rend(); ++it)  // not begun: other workers run them, in order
    requeued_.push_back(std::move(*it));
  std::filesystem::remove(worker_log(o_, w.pid));
  workers_.erase(workers_.begin() + static_cast<long>(k));
}

void Pool::read_from(std::size_t k) {
  Worker& w = workers_[k];
  const ssize_t n = ::read(w.from, buffer_.data(), buffer_.size());
  if (n <= 0) return retire(k);  // the worker is gone: crashed on its run (a segfault, abort, ...) or killed

  w.received.append(buffer_.data(), static_cast<std::size_t>(n));
  w.finished_in_read = 0;
  std::size_t taken = 0;
  while (auto m = take_message(w.received, taken)) on_message(w, *m);
  w.received.erase(0, taken);
  if (w.finished_in_read > 0) {  // how long a group takes it: the time since its last read, shared out
    const double t = now_s(), took = (t - w.read_at) / static_cast<double>(w.finished_in_read);
    // A read that came late (the batch process descheduled) only inflates it: it may grow by half
    // per read (groups that really got longer), not jump.
    w.last_group = w.last_group < 0 ? took : std::min(took, 1.5 * w.last_group);
    w.read_at = t;
  }
  assign(w);
  if (w.current.empty()) retire(k);  // nothing left for it
}

int Pool::poll_timeout_ms() {
  double wait = 0.25;  // wake at least every 0.25 s: timeouts, commits, the periodic runs.csv export
  if (o_.run_timeout > 0)
    for (const Worker& w : workers_)
      if (!w.current.empty() && !w.timed_out) wait = std::min(wait, w.started + kill_after(o_.run_timeout) - now_s());
  return static_cast<int>(std::ceil(std::max(0.0, wait) * 1000));
}

void Pool::kill_overdue() {
  if (o_.run_timeout <= 0) return;
  for (Worker& w : workers_)
    if (!w.current.empty() && !w.timed_out && now_s() - w.started >= kill_after(o_.run_timeout)) {
      ::kill(w.pid, SIGKILL);  // its pipe closes: retired by read_from
      w.timed_out = true;
    }
}

void Pool::export_now_and_then(bool final) {
  if (o_.csv.empty() || (!unexported_ && !final)) return;
  // Every 2 s, or less often when the export itself takes long (at most 1/50 of the time).
  if (!final && now_s() - last_export_ < std::max(2.0, 50 * export_cost_)) return;
  const double t0 = now_s();
  db_.export_csv(o_.csv);
  last_export_ = now_s();
  export_cost_ = last_export_ - t0;
  unexported_ = false;
}

BatchCount Pool::run() {
  const std::size_t before = std::count_if(stored_.begin(), stored_.end(), [](const auto& s) { return !s.empty(); });
  if (before && o_.progress)
    std::fprintf(stderr, "%s: %zu of %zu runs already finished, resuming (each is checked against its current "
                 "config and plugins)\n", o_.label.c_str(), before, runs_.size());
  std::filesystem::create_directories(o_.scratch);
  const int jobs = o_.jobs > 0 ? o_.jobs : std::max(1u, std::thread::hardware_concurrency());
  progress_.update(0);
  std::vector<pollfd> fds;
  for (;;) {
    while (workers_.size() < static_cast<std::size_t>(jobs) && left()) {  // (re)start workers
      timeline_mark("fork", static_cast<long>(workers_.size()));
      workers_.push_back(start_worker(runs_, o_));
      workers_.back().read_at = now_s();
      assign(workers_.back());
    }
    if (workers_.empty()) break;
    if (const double nap = nap_length(); nap > 0) std::this_thread::sleep_for(std::chrono::duration<double>(nap));
    fds.clear();
    for (const Worker& w : workers_) fds.push_back({w.from, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), poll_timeout_ms()) < 0 && errno != EINTR)
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    ++wakeups_;
    for (std::size_t k = workers_.size(); k-- > 0;)
      if (k < fds.size() && fds[k].revents) read_from(k);
    kill_overdue();
    db_.commit_if_due();
    export_now_and_then(false);
  }
  timeline_mark("workers done");
  timeline_mark("wakeups", wakeups_);
  db_.commit();
  export_now_and_then(true);
  for (const pid_t pid : finished_) ::waitpid(pid, nullptr, 0);
  timeline_mark("workers reaped");
  progress_.update(done_, true);
  std::filesystem::remove_all(o_.scratch);
  return count_;
}

}  // namespace

BatchCount run_batch(const std::vector<BatchRun>& runs, const BatchOptions& o, ResultsDb& db) {
  ::signal(SIGPIPE, SIG_IGN);  // a worker that died is noticed on its pipe, not by a signal
  std::set<std::string> ids;
  for (const BatchRun& r : runs) ids.insert(r.id);
  db.keep_only(ids);
  return Pool(runs, o, db).run();
}

}  // namespace ntrailer
