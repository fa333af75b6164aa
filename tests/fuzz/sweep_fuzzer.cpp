// libFuzzer harness: the sweep file (docs/configuration.md, `ntrailer sweep`).
// Input: a sweep file. It is read from a folder that also holds `base.yaml` (configs/paper/sim2.yaml),
// so `base: base.yaml` names a config that exists.
// Expected outcomes: a SweepSpec, or an InputError (exit 2). A finding: any other exception, a
// crash, a sanitizer report or a hang.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "fuzz_files.hpp"
#include "ntrailer/error.hpp"
#if __has_include("sweep_spec.hpp")
#include "sweep_spec.hpp"
#else
// Until read_sweep has a header of its own it lives in the sweep command's file.
#include "sweep.cpp"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const bool base = std::filesystem::copy_file(NTRAILER_FUZZ_BASE_CONFIG, ntrailer::fuzz::scratch() / "base.yaml",
                                                      std::filesystem::copy_options::overwrite_existing);
  (void)base;
  const auto file = ntrailer::fuzz::write_file("sweep.yaml", text);
  try {
    (void)ntrailer::read_sweep(file.string());
  } catch (const ntrailer::InputError&) {
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FINDING: not an InputError (ntrailer would say 'internal error', exit 1): %s\n", e.what());
    std::abort();
  }
  return 0;
}
