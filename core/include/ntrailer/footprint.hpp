// The vehicle's outline (plant.footprint): per segment i = 0 (tractor) … N (last trailer) a
// rectangle of width w_i about the axle midpoint, from r_i behind the axle to f_i ahead of it,
// along the segment's heading θ_i.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "ntrailer/posture.hpp"

namespace ntrailer {

struct Footprint {
  std::vector<double> width, front, rear;  // w_i, f_i, r_i [m], N + 1 entries, tractor first
  /// The swept path's outline tolerance ε relative to the narrowest width: ε = tolerance · min_i w_i
  /// (swept_region.hpp, "Accuracy"; plant.footprint.tolerance). Not part of the outline's drawing.
  /// 2·10⁻³ since the fifteenth session (5·10⁻⁴ before): on every scenario and bench run swept_area
  /// within 1.3·10⁻³ and swept_width_max within 2.8·10⁻³ of their values at 10⁻⁴, the size of the
  /// default 10-ms sampling's own error on fast manoeuvres (1.9·10⁻³ and 4.5·10⁻³ against 1 ms), for
  /// a quarter less of the metrics' instructions (docs/scenarios.md, "The default tolerance").
  double tolerance = 2e-3;
  int segments() const { return static_cast<int>(width.size()); }
  /// ε = tolerance · min_i w_i [m], the outline tolerance SweptPath builds its regions with.
  double outline_tolerance() const { return tolerance * *std::min_element(width.begin(), width.end()); }
};

/// The corners of segment i's rectangle at posture p, counter-clockwise from the rear right.
std::array<std::array<double, 2>, 4> footprint_corners(const Footprint& f, int i, const Posture<double>& p);

}  // namespace ntrailer
