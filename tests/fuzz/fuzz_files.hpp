// The fuzz harnesses' inputs as files: the loaders under test read paths, so each input is written
// to a private folder (one per fuzzing process) before it is loaded.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace ntrailer::fuzz {

/// This process's scratch folder (created on first use, under $TMPDIR).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("ntrailer-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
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
