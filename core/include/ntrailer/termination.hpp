// How a run ended, as a value (not text): the application maps it to summary.json's
// "termination" field, batch tables classify by it, and `status` stays the human-readable line.
#pragma once

#include <optional>
#include <sstream>
#include <string>

namespace ntrailer {

enum class Termination {
  Ok,           // reached the horizon (whatever the tracking error)
  JackKnife,    // some |β_i| exceeded the jack-knife limit
  Divergence,   // ‖ē‖ exceeded the divergence limit
  NonFinite,    // a state or a control input became NaN or ±inf
  PluginError,  // a plugin threw (std::exception or anything else)
  TimeLimit,    // the run's wall-clock limit was reached
};

/// The summary's spelling: ok, jack_knife, divergence, non_finite, plugin_error, time_limit.
constexpr const char* to_string(Termination t) {
  switch (t) {
    case Termination::Ok: return "ok";
    case Termination::JackKnife: return "jack_knife";
    case Termination::Divergence: return "divergence";
    case Termination::NonFinite: return "non_finite";
    case Termination::PluginError: return "plugin_error";
    case Termination::TimeLimit: return "time_limit";
  }
  return "ok";
}

/// Structured detail of an early end: when, which joint (1-based), which plugin (its name, and the
/// SCM module, 1-based, when it is a module's estimator), the value seen.
struct TerminationDetail {
  std::optional<double> time;
  std::optional<int> joint;
  std::optional<std::string> plugin;
  std::optional<double> value;
  std::optional<int> module;
};

/// " at t = 1.234 s": the end of every status line (6 significant digits).
inline std::string at_time(double t) {
  std::ostringstream os;
  os.precision(6);
  os << " at t = " << t << " s";
  return os.str();
}

}  // namespace ntrailer
