// Test support: an empty folder for one test under gtest's TempDir(), named by a prefix, the process
// id (ctest runs of several builds at once do not collide) and the test's own name.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace ntrailer::test {

inline std::filesystem::path fresh_folder(const std::string& prefix, const std::string& name) {
  auto d = std::filesystem::path(testing::TempDir()) / (prefix + "_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace ntrailer::test
