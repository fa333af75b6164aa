// The fuzz harnesses' inputs as files: the loaders under test read paths, so each input is written
// to a private folder (one per fuzzing process) before it is loaded.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

namespace ntrailer::fuzz {

/// This process's scratch folder (created on first use, under $TMPDIR; removed at exit, kept only
/// when the process dies of a finding, with the input that caused it).
inline const std::filesystem::path& scratch() {
  struct Folder {
    std::filesystem::path path;
    explicit Folder(std::filesystem::path p) : path(std::move(p)) { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder dir(std::filesystem::temp_directory_path() / ("ntrailer-fuzz-" + std::to_string(::getpid())));
  return dir.path;
}

/// Writes `text` to scratch()/name and returns the path.
inline std::filesystem::path write_file(const std::string& name, std::string_view text) {
  const auto p = scratch() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(text.data(), static_cast<std::streamsize>(text.size()));
  return p;
}

/// A config is code (docs/reliability.md): a file that names plugin folders may load any library,
/// which is not what the fuzzers test. Such inputs are rejected (libFuzzer: return -1).
inline bool names_plugin_folders(std::string_view input) { return input.find("plugin_path") != input.npos; }

}  // namespace ntrailer::fuzz
