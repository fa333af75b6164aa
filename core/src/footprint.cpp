#include "ntrailer/footprint.hpp"

#include <cmath>

namespace ntrailer {

std::array<std::array<double, 2>, 4> footprint_corners(const Footprint& f, int i, const Posture<double>& p) {
  const double c = std::cos(p.theta), s = std::sin(p.theta), hw = 0.5 * f.width[i];
  const auto at = [&](double along, double left) -> std::array<double, 2> {
    return {p.x + along * c - left * s, p.y + along * s + left * c};
  };
  return {at(-f.rear[i], -hw), at(f.front[i], -hw), at(f.front[i], hw), at(-f.rear[i], hw)};
}

}  // namespace ntrailer
