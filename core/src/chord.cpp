#include "ntrailer/chord.hpp"

#include <algorithm>

namespace ntrailer {

bool chord_holds(std::span<const std::array<double, 2>> points, double tolerance) {
  if (points.size() < 3) return true;
  const auto& a = points.front();
  const double dx = points.back()[0] - a[0], dy = points.back()[1] - a[1], len2 = dx * dx + dy * dy;
  for (const auto& p : points.subspan(1, points.size() - 2)) {
    const double ex = p[0] - a[0], ey = p[1] - a[1];
    const double u = len2 > 0 ? std::clamp((ex * dx + ey * dy) / len2, 0.0, 1.0) : 0.0;  // the chord's nearest point
    const double px = ex - u * dx, py = ey - u * dy;
    if (!(px * px + py * py <= tolerance * tolerance)) return false;
  }
  return true;
}

}  // namespace ntrailer
