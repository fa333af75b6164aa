// The progress line of a batch on stderr: a bar on a terminal, a line every 10 s otherwise.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace ntrailer {

class Progress {
 public:
  Progress(std::size_t total, bool enabled, std::string label);
  void update(std::size_t done, bool final = false);

 private:
  std::size_t total_;
  bool enabled_, tty_;
  std::string label_;
  std::chrono::steady_clock::time_point t0_, last_;
};

}  // namespace ntrailer
