// Exceptions with a meaning for the user: invalid input (exit status 2) and plugin failures. Core
// errors carry structured context (which module, which plugin), never a config key path: the
// config layer maps them to the keys the user wrote.
#pragma once

#include <stdexcept>
#include <string>

namespace ntrailer {

/// Invalid input: a config, a parameter or a command line. The message names the place.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A plugin that cannot be found, loaded or is incompatible. Also invalid input.
class PluginError : public InputError {
 public:
  using InputError::InputError;
};

/// A controller that cannot be built from its parts (e.g. an exact β̇ the tracker cannot feed).
/// module(): the SCM module concerned, 1-based (0: the controller as a whole).
class ControllerError : public std::invalid_argument {
 public:
  ControllerError(int module, const std::string& what) : std::invalid_argument(what), module_(module) {}
  int module() const { return module_; }

 private:
  int module_;
};

/// A plugin threw during a run (a std::exception or anything else). what() is the plugin's own
/// message; plugin() its name; module() the SCM module of an estimator, 1-based (0: the tracker).
class PluginFailure : public std::runtime_error {
 public:
  PluginFailure(std::string plugin, int module, const std::string& what)
      : std::runtime_error(what), plugin_(std::move(plugin)), module_(module) {}
  const std::string& plugin() const { return plugin_; }
  int module() const { return module_; }

 private:
  std::string plugin_;
  int module_;
};

/// Calls f(); whatever it throws leaves as a PluginFailure of (plugin, module).
template <class F>
decltype(auto) call_plugin(const std::string& plugin, int module, F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    throw PluginFailure(plugin, module, e.what());
  } catch (...) {
    throw PluginFailure(plugin, module, "threw an exception that is not a std::exception");
  }
}

}  // namespace ntrailer
