#include "ntrailer/plugin_registry.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "elf_check.hpp"

namespace ntrailer {

bool valid_plugin_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::string plugin_file_name(const std::string& kind, const std::string& name) {
  return "libntrailer_" + kind + "_" + name + ".so";
}

PluginRegistry::PluginRegistry(std::vector<std::filesystem::path> extra, Warn warn)
    : path_(std::move(extra)), warn_(std::move(warn)) {
  if (!warn_) warn_ = [](const std::string& m) { std::cerr << "ntrailer: warning: " << m << "\n"; };
  if (const char* env = std::getenv("NTRAILER_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':'))
      if (!item.empty()) path_.emplace_back(item);
  }
  path_.push_back(builtin_folder());
}

std::filesystem::path PluginRegistry::builtin_folder() {
  // This function lives in libntrailer_plugins, installed beside libntrailer_core.
  const std::filesystem::path self = boost::dll::this_line_location().native();
  return self.parent_path() / "ntrailer" / "plugins";
}

namespace {
std::string abi_text(const PluginAbi& a) {
  return "API " + std::to_string(a.api_version) + ", descriptor " + std::to_string(a.descriptor_size) + "/" +
         std::to_string(a.descriptor_align) + " bytes";
}
std::string layout_text(const InterfaceLayout& l) {
  std::string s;
  for (auto v : l) s += (s.empty() ? "" : " ") + std::to_string(v);
  return "[" + s + "]";
}
// Boost.DLL reports a generic error code; dlopen's own text names the missing symbol or file.
std::string loader_message(const std::string& file, const std::string& fallback) {
  if (void* h = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL)) {
    dlclose(h);
    return fallback;
  }
  const char* e = dlerror();
  return e ? e : fallback;
}
}  // namespace

std::shared_ptr<const LoadedPlugin> PluginRegistry::load_file(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::path canon = std::filesystem::weakly_canonical(file, ec);
  const std::string key = (ec ? file : canon).string();
  std::lock_guard lock(mutex_);
  if (auto it = loaded_.find(key); it != loaded_.end()) return it->second;
  // Before dlopen: the library's static constructors run there, and mapping a truncated file can
  // crash the process instead of failing.
  if (const std::string why = elf_problem(key); !why.empty())
    throw PluginError("cannot load plugin " + key + ": " + why);
  auto p = std::make_shared<LoadedPlugin>();
  p->file = key;
  boost::dll::fs::error_code dec;
  p->library.load(key, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, dec);
  if (dec) throw PluginError("cannot load plugin " + key + ": " + loader_message(key, dec.message()));
  if (!p->library.has("ntrailer_plugin_abi") || !p->library.has("ntrailer_plugin_descriptor"))
    throw PluginError(key + " is not an ntrailer plugin (no ntrailer_plugin_abi / ntrailer_plugin_descriptor)");
  const PluginAbi theirs = p->library.get_alias<PluginAbi()>("ntrailer_plugin_abi")();
  const PluginAbi ours = current_abi();
  if (theirs.api_version != ours.api_version || theirs.descriptor_size != ours.descriptor_size ||
      theirs.descriptor_align != ours.descriptor_align)
    throw PluginError("incompatible plugin " + key + ": the plugin was built for " + abi_text(theirs) +
                      ", this ntrailer expects " + abi_text(ours) + "; rebuild the plugin against this SDK");
  p->descriptor = &p->library.get_alias<const PluginDescriptor&()>("ntrailer_plugin_descriptor")();
  if (!valid_plugin_name(p->descriptor->name) || !valid_plugin_name(p->descriptor->kind))
    throw PluginError(key + " declares kind '" + p->descriptor->kind + "' and name '" + p->descriptor->name +
                      "': both must be non-empty and of [a-z0-9_]");
  loaded_[key] = p;
  return p;
}

void PluginRegistry::check_kind(const LoadedPlugin& p, const PluginKindId& kind, const InterfaceLayout& layout) {
  const PluginDescriptor& d = *p.descriptor;
  if (d.interface != kind.interface)
    throw PluginError(p.file.string() + " is " + d.kind + " '" + d.name + "' (interface " + d.interface +
                      "), expected a " + kind.kind + " (interface " + kind.interface + ")");
  if (d.interface_layout != layout || !d.make)
    throw PluginError("incompatible plugin " + p.file.string() + ": " + d.interface + " built with layout " +
                      layout_text(d.interface_layout) + ", this ntrailer expects " + layout_text(layout) +
                      "; rebuild the plugin against this SDK");
}

const Capability* PluginRegistry::find_capability(const LoadedPlugin& p, const std::string& interface,
                                                  const InterfaceLayout& layout) {
  for (const Capability& c : p.descriptor->capabilities) {
    if (c.interface != interface) continue;
    if (c.layout != layout || !c.entry)
      throw PluginError("incompatible plugin " + p.file.string() + ": capability " + interface +
                        " built with layout " + layout_text(c.layout) + ", this ntrailer expects " +
                        layout_text(layout));
    return &c;
  }
  return nullptr;
}

std::shared_ptr<const LoadedPlugin> PluginRegistry::load(const PluginKindId& kind, const std::string& name) {
  if (!valid_plugin_name(name))
    throw PluginError(kind.kind + " plugin name '" + name + "': a plugin name is non-empty and of [a-z0-9_]");
  const std::string file = plugin_file_name(kind, name);
  {  // found before: no second search (a sweep's worker asks for the same plugins at every run)
    std::lock_guard lock(mutex_);
    if (const auto it = found_.find(file); it != found_.end()) return it->second;
  }
  std::string tried;
  for (const auto& dir : path_) {
    const auto candidate = dir / file;
    tried += "\n  " + candidate.string();
    std::error_code ec;
    const bool present = std::filesystem::exists(candidate, ec);
    if (ec) {  // e.g. a folder without search permission: the plugin may come later on the path
      warn_("skipped plugin folder " + dir.string() + ": " + ec.message());
      tried += " (skipped: " + ec.message() + ")";
      continue;
    }
    if (!present) continue;
    auto p = load_file(candidate);
    if (p->descriptor->kind != kind.kind || p->descriptor->name != name)
      throw PluginError(candidate.string() + " declares " + p->descriptor->kind + " '" + p->descriptor->name +
                        "', expected " + kind.kind + " '" + name + "'");
    check_kind(*p, kind, p->descriptor->interface_layout);  // the interface; layouts at make<I>()
    std::lock_guard lock(mutex_);
    found_.emplace(file, p);
    return p;
  }
  throw PluginError("no " + kind.kind + " plugin '" + name + "' (" + file + "); searched:" + tried +
                    "\n(add folders with --plugin-path, the config key plugin_path or NTRAILER_PLUGIN_PATH)");
}

PluginDiscovery PluginRegistry::discover() {
  PluginDiscovery out;
  std::vector<std::string> seen;
  for (const auto& dir : path_) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      if (ec && ec != std::errc::no_such_file_or_directory) out.problems.push_back({dir, "cannot search: " + ec.message()});
      continue;
    }
    std::vector<std::filesystem::path> files;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string f = it->path().filename().string();
      if (f.rfind("libntrailer_", 0) == 0 && it->path().extension() == ".so") files.push_back(it->path());
    }
    if (ec) out.problems.push_back({dir, "cannot list: " + ec.message()});
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      try {
        auto p = load_file(f);
        if (f.filename() != plugin_file_name(p->descriptor->kind, p->descriptor->name))
          throw PluginError(f.string() + " declares " + p->descriptor->kind + " '" + p->descriptor->name +
                            "', which the loader looks for as " + plugin_file_name(p->descriptor->kind, p->descriptor->name));
        const std::string id = p->descriptor->kind + "/" + p->descriptor->name;
        if (std::find(seen.begin(), seen.end(), id) != seen.end()) continue;
        seen.push_back(id);
        out.plugins.push_back(p);
      } catch (const PluginError& e) {
        out.problems.push_back({f, e.what()});
      }
    }
  }
  return out;
}

}  // namespace ntrailer
