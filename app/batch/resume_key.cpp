#include "resume_key.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <map>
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
/// identity() of a plugin file, taken the first time this process asks: a worker loads each plugin
/// once and keeps it (PluginRegistry), so that is the file its runs use (and a stat per plugin per
/// run was 1.5 % of a sweep of short runs).
const std::string& plugin_identity(const std::filesystem::path& file) {
  static std::map<std::filesystem::path, std::string> taken;
  auto it = taken.find(file);
  if (it == taken.end()) it = taken.emplace(file, identity(file)).first;
  return it->second;
}
std::string binary_identity() {
  static const std::string id = [] {
    std::error_code ec;
    return identity(std::filesystem::read_symlink("/proc/self/exe", ec));
  }();
  return id;
}
}  // namespace

namespace {
/// Appends `n` to `out`: scalars length-prefixed (so no text can imitate structure), with their tag.
void append_tree(const YAML::Node& n, std::string& out) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      out += '{';
      for (const auto& kv : n) {
        append_tree(kv.first, out);
        append_tree(kv.second, out);
      }
      out += '}';
      return;
    case YAML::NodeType::Sequence:
      out += '[';
      for (const auto& item : n) append_tree(item, out);
      out += ']';
      return;
    case YAML::NodeType::Scalar:
      out += n.Tag() + ' ' + std::to_string(n.Scalar().size()) + ':' + n.Scalar();
      return;
    case YAML::NodeType::Null:
      out += n.Tag() + '~';
      return;
    case YAML::NodeType::Undefined:
      out += '?';
      return;
  }
}
}  // namespace

std::string tree_text(const YAML::Node& root) {
  std::string out;
  append_tree(root, out);
  return out;
}

std::string resume_key(const Config& c, const std::string& tree, const BatchRun& r, const BatchOptions& o) {
  std::string s = "config " + std::filesystem::absolute(r.config.path()).string() + "\n" + tree + "\n" + binary_identity();
  for (const auto& p : o.plugin_paths) s += "plugin-path " + p + "\n";
  for (const PluginChoice* p : {&c.tracker, &c.controller_plugin, &c.reference_plugin})
    if (p->plugin) s += plugin_identity(p->plugin->file);
  for (const PluginChoice& e : c.estimators) s += plugin_identity(e.plugin->file);
  return fnv1a(s);
}

std::string refused_key(const BatchRun& r, const BatchOptions& o) {
  std::ifstream in(r.config.path(), std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = "refused\n" + r.config.string() + "\n" + text.str() + "\n" + binary_identity();
  for (const auto& x : r.sets) s += "set " + x + "\n";
  for (const auto& p : o.plugin_paths) s += "plugin-path " + p + "\n";
  return fnv1a(s);
}

}  // namespace ntrailer
