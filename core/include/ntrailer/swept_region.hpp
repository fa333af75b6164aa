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
// two samples) where it is wider than its limit and that no earlier footprint of the stretch holds,
// so its width is no part of what a stretch's steps share (the rear half of the robot crosses its
// limit at R ≈ 1 m, where the headland turn's radii swing). A stretch whose ribbon is not a simple
// polygon falls back to the convex hull of each two consecutive thinned frames' footprints (which
// overstates the region to first order in the turn between them: docs/scenarios.md, "The fallback's hulls").
//
// Accuracy: each trace is the polyline through the sampled positions (chord error ρ(ωΔt)²/8 for a
// point at radius ρ from the turning centre), thinned to the longest chords within 2 × `tolerance`
// (the samples first within tolerance/4: 2.25 × tolerance in all); a side ribbon narrower than
// 4 × `tolerance` (f²/(2|R|) on a near-straight step) is left out. A step whose chords could leave
// their arcs by more than 2 × `tolerance` ((Δs + reach·Δθ)·Δθ/8, a fast turn) is first split into
// sub-steps along the rotation about its displacement's pole (exact for a constant-curvature step).
// So the boundary of the union lies within 4 × tolerance + the chord error (≤ 2 × tolerance) of
// the swept region of the sampled motion so interpolated, and the area within that × its perimeter
// (docs/scenarios.md, "Accuracy", "The sampling").
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "ntrailer/footprint.hpp"
#include "ntrailer/posture.hpp"

namespace ntrailer {

/// A simple polygon, counter-clockwise, not closed (the last point is not repeated).
using Ring = std::vector<std::array<double, 2>>;

namespace swept_detail {  // SweptRegion's state (swept_region.cpp)
/// The body: the front and rear reach from the axle and the half width.
struct Body {
  double f, r, hw;
};

/// The leading edges of one step between two samples (the header comment): lead = +1 the front edge,
/// −1 the rear edge, 0 none (at rest); turn = +1 left-front and right-rear, −1 right-front and
/// left-rear, 0 none; front_side/rear_side: that half's ribbon is wider than the limit (else left
/// out); spin: the turning centre lies within the body's width (|R| ≤ w/2).
struct Step {
  int lead = 0, turn = 0;
  bool front_side = false, rear_side = false, spin = false;
  double turned = 0.0;  // |Δθ|
  /// The side half at the leading end, whose ribbon joins the end edge's (front: lead > 0)…
  bool joined() const { return lead > 0 ? front_side : rear_side; }
  /// …and the one at the trailing end, whose ribbon is kept in pieces (swept_region.cpp,
  /// trailing_ribbon): only over the steps where it is wide, so it is no part of a stretch's key.
  bool other() const { return lead > 0 ? rear_side : front_side; }
  /// Whether a stretch of this step's edges goes on with step o: the same lead, turn, joined side
  /// and spin (the trailing side's width may change from step to step: other()).
  bool same_stretch(const Step& o) const {
    return lead == o.lead && turn == o.turn && joined() == o.joined() && spin == o.spin;
  }
};

/// A heading θ_n and its rough cosine and sine (c, s), shared by the steps within 1/16 of it.
struct NearHeading {
  double theta = HUGE_VAL, c = 0.0, s = 0.0;
};
}  // namespace swept_detail

/// The region swept by segment i of a footprint, built as its postures come in (time order): the
/// first footprint, then per piece of the samples — a stretch of steps with the same leading edges
/// but for the trailing side half (at most π/2 of heading), or a run of turning-on-the-spot steps —
/// its polygons as soon as the step that ends the piece has been seen. Of the open stretch only its
/// thinned frames are held (a buffer reused from stretch to stretch); a closed piece keeps only its
/// polygons.
class SweptRegion {
 public:
  /// `tolerance`: the outline's (the header comment, "Accuracy").
  SweptRegion(const Footprint& f, int i, double tolerance);
  /// The next sampled posture.
  void add(const Posture<double>& p);
  /// The polygons of every posture added so far (the open piece closed); the builder is empty after.
  std::vector<Ring> finish();
  /// The polygons of the pieces closed so far, in the order they were closed, moved into `into`
  /// (which is cleared first; its capacity serves the next ones); the open piece stays.
  void take(std::vector<Ring>& into);
  /// The frames of the open stretch held now: its samples thinned as they come (swept_region.cpp,
  /// SweptRegion::thin), bounded by the stretch's geometry (π/2 of turn), not by its time; a
  /// straight drive holds one, a stop (no leading edge, no ribbon) one.
  std::size_t held() const { return kept_.size(); }
  /// The polygons of the pieces closed so far (since the last take()).
  std::size_t rings() const { return rings_.size(); }

 private:
  void step_to(const Posture<double>& p);
  void step(const Posture<double>& p, double dth, double length);
  void begin(const swept_detail::Step& s, const Posture<double>& p, double length);
  void close();
  void close_stretch();
  void thin(double length, double turned, bool other);

  double tol_, limit_, thin_, reach_, margin_;  // thin_: the thinning's bound, 8 · ε/4
  swept_detail::Body body_;
  swept_detail::NearHeading near_;
  enum class Open { nothing, spin, stretch } open_ = Open::nothing;  // the piece the last step is in
  bool started_ = false;
  Posture<double> last_;                      // the last posture added
  swept_detail::Step edges_;                  // the open stretch's leading edges…
  double turned_ = 0.0;                       // …and its turn so far
  std::array<double, 2> centre_{};            // the open spin run's: its first axle midpoint or footprint middle…
  std::vector<Ring> hulls_;                   // …and the hulls of its steps
  std::vector<std::array<double, 4>> kept_;   // the open stretch's thinned frames {x, y, cos θ, sin θ} (reused)
  std::vector<char> wide_;                    // per two consecutive kept frames: the trailing side half wide there
  bool other_ = false;                        // the trailing side half wide since the last kept frame
  double since_length_ = 0.0, since_turn_ = 0.0;  // the open stretch's Δs and Δθ since its last kept frame
  std::vector<Ring> rings_;                   // the polygons so far (since the last take())
};

/// The polygons whose union is the region swept by segment i of `f` through `poses` (time order):
/// a SweptRegion fed every posture.
std::vector<Ring> swept_region(const Footprint& f, int i, std::span<const Posture<double>> poses, double tolerance);

}  // namespace ntrailer
