#include "progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace ntrailer {

namespace {
std::string clock_text(double s) {
  const long t = std::lround(s);
  char b[32];
  std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  return b;
}
}  // namespace

Progress::Progress(std::size_t total, bool enabled, std::string label)
    : total_(total), enabled_(enabled), tty_(isatty(STDERR_FILENO)), label_(std::move(label)),
      t0_(std::chrono::steady_clock::now()), last_(t0_) {}

void Progress::update(std::size_t done, bool final) {
  if (!enabled_ || total_ == 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double el = std::chrono::duration<double>(now - t0_).count();
  const double eta = done ? el / done * (total_ - done) : 0.0;
  if (tty_) {  // redrawn at most 10 times a second (a line per run was a write per run)
    if (!final && done > 0 && done < total_ && std::chrono::duration<double>(now - last_).count() < 0.1) return;
    last_ = now;
    const int width = 30, fill = static_cast<int>(width * done / total_);
    std::fprintf(stderr, "\r%s [%s%s] %zu/%zu %5.1f%% elapsed %s ETA %s ", label_.c_str(),
                 std::string(fill, '#').c_str(), std::string(width - fill, '.').c_str(), done, total_,
                 100.0 * done / total_, clock_text(el).c_str(), clock_text(eta).c_str());
    if (final) std::fputc('\n', stderr);
  } else if (final || std::chrono::duration<double>(now - last_).count() >= 10.0) {
    std::fprintf(stderr, "%s: %zu/%zu done (%.1f%%), elapsed %s, ETA %s\n", label_.c_str(), done, total_,
                 100.0 * done / total_, clock_text(el).c_str(), clock_text(eta).c_str());
    last_ = now;
  }
  std::fflush(stderr);
}

}  // namespace ntrailer
