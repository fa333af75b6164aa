// Plugin kind "controller" (interface "ntrailer.controller/4"): a whole-vehicle controller
// (ntrailer/controller.hpp) beside the built-in SCM cascade. A plugin object is made from its
// parameters alone, so the plugin is a factory: make() builds the Controller for one run's
// context — the controller's model of the lengths (and hitch offsets), the loop's sample period and the run's
// reference (a predictive controller previews it beyond the sample's jets).
// A plugin author writes one class with
//   static constexpr const char* kName, kVersion, kDescription, kCitation;
//   static std::vector<ParameterSpec> parameters();
//   explicit MyController(const ParameterValues&);
//   std::unique_ptr<Controller> make(const ControllerContext&) const override;
// derives from ControllerFactory and ends the file with NTRAILER_CONTROLLER(MyController).
#pragma once

#include <boost/config.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ntrailer/actuator.hpp"
#include "ntrailer/controller.hpp"
#include "ntrailer/error.hpp"
#include "ntrailer/plugin_sdk.hpp"
#include "ntrailer/reference.hpp"
#include "ntrailer/run_notices.hpp"

namespace ntrailer {

/// What a whole-vehicle controller is built for.
struct ControllerContext {
  std::vector<double> lengths;                  // L_i of the controller's model (N = size)
  double sample_period = 1e-3;                  // h of the loop
  const Reference* reference = nullptr; // the run's last-trailer reference (outlives the controller)
  double horizon = 0.0;                         // the run's horizon T
  ActuatorLimits actuator{};                    // plant.actuator's bounds (all ∞ without it): a
                                                // controller that plans may respect them
  std::vector<double> hitch_offsets{};          // b_i of the controller's model of the chain (the
                                                // config's plant.hitch_offsets; empty: standard (2))
  RunNotices* notices = nullptr;                // the run's notice channel (run_notices.hpp; outlives
                                                // the controller; null: nobody listens): a note for
                                                // the user, e.g. the off-axle β_t's jump at a cusp
};

/// Emits a notice on the context's channel, if it has one.
inline void notify(const ControllerContext& c, const std::string& key, std::string text) {
  if (c.notices) c.notices->emit(key, std::move(text));
}

/// A parameter the controller refuses in combination with the others or with the context (e.g. a
/// parameter of a solver other than the chosen one): `key` names it, so the config reports it at
/// its place, file:line:col: controller.params.<key>. Thrown by make().
struct BOOST_SYMBOL_VISIBLE ControllerInputError : std::invalid_argument {
  ControllerInputError(std::string key, const std::string& message)
      : std::invalid_argument(message), key(std::move(key)) {}
  std::string key;
};

class BOOST_SYMBOL_VISIBLE ControllerFactory {
 public:
  virtual ~ControllerFactory() = default;
  /// Throws std::invalid_argument when the context does not suit the controller; ControllerInputError
  /// for a parameter it refuses.
  virtual std::unique_ptr<Controller> make(const ControllerContext& context) const = 0;
};

template <>
struct PluginKindTraits<ControllerFactory> {
  static constexpr const char* kKind = "controller";
  /// Bump the number when ControllerFactory, Controller or what they pass change.
  static constexpr const char* kInterface = "ntrailer.controller/4";
  static InterfaceLayout layout() {
    return {sizeof(ControllerContext), sizeof(ControllerInput), sizeof(ControlOutput), sizeof(ReferenceSample<double>),
            sizeof(Jet), static_cast<std::uint32_t>(Jet::kMaxOrder)};
  }
  static void check(const ControllerFactory&, const std::string&) {}
};

}  // namespace ntrailer

#define NTRAILER_CONTROLLER(Class) NTRAILER_PLUGIN(::ntrailer::ControllerFactory, Class)
