#include "resume_key.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "batch.hpp"

namespace ntrailer {

namespace {
/// FNV-1a, 64 bits, as 16 hex digits (not cryptographic: it tells runs apart, it does not sign them).
std::string fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}
/// "PATH SIZE MTIME_NS" of a file ("PATH missing" when it cannot be read).
std::string identity(const std::filesystem::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return file.string() + " missing\n";
  return file.string() + " " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec) + "\n";
}
std::string binary_identity() {
  static const std::string id = [] {
    std::error_code ec;
    return identity(std::filesystem::read_symlink("/proc/self/exe", ec));
  }();
  return id;
}
}  // namespace

std::string resume_key(const Config& c) {
  std::string s = to_yaml(c) + "\n" + binary_identity();
  if (c.controller_plugin.plugin) s += identity(c.controller_plugin.plugin->file);  // no tracker, no estimators
  else s += identity(c.tracker.plugin->file);
  for (const PluginChoice& e : c.estimators) s += identity(e.plugin->file);
  return fnv1a(s);
}

std::string refused_key(const BatchRun& r, const BatchOptions& o) {
  std::ifstream in(r.config, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = "refused\n" + r.config.string() + "\n" + text.str() + "\n" + binary_identity();
  for (const auto& x : r.sets) s += "set " + x + "\n";
  for (const auto& p : o.plugin_paths) s += "plugin-path " + p + "\n";
  return fnv1a(s);
}

}  // namespace ntrailer
