// The union of convex polygons that all hold one point c strictly inside: the hulls of the steps of a
// run of turning on the spot (swept_region.hpp), about a point inside every footprint of the run. Each
// polygon is star-shaped about c, so their union is too, and its outline in polar coordinates about c
// is the upper envelope r(φ) = max_k r_k(φ) of theirs. It is built directly, one polygon at a time:
// the vertices of the two outlines in angle order, each kept where it is the farther one, and where
// the other outline overtakes within an angle interval (the two edges there are segments of lines,
// which cross at most once) the crossing of the two edges. No overlay: it is the outline of the same
// union that Boost.Geometry's union_ gives, up to rounding, as a simple counter-clockwise polygon.
#pragma once

#include <array>
#include <span>

#include "ntrailer/swept_region.hpp"

namespace ntrailer {

/// The union of `convex` (each counter-clockwise, convex, holding `centre` at a distance > 0 from its
/// boundary) as one ring. `convex` is not empty.
Ring star_union(std::span<const Ring> convex, std::array<double, 2> centre);

}  // namespace ntrailer
