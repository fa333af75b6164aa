// Thinning a sampled polyline to chords: the swept path's traces (swept_region.hpp) and the path an
// axle midpoint traced (traced_path.hpp) keep a sample only where the chord that skips it would leave
// a skipped sample farther than a tolerance from it.
#pragma once

#include <array>
#include <span>

namespace ntrailer {

/// True when every point strictly between the first and the last of `points` lies within `tolerance`
/// of the segment joining them.
bool chord_holds(std::span<const std::array<double, 2>> points, double tolerance);

}  // namespace ntrailer
