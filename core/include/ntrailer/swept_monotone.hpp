// A cheap test that a ring is a simple polygon, for the swept path's ribbons (swept_region.hpp),
// which are checked before the union: a ring whose vertices' projections on a direction d rise
// strictly from the lowest to the highest and fall strictly back (d-monotone) is simple exactly when
// its two chains between those vertices do not meet; both chains are sorted along d, so one merge
// walk over them decides it. A ribbon runs along its stretch's mean heading, so most are d-monotone
// for that d; the others go to bg::is_valid (about 30 000 instructions per ribbon on Sim1's).
#pragma once

#include <array>
#include <span>

namespace ntrailer {

/// True when `ring` (not closed: the first point is not repeated) is strictly monotone along (dx, dy)
/// and counter-clockwise with its chains apart: every vertex but the lowest and the highest lies
/// strictly on its side of the other chain. Then it is a simple polygon without spikes or repeated
/// points (bg::is_valid holds). A sufficient test: false says nothing about the ring.
bool monotone_simple(std::span<const std::array<double, 2>> ring, double dx, double dy);

}  // namespace ntrailer
