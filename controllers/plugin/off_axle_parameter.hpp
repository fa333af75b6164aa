// The `off_axle` parameter shared by tvlqr and nmpc: the model is the off-axle chain when the
// context has hitch offsets (an off-axle plant), unless off_axle: false, which asks for the standard
// model (2) instead. On the standard plant the model is the standard one already, so off_axle: false
// there would change nothing: it is refused at its key (exit 2), not accepted silently.
#pragma once

#include <string>

#include "ntrailer/kinds/controller.hpp"
#include "ntrailer/parameters.hpp"

namespace ntrailer::baselines {

/// The parameter, `what` saying what the model is used for ("predict", "linearise").
inline ParameterSpec off_axle_parameter(const std::string& what) {
  return ParameterSpec::boolean("off_axle", true,
                                what + " with the context's hitch offsets (plant.hitch_offsets): the off-axle chain "
                                       "along its reference; false (an off-axle plant only): the standard model (2)");
}

/// Throws ControllerInputError at controller.params.off_axle for off_axle: false on a standard plant.
inline void check_off_axle(bool off_axle, const ControllerContext& c, const std::string& model) {
  if (!off_axle && c.hitch_offsets.empty())
    throw ControllerInputError("off_axle", "applies only to an off-axle plant (plant.hitch_offsets): on the standard "
                                           "plant the " + model + " is the standard model already");
}

}  // namespace ntrailer::baselines
