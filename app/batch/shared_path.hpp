// A file path shared by the runs of a batch instead of copied into each: a sweep's runs all name
// the same base config, and a std::filesystem::path copy allocates its text and its list of
// components (≈ 0.5 KB a run on the heap of the serial plan, which every worker inherits).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

namespace ntrailer {

class SharedPath {
 public:
  SharedPath() : p_(empty()) {}
  SharedPath(const std::filesystem::path& p) : p_(std::make_shared<const std::filesystem::path>(p)) {}  // NOLINT: as a path
  SharedPath(const std::string& p) : SharedPath(std::filesystem::path(p)) {}  // NOLINT
  operator const std::filesystem::path&() const { return *p_; }  // NOLINT
  const std::filesystem::path& path() const { return *p_; }
  std::string string() const { return p_->string(); }

 private:
  static const std::shared_ptr<const std::filesystem::path>& empty() {
    static const auto e = std::make_shared<const std::filesystem::path>();
    return e;
  }
  std::shared_ptr<const std::filesystem::path> p_;  // never null
};

}  // namespace ntrailer
