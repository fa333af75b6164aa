#include "ntrailer/controller.hpp"

#include <stdexcept>

#include "ntrailer/held_input_plant.hpp"

namespace ntrailer {

ControllerState::~ControllerState() = default;
Controller::~Controller() = default;

const std::vector<std::string>& Controller::signal_names() const {
  static const std::vector<std::string> none;
  return none;
}

std::span<const double> Controller::beta_desired(const ControllerState&) const { return {}; }

const StatePart& part(const StateLayout& layout, std::string_view name) {
  for (const StatePart& p : layout)
    if (p.name == name) return p;
  throw std::out_of_range("no state part '" + std::string(name) + "'");
}

}  // namespace ntrailer
