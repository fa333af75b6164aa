// A timeline of a batch, for finding what in it is serial (docs/performance.md, "Sweep
// overhead"): with the environment variable NTRAILER_BATCH_TIMELINE=FILE, the batch process and
// its workers append one line per event to FILE, "SECONDS PID EVENT VALUE" (SECONDS on the
// monotonic clock, which all processes share; VALUE the run's index, -1, or for the event "cpu us"
// the process's CPU time so far in microseconds; see timeline_cpu). Without it (the default) a mark is one test of a
// flag. tests/bench/sweep_timeline.py reads the file.
#pragma once

namespace ntrailer {

/// Appends an event to the timeline, if one is asked for. A forked worker opens the file again;
/// it must not mark before it has closed what it inherited (its first mark opens the file).
void timeline_mark(const char* event, long index = -1);

/// Marks "cpu us": the calling process's CPU time so far (user + system), "sys us": its system
/// part; then "minflt", "nvcsw" and "nivcsw": its page faults, and its voluntary and involuntary
/// context switches so far.
void timeline_cpu();

}  // namespace ntrailer
