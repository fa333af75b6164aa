// The worker side of run_batch: a forked process that reads requests "INDEX STORED_KEY\n" (or, for a
// group of runs in lanes, "INDEX STORED_KEY INDEX STORED_KEY ...\n"), runs them and answers for each
// run with messages "TYPE INDEX LENGTH\n" + LENGTH bytes (a group: every K or S first, then the Rs):
//   K  the run's resume key (sent before it simulates, so a crash or a timeout is recorded with it)
//   S  the stored key is still right: the run is kept (nothing else is sent for it)
//   C  the run's result as its row's cells (result_cells.hpp)
//   R  the run's result as summary.json's object, or a failure object {status, termination}: only
//      for a failure whose failure.json the batch process writes (--keep-runs)
// It dies with the batch process (PR_SET_PDEATHSIG), so a killed batch leaves no stray runs.
#pragma once

#include <sys/types.h>

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "batch.hpp"

namespace ntrailer {

struct Worker {
  pid_t pid = -1;
  int to = -1, from = -1;   // parent's ends of the two pipes
  /// The runs (indexes in runs) it is on and has not answered yet: one, or a group of runs that
  /// share the lanes of one simulation (BatchOptions::lanes); empty when idle.
  std::vector<long> current;
  /// The groups sent to it to do next, in order (a worker of short runs is handed groups ahead, so
  /// it does not wait for the batch process between two): empty when none. It starts the first
  /// when it has answered every run of `current`; when it dies first, they go to other workers.
  std::deque<std::vector<long>> queued;
  std::map<long, std::string> keys;  // their resume keys, once sent
  double started = 0;       // when the current runs became current (steady clock, s)
  double last_group = -1;   // how long a group takes it (s; over its last read; -1 before its first)
  double read_at = 0;       // when the batch process last took a finished group of it (s)
  std::size_t finished_in_read = 0;  // groups it finished in the answers of the current read
  bool timed_out = false;   // killed for exceeding the run timeout
  std::string received;     // bytes read but not yet taken
};

struct WorkerMessage {
  char type;
  long index;
  std::string_view payload;  // into the bytes read (valid until they are dropped)
};

/// Takes the complete message at `at` of `received`, if there is one, and moves `at` past it (the
/// bytes taken are dropped once per read, not once per message).
std::optional<WorkerMessage> take_message(std::string_view received, std::size_t& at);

/// Whether the core ends a run at `simulation.wall_time_limit` (SimulationOptions::wall_time_limit):
/// then a batch's --run-timeout is handed to each run and the worker's kill is only a backstop.
template <class Options>
constexpr bool core_has_time_limit() {
  return requires(Options o) { o.wall_time_limit = 1.0; };
}

/// Seconds after which the batch process kills a run's worker: --run-timeout itself, or with a
/// core limit a little later, so the run can end on its own (with its metrics) first.
double kill_after(double run_timeout);

/// Forks a worker for `runs`. It keeps open only its own pipes (and stdin/out/err).
Worker start_worker(const std::vector<BatchRun>& runs, const BatchOptions& o);

/// The stderr file of a worker (BatchOptions::scratch/worker-PID.log).
std::filesystem::path worker_log(const BatchOptions& o, pid_t pid);

/// The first "error: ..." line of a stderr file (the reason), else its last line.
std::string reason_line(const std::filesystem::path& file);

/// Writes all of `s` to `fd`; false on failure.
bool write_all(int fd, std::string_view s);

}  // namespace ntrailer
