// The region one segment's footprint sweeps through a sequence of sampled postures, as a few
// polygons (docs/scenarios.md, "How the swept region is built"). The segment is a kinematic body: its
// axle midpoint moves along its heading, so its velocity field is a rotation about a centre on the
// axle line, at R = v/ω. Split the rectangle at the axle into a front part [0, f] and a rear part
// [−r, 0]. A part's ground is entered only through its *leading* edges (velocity · outward normal > 0):
//   the front edge (v > 0) or the rear edge (v < 0)   — when |R| > w/2 (the centre outside the width);
//   left-front and right-rear (ω > 0), or right-front and left-rear (ω < 0) — the side edges' halves.
// An edge with no interior envelope point sweeps the *ribbon* between the traces of its two ends, so
// over a stretch of samples with the same leading edges the swept region is the first footprint plus
// those ribbons (at most three). Per stretch: one rectangle and ≤ 3 ribbons instead of a rectangle
// per sample. A stretch ends where the leading edges change, after π/2 of heading (keeps each ribbon
// a simple polygon) or at a step with |R| ≤ w/2 (turning about a point inside the body), which is
// covered by the convex hull of its two footprints instead. The trailing end's side half mostly
// crosses ground the leading end's side half swept before: its ribbon keeps only the pieces (between
// two samples) that no earlier footprint of the stretch holds.
//
// Accuracy: each trace is the polyline through the sampled positions (chord error ρ(ωΔt)²/8 for a
// point at radius ρ from the turning centre), thinned to the longest chords within 2 × `tolerance`
// (the samples first within tolerance/4: 2.25 × tolerance in all); a side ribbon narrower than
// 4 × `tolerance` (f²/(2|R|) on a near-straight step) is left out. So the boundary of the union lies
// within 4 × tolerance + the chord error of the swept region of the sampled motion, and the area
// within (4 × tolerance + chord error) × its perimeter (docs/scenarios.md, "Accuracy").
#pragma once

#include <array>
#include <span>
#include <vector>

#include "ntrailer/footprint.hpp"
#include "ntrailer/posture.hpp"

namespace ntrailer {

/// A simple polygon, counter-clockwise, not closed (the last point is not repeated).
using Ring = std::vector<std::array<double, 2>>;

/// The polygons whose union is the region swept by segment i of `f` through `poses` (time order).
std::vector<Ring> swept_region(const Footprint& f, int i, std::span<const Posture<double>> poses, double tolerance);

}  // namespace ntrailer
