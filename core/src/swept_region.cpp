#include "ntrailer/swept_region.hpp"

#include <algorithm>
#include <array>
#include <boost/geometry.hpp>
#include <cmath>
#include <numbers>
#include <utility>

#include "ntrailer/chord.hpp"
#include "ntrailer/swept_hull.hpp"
#include "ntrailer/swept_monotone.hpp"
#include "ntrailer/swept_star.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Line = bg::model::linestring<Point>;
using Polygon = bg::model::polygon<Point, false>;  // counter-clockwise, closed

using swept_detail::Body;  // swept_region.hpp
using swept_detail::Step;
using swept_detail::NearHeading;

/// b − a wrapped into [−π, π]: std::remainder(b − a, 2π), which returns b − a itself (exactly) when
/// |b − a| ≤ π, so only a step across the wrap pays for the call.
double turn_between(double a, double b) {
  const double d = b - a;
  return std::abs(d) <= std::numbers::pi ? d : std::remainder(d, 2 * std::numbers::pi);
}

/// The traces' chord tolerance in units of the caller's tolerance ε (swept_region.hpp, "Accuracy"):
/// 2ε since the tenth session (ε before; Sim1 with the robot's footprint: the union's cost goes with
/// its vertices, −14·10⁶ instructions of 824·10⁶; docs/scenarios.md, "Traces at 2ε").
constexpr double kTraceChords = 2.0;

/// The step's edges from its length along the middle heading, ds (sign and |ds|), and its turn Δθ.
/// A side half of length ℓ sweeps, on a turn of radius R, a ribbon ℓ²/(2R) wide beyond the end
/// edge's trace; it is kept when wider than `limit` (4ε, twice the traces' chord tolerance: each
/// simplified trace lies within 2ε inside its arc, so the two of a kept ribbon cannot cross). Every
/// decision is monotone in |ds| (R = |ds|/|Δθ|, rounded, and each comparison of R with a constant).
Step step_edges(double ds, double dth, const Body& body, double limit) {
  Step s;
  s.lead = (ds > 0) - (ds < 0);
  s.turned = std::abs(dth);
  if (dth == 0) return s;
  const double R = std::abs(ds) / s.turned;
  s.spin = R <= body.hw;
  s.front_side = body.f * body.f > 2 * limit * R;
  s.rear_side = body.r * body.r > 2 * limit * R;
  if (s.front_side || s.rear_side) s.turn = dth > 0 ? 1 : -1;
  return s;
}

/// cos a and sin a for |a| ≤ 10⁴, each within 1.2·10⁻¹⁶·|a| + 2·10⁻⁹: a reduced by the nearest
/// multiple of π/2 (in two parts) to |r| ≤ π/4 (up to rounding), then Taylor to r⁹ and r¹⁰ (the
/// next terms ≤ 1.8·10⁻⁹ and 1.1·10⁻¹⁰ there). Only for deciding classify()'s comparisons.
std::array<double, 2> rough_cos_sin(double a) {
  constexpr double half_pi = 0.5 * std::numbers::pi, half_pi_lo = 6.123233995736766e-17;  // π/2 − half_pi
  const long long q = static_cast<long long>(a / half_pi + (a < 0 ? -0.5 : 0.5));  // the nearest multiple
  const double k = static_cast<double>(q), r = (a - k * half_pi) - k * half_pi_lo, r2 = r * r;
  const double s = r * (1 + r2 * (-1 / 6.0 + r2 * (1 / 120.0 + r2 * (-1 / 5040.0 + r2 / 362880.0))));
  const double c = 1 + r2 * (-0.5 + r2 * (1 / 24.0 + r2 * (-1 / 720.0 + r2 * (1 / 40320.0 - r2 / 3628800.0))));
  switch (q & 3) {
    case 0: return {c, s};
    case 1: return {-s, c};
    case 2: return {-c, -s};
    default: return {s, -c};
  }
}

/// step_edges(ds, dth) where it decides the same for every |ds| in [lo, hi] (0 < lo ≤ |ds| ≤ hi): it
/// is monotone in |ds|, so where it decides the same at both ends; then true and those edges in s
/// (the decisions at lo, the same as at ds). It is step_edges() at lo and at hi compared, written out
/// with the shared work once: as two step_edges() calls and same_edges() it cost Sim1 with the
/// robot's footprint 1.7·10⁶ instructions more (24 000 calls; thirteenth session).
bool edges_agree(double ds, double lo, double hi, double dth, const Body& b, double limit, Step& s) {
  s = Step{};
  s.lead = (ds > 0) - (ds < 0);
  s.turned = std::abs(dth);
  if (dth == 0) return true;
  const double r0 = lo / s.turned, r1 = hi / s.turned;
  s.spin = r0 <= b.hw;
  s.front_side = b.f * b.f > 2 * limit * r0;
  s.rear_side = b.r * b.r > 2 * limit * r0;
  if (s.spin != (r1 <= b.hw) || s.front_side != (b.f * b.f > 2 * limit * r1) || s.rear_side != (b.r * b.r > 2 * limit * r1)) return false;
  if (s.front_side || s.rear_side) s.turn = dth > 0 ? 1 : -1;
  return true;
}

/// The leading edges of the step from a to b (its turn dth = turn_between(a.θ, b.θ)): step_edges() of ds = Δx cos θ_m + Δy sin θ_m, θ_m the
/// middle heading. The library's sincos of θ_m (24 000 calls on Sim1 with the robot's footprint) is
/// only called where the rough estimate cannot decide. With δ = θ_m − θ_n (|δ| ≤ 1/16), p = Δx c + Δy s
/// and q = Δy c − Δx s, ds = P cos δ + Q sin δ for the P, Q of the exact cos θ_n, sin θ_n, and the
/// estimate p (1 − δ²/2) + q δ lies within (5·10⁻⁹ + 0.17 |δ|³)(|Δx| + |Δy|) of the library's ds
/// (rough_cos_sin()'s error 2·10⁻⁹ in p and in q, the Taylor remainders |δ|³/6 + δ⁴/24, δ's rounding
/// ≤ 10⁻¹² for |θ_m| ≤ 10⁴, the library's and the products' rounding); e = (1.5·10⁻⁸ + 0.5 |δ|³)(|Δx| +
/// |Δy|) is about three times that (2.9 ×), and where |ds| > e and the edges agree on [|ds| − e, |ds| + e],
/// the exact ds gives those edges, to the bit of every decision. `near` (NearHeading): a heading θ_n
/// and its rough_cos_sin(); the steps' middle headings change little from step to step, so one θ_n
/// serves the steps within 1/16 of it (on Sim1 with the robot's footprint a rough_cos_sin() per ≈ 20
/// steps instead of one per step). It only saves time: the step's edges are those of the exact ds.
Step classify(const Posture<double>& a, const Posture<double>& b, double dth, const Body& body, double limit, NearHeading& near) {
  const double mid = a.theta + 0.5 * dth;
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (std::abs(mid) <= 1e4) {
    if (!(std::abs(mid - near.theta) <= 0.0625)) {
      const auto [c, s] = rough_cos_sin(mid);
      near = {mid, c, s};
    }
    const double d = mid - near.theta, p = dx * near.c + dy * near.s, q = dy * near.c - dx * near.s;
    const double ds = p * (1 - 0.5 * d * d) + q * d, e = (1.5e-8 + 0.5 * std::abs(d * d * d)) * (std::abs(dx) + std::abs(dy));
    if (Step st; std::abs(ds) > e && edges_agree(ds, std::abs(ds) - e, std::abs(ds) + e, dth, body, limit, st)) return st;
  }
  return step_edges(dx * std::cos(mid) + dy * std::sin(mid), dth, body, limit);  // along the heading
}

using Pt = std::array<double, 2>;  // a body point {along, left}, or a point {x, y}

/// A sample's axle midpoint and its heading's cosine and sine: {x, y, cos θ, sin θ}, computed once
/// per sample for every trace and footprint test of its stretch.
using Frame = std::array<double, 4>;

Frame frame_of(const Posture<double>& p) { return {p.x, p.y, std::cos(p.theta), std::sin(p.theta)}; }

Point at(const Frame& p, double along, double left) {
  return {p[0] + along * p[2] - left * p[3], p[1] + along * p[3] + left * p[2]};
}

Ring ring_of(const Polygon& p) {
  Ring r;
  for (std::size_t k = 0; k + 1 < p.outer().size(); ++k) r.push_back({p.outer()[k].x(), p.outer()[k].y()});
  return r;
}

/// The corners of the body at frame p, counter-clockwise from the rear right: footprint_corners()'
/// expressions, from the frame's cosine and sine (the same std::cos and std::sin), so the same bits.
std::array<Pt, 4> corners(const Body& b, const Frame& p) {
  const auto c = [&](double along, double left) {
    const Point q = at(p, along, left);
    return Pt{q.x(), q.y()};
  };
  return {c(-b.r, -b.hw), c(b.f, -b.hw), c(b.f, b.hw), c(-b.r, b.hw)};
}

Ring rectangle(const Body& b, const Posture<double>& p) {
  const auto c = corners(b, frame_of(p));
  return Ring(c.begin(), c.end());
}

/// The convex hull of the footprints at frames a and b: bg::convex_hull's ring (swept_hull.hpp).
Ring hull(const Body& body, const Frame& a, const Frame& b) {
  std::array<Pt, 8> both;
  const auto ca = corners(body, a), cb = corners(body, b);
  std::copy(ca.begin(), ca.end(), both.begin());
  std::copy(cb.begin(), cb.end(), both.begin() + 4);
  return convex_hull_of(both);
}

/// Whether body point {along, left} = c of a footprint lies inside the footprint at p, at least
/// `margin` from its outline.
bool holds(const Body& b, const Posture<double>& p, const Pt& c, double margin) {
  const double dx = c[0] - p.x, dy = c[1] - p.y, co = std::cos(p.theta), si = std::sin(p.theta);
  const double along = dx * co + dy * si, left = dy * co - dx * si;
  return along >= -b.r + margin && along <= b.f - margin && std::abs(left) <= b.hw - margin;
}

class Stretch {
 public:
  Stretch(std::span<const Frame> poses, double tolerance) : poses_(poses), tol_(tolerance) {}

  /// The polygon between the traces of body points u and w (each {along, left}) over the stretch,
  /// through body point c at both ends when given (the corner shared by two adjacent ribbons);
  /// false when it is not a valid simple polygon (the caller falls back to the hulls of consecutive frames).
  bool ribbon(Pt u, Pt w, const Pt* c, std::vector<Ring>& out) const {
    const Line a = trace(u), b = trace(w);
    Polygon p;
    p.outer().assign(a.begin(), a.end());
    if (c) p.outer().push_back(at(poses_.back(), (*c)[0], (*c)[1]));
    p.outer().insert(p.outer().end(), b.rbegin(), b.rend());
    if (c) p.outer().push_back(at(poses_.front(), (*c)[0], (*c)[1]));
    p.outer().push_back(a.front());
    double area = bg::area(p);
    if (area < 0) std::reverse(p.outer().begin(), p.outer().end()), area = -area;
    if (area <= tol_ * bg::length(a)) return true;  // degenerate: no width to speak of
    Ring r = ring_of(p);
    if (!monotone(r) && !bg::is_valid(p)) return false;
    out.push_back(std::move(r));
    return true;
  }

 private:
  /// The trace of a body point: the polyline through its sampled positions, thinned greedily to the
  /// longest chords whose skipped samples lie within the tolerance (Douglas–Peucker halves a chord at
  /// a time and keeps up to twice the vertices on an arc). A chord skips at most 256 samples.
  Line trace(Pt body) const {
    std::vector<Pt> l;
    l.reserve(poses_.size());
    for (const Frame& p : poses_) {
      const Point q = at(p, body[0], body[1]);
      l.push_back({q.x(), q.y()});
    }
    Line s;
    s.reserve(l.size());  // at most every sample: one allocation
    s.emplace_back(l.front()[0], l.front()[1]);
    for (std::size_t i = 0, j = 2; i + 1 < l.size(); ++j) {
      if (j < l.size() && j - i <= 256 && chord_holds(std::span(l).subspan(i, j - i + 1), tol_)) continue;
      i = j - 1;  // the last chord that held
      s.emplace_back(l[i][0], l[i][1]);
    }
    return s;
  }
  /// Whether ring r is monotone along the stretch's mean heading turned against the turn by π/4,
  /// or else by π/8 (swept_monotone.hpp; found by trying nine directions: Sim1's 227 ribbons with
  /// the robot's footprint all pass the first; of headland-turn's, figure-eight's and
  /// low-speed-90-turn's 2 538, 83–93 % the first and 93–98 % the second).
  bool monotone(const Ring& r) const {
    const Frame &f0 = poses_.front(), &f1 = poses_.back();
    const double mx = f0[2] + f1[2], my = f0[3] + f1[3], turn = f0[2] * f1[3] - f0[3] * f1[2] > 0 ? 1.0 : -1.0;
    constexpr double c8 = 0.9238795325112867, s8 = 0.3826834323650898;  // cos, sin π/8
    return monotone_simple(r, mx + turn * my, my - turn * mx) || monotone_simple(r, c8 * mx + turn * s8 * my, c8 * my - turn * s8 * mx);
  }
  std::span<const Frame> poses_;
  double tol_;
};

/// A stretch's samples as seen by the trailing side half's pieces: per sample its frame (the
/// footprint), and the two body points' positions (the traces).
struct Trail {
  std::span<const Frame> frame;
  std::vector<std::array<Pt, 2>> ends;  // u, w
};

/// Whether the piece between samples j and j + 1 of the ribbon of the trailing side half lies in
/// the footprint at an earlier sample k ≥ k0 of the stretch (the quadrilateral of its four corners
/// in the convex rectangle): then it is swept already. k moves forward from the last sample that
/// held one (the covering samples move on with j), at most 64 of them per piece.
bool covered(const Trail& t, const Body& b, std::size_t j, std::size_t& k0) {
  const auto holds_all = [&](const Frame& f) {
    for (std::size_t i = j; i <= j + 1; ++i)
      for (const Pt& c : t.ends[i]) {
        const double dx = c[0] - f[0], dy = c[1] - f[1], along = dx * f[2] + dy * f[3], left = dy * f[2] - dx * f[3];
        if (along < -b.r || along > b.f || std::abs(left) > b.hw) return false;
      }
    return true;
  };
  for (std::size_t k = std::max(k0, j > 64 ? j - 64 : 0); k < j; ++k)
    if (holds_all(t.frame[k])) return k0 = k, true;
  return false;
}

/// The ribbon of the trailing end's side half (body points u on the axle, w at the trailing end):
/// only its pieces (between two consecutive frames j, j + 1) where that half is wide (`wide[j]`:
/// wider than the limit on every step between them, swept_region.hpp) and that no earlier footprint
/// of the stretch holds (covered()), one polygon per run of such pieces. On a steady turn that half
/// crosses, past the first 2·atan(ℓ_t/(|R| + w/2)) of heading, ground the leading end's side half
/// swept before, if the trailing end's reach ℓ_t is at most the leading end's ℓ (docs/scenarios.md);
/// with ℓ_t > ℓ its end corner sweeps new ground all along, and every wide piece is kept without looking.
bool trailing_ribbon(std::span<const Frame> poses, std::span<const char> wide, double tolerance, const Body& b, const Pt& u, const Pt& w,
                     std::vector<Ring>& out) {
  const bool look = std::abs(w[0]) <= (w[0] < 0 ? b.f : b.r);
  Trail t{poses, {}};
  if (look) {
    t.ends.reserve(poses.size());
    for (const Frame& p : poses) {
      const Point a = at(p, u[0], u[1]), c = at(p, w[0], w[1]);
      t.ends.push_back({Pt{a.x(), a.y()}, Pt{c.x(), c.y()}});
    }
  }
  std::size_t k0 = 0;
  const auto held = [&](std::size_t j) { return !wide[j] || (look && covered(t, b, j, k0)); };
  for (std::size_t j = 0; j + 1 < poses.size();) {
    if (held(j)) {
      ++j;
      continue;
    }
    std::size_t end = j + 1;  // the run of pieces not held: samples j … end
    while (end + 1 < poses.size() && !held(end)) ++end;
    if (!Stretch(poses.subspan(j, end - j + 1), tolerance).ribbon(u, w, nullptr, out)) return false;
    j = end + 1;  // the piece (end, end + 1) is held
  }
  return true;
}

/// The ribbons of the leading edges of a stretch (all of its samples `poses` alike: `e`, but for the
/// trailing side half, wide between frames j and j + 1 where `wide[j]`). The end edge's ribbon and
/// the side half that shares its leading corner are one polygon (they are adjacent strips: M–C and
/// C–C'), the other side half's ribbon is trimmed to its wide pieces that no earlier footprint holds
/// (trailing_ribbon()).
bool ribbons(std::span<const Frame> poses, std::span<const char> wide, double tolerance, const Step& e, const Body& b, std::vector<Ring>& out) {
  const double lead_side = e.turn > 0 ? b.hw : -b.hw;  // the side whose front half leads
  const Pt front_half{0.0, lead_side}, front_corner{b.f, lead_side}, rear_half{0.0, -lead_side}, rear_corner{-b.r, -lead_side};
  if (e.lead == 0) return true;
  const Stretch s(poses, tolerance);
  const double end = e.lead > 0 ? b.f : -b.r;
  const Pt near{end, e.lead > 0 ? lead_side : -lead_side}, far{end, e.lead > 0 ? -lead_side : lead_side};
  if (!(e.joined() ? s.ribbon(e.lead > 0 ? front_half : rear_half, far, &near, out) : s.ribbon(near, far, nullptr, out)))
    return false;
  if (std::find(wide.begin(), wide.end(), char{1}) == wide.end()) return true;
  return e.lead > 0 ? trailing_ribbon(poses, wide, tolerance, b, rear_half, rear_corner, out)
                    : trailing_ribbon(poses, wide, tolerance, b, front_half, front_corner, out);
}

/// The posture a fraction s of the way along the rigid rotation that takes a to b (by φ, the
/// wrapped turn, about the one point it fixes): the arc of a constant-curvature step, whose fixed
/// point is its turning centre. From the chord d = p_b − p_a, without the fixed point (which goes to
/// infinity as φ → 0): p(s) = p_a + sin(sφ/2)/sin(φ/2) · R((s − 1)φ/2) d, and p(s) = p_a + s·d at φ = 0.
Posture<double> along_rotation(const Posture<double>& a, const Posture<double>& b, double phi, double s) {
  const double h = 0.5 * phi, k = h == 0 ? s : std::sin(s * h) / std::sin(h);
  const double c = std::cos((s - 1) * h), n = std::sin((s - 1) * h), dx = b.x - a.x, dy = b.y - a.y;
  return {.theta = a.theta + s * phi, .x = a.x + k * (c * dx - n * dy), .y = a.y + k * (n * dx + c * dy)};
}

/// The step from a to b: its turn (turn_between) and its length |p_b − p_a| (no overflow to guard,
/// so not std::hypot: 55 instructions a call).
std::array<double, 2> step_of(const Posture<double>& a, const Posture<double>& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {turn_between(a.theta, b.theta), std::sqrt(dx * dx + dy * dy)};
}

/// The sub-steps a step (chord `chord`, turn |Δθ| = `turned` ≤ π) is split into so that its body
/// points' chords stay within `eps` of their arcs: an arc of length Δs = chord·(Δθ/2)/sin(Δθ/2)
/// bounds a point's chord error by (Δs + reach·Δθ)·Δθ/8, and m equal parts of it by that / m².
/// 1 (no split) where the step keeps the bound already — every step of a slow motion (the paper's:
/// (2 mm + 0.25·3 mrad)·3 mrad/8 ≈ 10⁻⁶ m against 2ε = 6·10⁻⁴ m) — or is not finite; at most 4 096.
/// Such a step is told without the sine: (Δθ/2)/sin(Δθ/2) ≤ π/2 < 1.6 for Δθ ≤ π, and each rounded
/// operation is monotone, so that bound with 1.6 for the ratio is at least the exact one's.
long substeps(double chord, double turned, double reach, double eps) {
  if ((chord * 1.6 + reach * turned) * turned / 8 <= eps) return 1;
  const double h = 0.5 * turned, arc = h > 0 ? chord * (h / std::sin(h)) : chord;
  const double bound = (arc + reach * turned) * turned / 8;
  if (!(bound > eps) || !std::isfinite(bound)) return 1;
  return static_cast<long>(std::ceil(std::sqrt(std::min(bound / eps, 4096.0 * 4096.0))));
}

/// The centre of a spin run that begins at posture a (docs/scenarios.md, "How the swept region is built"):
/// the axle midpoint where the footprint holds it by `margin`, else the footprint's middle. A spin
/// step turns the body about a point at most w/2 from its axle midpoint, so on a turn on the spot
/// that point stays in every footprint of any turn, while the middle, (f − r)/2 ahead of the axle,
/// leaves the turned footprint past a turn of about 50° (the robot's body). With the middle, the
/// tractor's fast spins on headland-turn were cut into 338 runs whose stars piled on the same
/// ground; with the axle midpoint 199 (the same hulls: their union is the same set, up to rounding;
/// docs/performance.md, "Scenario metrics", nineteenth session).
std::array<double, 2> spin_centre(const Body& b, const Posture<double>& a, double margin) {
  if (margin > 0 && holds(b, a, {a.x, a.y}, margin)) return {a.x, a.y};
  const Point c = at(frame_of(a), 0.5 * (b.f - b.r), 0.0);
  return {c.x(), c.y()};
}

}  // namespace

SweptRegion::SweptRegion(const Footprint& f, int i, double tolerance)
    : tol_(tolerance), limit_(4 * tolerance), thin_(8 * (0.25 * tolerance)), body_{f.front[i], f.rear[i], 0.5 * f.width[i]} {
  reach_ = std::hypot(std::max(body_.f, body_.r), body_.hw);
  margin_ = 0.25 * std::min(body_.hw, 0.5 * (body_.f + body_.r));
}

/// Each step (last_, p) is classified once, in time order, so `near_` goes through the same headings
/// as in a pass over all the samples. A stretch ends where the next step's edges differ or the turn
/// would exceed π/2; a run of turning-on-the-spot steps (the hull of each step's two footprints, as
/// one star-shaped ring while its centre, spin_centre() of the first footprint, stays inside every
/// footprint by a quarter of the body's smaller half size; a body of no length has no inside: a hull per step) ends
/// at a step that is no spin or at a footprint that no longer holds the centre. The step that ends a
/// piece begins the next one.
void SweptRegion::add(const Posture<double>& p) {
  if (!started_) {
    rings_.push_back(rectangle(body_, p));  // the later pieces start inside the region swept so far
    started_ = true, last_ = p;
    return;
  }
  const Posture<double> a = last_;
  const auto [dth, chord] = step_of(a, p);
  const long m = substeps(chord, std::abs(dth), reach_, kTraceChords * tol_);
  for (long k = 1; k < m; ++k) step_to(along_rotation(a, p, dth, static_cast<double>(k) / static_cast<double>(m)));
  if (m > 1) return step_to(p);
  step(p, dth, chord);
}

void SweptRegion::step_to(const Posture<double>& p) {
  const auto [dth, length] = step_of(last_, p);
  step(p, dth, length);
}

/// The step from last_ to p, of turn `dth` (turn_between) and length `length`.
void SweptRegion::step(const Posture<double>& p, double dth, double length) {
  const Step s = classify(last_, p, dth, body_, limit_, near_);
  if (open_ == Open::spin && margin_ > 0 && s.spin && holds(body_, last_, centre_, margin_)) {
    hulls_.push_back(hull(body_, frame_of(last_), frame_of(p)));
  } else if (open_ == Open::stretch && s.same_stretch(edges_) && !(turned_ + s.turned > 0.5 * std::numbers::pi)) {
    turned_ += s.turned;
    if (edges_.lead != 0) thin(length, s.turned, s.other());  // at rest (no leading edge): no ribbon reads the frames
  } else {
    close();
    begin(s, p, length);
  }
  last_ = p;
}

/// The stretch's samples thinned as they come (swept_region.hpp, "Accuracy"): the open stretch's
/// last posture last_ is kept (its frame) only when skipping it too would let a body point leave the
/// chord across the skipped samples by more than ε/4. On a step of constant curvature a point at
/// distance ρ from the turning centre leaves its chord by ρ(1 − cos(Δθ/2)) ≤ ρΔθ²/8, and ρ ≤ |R| +
/// reach = Δs/Δθ + reach (reach: the body's farthest point from the axle midpoint), so the skipped
/// run's Δs and Δθ (the sums of its steps' lengths and turns, since the last kept frame) keep
/// (Δs + reach·Δθ)·Δθ/8 ≤ ε/4. `length`, `turned`: the step from last_'s |Δp| and |Δθ|. The frames kept are those of
/// a pass over the stretch's postures at its end (eleventh to thirteenth sessions), to the bit, but
/// no posture is held. last_ is kept too where the trailing side half's width (`other`: Step::other())
/// changes, so that it is the same between any two consecutive frames (wide_).
void SweptRegion::thin(double length, double turned, bool other) {
  const double th = since_turn_ + turned;
  if (since_length_ > 0.0 && (other != other_ || (since_length_ + length + reach_ * th) * th > thin_))
    kept_.push_back(frame_of(last_)), wide_.push_back(other_), since_length_ = since_turn_ = 0.0;
  other_ = other;
  since_length_ += length, since_turn_ += turned;
}

void SweptRegion::begin(const Step& s, const Posture<double>& p, double length) {
  if (s.spin) {
    centre_ = spin_centre(body_, last_, margin_);
    hulls_.push_back(hull(body_, frame_of(last_), frame_of(p)));
    open_ = Open::spin;
    return;
  }
  edges_ = s, turned_ = s.turned;
  kept_.assign(1, frame_of(last_));
  wide_.clear();
  since_length_ = since_turn_ = 0.0;
  thin(length, s.turned, s.other());
  open_ = Open::stretch;
}

void SweptRegion::close() {
  if (open_ == Open::spin) {
    rings_.push_back(hulls_.size() == 1 ? std::move(hulls_.front()) : star_union(hulls_, centre_));
    hulls_.clear();
  } else if (open_ == Open::stretch) {
    close_stretch();
  }
  open_ = Open::nothing;
}

/// The open stretch's rectangle-free polygons: its ribbons from the thinned frames (its last
/// posture's frame added), or where one is not simple, the convex hull of each two consecutive
/// frames' footprints (for a kinematic motion of one curvature between them it holds the region the
/// body swept there up to the thinning's ε/4, or that step's chord error for two frames one step
/// apart; but it also covers ground not swept, ≈ f·r·Δθ/(f + r) deep beside the trailing side
/// halves, first order in the turn Δθ between the frames: docs/scenarios.md, "The fallback's hulls").
void SweptRegion::close_stretch() {
  kept_.push_back(frame_of(last_));
  wide_.push_back(other_);
  const std::size_t before = rings_.size();
  if (!ribbons(kept_, wide_, kTraceChords * tol_, edges_, body_, rings_)) {  // not simple: the frames' hulls
    rings_.resize(before);
    for (std::size_t j = 1; j < kept_.size(); ++j) rings_.push_back(hull(body_, kept_[j - 1], kept_[j]));
  }
  kept_.clear(), wide_.clear();  // their capacity stays for the next stretch
}

std::vector<Ring> SweptRegion::finish() {
  close();
  started_ = false;
  return std::exchange(rings_, {});
}

void SweptRegion::take(std::vector<Ring>& into) {
  into.clear();
  std::swap(into, rings_);
}

std::vector<Ring> swept_region(const Footprint& f, int i, std::span<const Posture<double>> poses, double tolerance) {
  SweptRegion region(f, i, tolerance);
  for (const Posture<double>& p : poses) region.add(p);
  return region.finish();
}

}  // namespace ntrailer
