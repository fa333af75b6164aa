#include "timeline.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace ntrailer {

void timeline_mark(const char* event, long index) {
  static const char* const file = std::getenv("NTRAILER_BATCH_TIMELINE");
  if (!file || !*file) return;
  static pid_t opened_by = -1;  // the process that opened fd (a forked worker opens its own)
  static int fd = -1;
  const pid_t self = ::getpid();
  if (self != opened_by) {
    fd = ::open(file, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    opened_by = self;
  }
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  char line[160];
  const int n = std::snprintf(line, sizeof line, "%lld.%09ld %d %s %ld\n", static_cast<long long>(t.tv_sec), t.tv_nsec,
                              static_cast<int>(self), event, index);
  if (fd >= 0 && n > 0) (void)!::write(fd, line, static_cast<std::size_t>(n));  // one write: lines never interleave
}

void timeline_cpu() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  const auto us = [](const timeval& t) { return static_cast<long>(t.tv_sec) * 1000000 + t.tv_usec; };
  timeline_mark("cpu us", us(u.ru_utime) + us(u.ru_stime));
  timeline_mark("sys us", us(u.ru_stime));  // of it in the kernel (page faults, system calls)
  timeline_mark("minflt", u.ru_minflt);   // page faults served without I/O (copy-on-write after fork among them)
  timeline_mark("nvcsw", u.ru_nvcsw);     // context switches: waits (a read or poll that blocked)
  timeline_mark("nivcsw", u.ru_nivcsw);   // context switches: preempted
}

}  // namespace ntrailer
