#include "ntrailer/resting_chain.hpp"

#include <array>

#include "ntrailer/feasible_reference.hpp"

namespace ntrailer {

bool RestingChain::at_rest(double t) const {
  std::array<double, 1> omega{}, v{};
  ref_.motion(t, 0, omega, v);
  return omega[0] == 0.0 && v[0] == 0.0;
}

void RestingChain::pass(double t) {
  if (at_rest(t)) return;
  moving_t_ = t;
  held_current_ = false;
}

const std::vector<double>& RestingChain::beta(double t) {
  const bool rest = at_rest(t);
  if (rest && !moving_t_) return unheld_ = feasible_configuration(ref_, lengths_, t).beta;
  if (!rest) pass(t);
  if (!held_current_) held_ = feasible_configuration(ref_, lengths_, *moving_t_).beta;
  held_current_ = true;
  return held_;
}

}  // namespace ntrailer
