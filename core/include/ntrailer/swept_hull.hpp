// The convex hull of a few points (the two footprints of a step that turns about a point inside the
// body, swept_region.hpp) exactly as Boost.Geometry's convex_hull gives it: its Andrew monotone chain
// (strategy graham_andrew) step by step, with its own point order (geometry::less, greater) and side
// test (side_by_triangle), so the same vertices in the same order, to the bit — without the five
// growing vectors that strategy allocates per call (11 000 instructions a hull on Sim1), and with
// the side test decided from the plain determinant wherever a bound shows it gives Boost's answer
// (swept_hull.cpp, side(): every case but near-collinear or near-equal points).
#pragma once

#include <array>
#include <span>

#include "ntrailer/swept_region.hpp"

namespace ntrailer {

/// bg::convex_hull of `points` (at most 8) into a counter-clockwise polygon, as a Ring (the closing
/// point left out); empty for no points.
Ring convex_hull_of(std::span<const std::array<double, 2>> points);

}  // namespace ntrailer
