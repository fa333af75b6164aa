// libFuzzer harness: the config loader with --set overrides, then the run set-up.
// Input: a YAML document; if a line "#--set" follows, every line after it is one --set argument.
// Expected outcomes: a config that loads and instantiates, or an InputError (exit 2 in `ntrailer`).
// A finding: any other exception (exit 1, "internal error"), a crash, a sanitizer report, a hang,
// or a resolved config (to_yaml) that does not load back to the same resolved config.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "config.hpp"
#include "fuzz_files.hpp"
#include "ntrailer/error.hpp"

namespace {

struct Input {
  std::string yaml;
  std::vector<std::string> sets;
};

Input split(const std::string& data) {
  static const std::string marker = "\n#--set\n";
  Input in;
  const auto m = data.find(marker);
  in.yaml = data.substr(0, m);
  if (m == std::string::npos) return in;
  std::string rest = data.substr(m + marker.size());
  for (std::size_t b = 0; b <= rest.size();) {
    const auto e = std::min(rest.find('\n', b), rest.size());
    if (e > b) in.sets.push_back(rest.substr(b, e - b));
    b = e + 1;
  }
  return in;
}

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "FINDING: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (ntrailer::fuzz::names_plugin_folders(text)) return -1;
  const Input in = split(text);
  static ntrailer::PluginRegistry registry;  // the build's plugins, loaded once
  const auto file = ntrailer::fuzz::write_file("config.yaml", in.yaml);
  std::string resolved;
  try {
    const ntrailer::Config c = ntrailer::load_config(file, in.sets, {}, &registry);
    const ntrailer::RunSetup setup = ntrailer::instantiate(c);
    resolved = ntrailer::to_yaml(c);
  } catch (const ntrailer::InputError&) {
    return 0;  // refused with a message: the expected outcome for bad input
  } catch (const std::exception& e) {
    finding("not an InputError (ntrailer would say 'internal error', exit 1)", e.what());
  }
  // The resolved config reproduces the run: it loads back, unchanged.
  const auto again = ntrailer::fuzz::write_file("resolved.yaml", resolved);
  try {
    ntrailer::Config c = ntrailer::load_config(again, {}, {}, &registry);
    c.file = file;
    if (ntrailer::to_yaml(c) != resolved) finding("resolved config does not load back the same", resolved);
  } catch (const std::exception& e) {
    finding("resolved config does not load back", std::string(e.what()) + "\n" + resolved);
  }
  return 0;
}
