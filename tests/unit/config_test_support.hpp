// What the config tests share: a good config, a temp file writer and the error of loading.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "config.hpp"
#include "ntrailer/error.hpp"

namespace ntrailer::test {

inline const char* kGood = R"(name: t
horizon: 5
plant:
  lengths: [0.25, 0.25]
  initial: {beta: [0, 0], theta: pi/2, x: 0, y: 0}
reference:
  omega: 0.15
  v: -0.2
  initial: {theta: pi/2, x: -1, y: 0}
controller:
  gains: [50, 20]
  tracker: {plugin: vfo, params: {k_a: 2, k_p: 1}}
  estimators:
    - {plugin: filtered, params: {T_F: 0.05}}
    - {plugin: zero}
)";

/// `text` in a new file under the test's temp folder; returns its path.
inline std::string write(const std::string& text) {
  static int n = 0;
  const std::string f = testing::TempDir() + "/cfg_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".yaml";
  std::ofstream(f) << text;
  return f;
}

/// The error message of loading `file` (with overrides), or "" if it loads.
inline std::string error_at(const std::string& file, const std::vector<std::string>& sets = {}) {
  try {
    load_config(file, sets, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// The same for a config given as text (written to `*file` when asked).
inline std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}, std::string* file = nullptr) {
  const std::string f = write(text);
  if (file) *file = f;
  return error_at(f, sets);
}

}  // namespace ntrailer::test

#define EXPECT_CONTAINS(hay, needle) EXPECT_NE(std::string(hay).find(needle), std::string::npos) << (hay)
