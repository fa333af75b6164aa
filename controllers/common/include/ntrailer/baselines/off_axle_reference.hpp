// The feasible full reference of the off-axle N-trailer (docs/baselines.md, "Off-axle hitching").
// With hitch offsets b_i the last trailer's axle is no flat output: the joint angles are not an
// algebraic function of the last trailer's motion. Inverting the off-axle chain (joint i a distance
// b_i behind axle i−1) segment by segment, the reflection
//   v_{i−1} = v_i cos β_i + L_i ω_i sin β_i,   b_i ω_{i−1} = v_i sin β_i − L_i ω_i cos β_i
// gives segment i−1's velocities from segment i's and β_i, and β̇_i = ω_{i−1} − ω_i is an ODE for
// β_i driven by the last trailer's reference motion (ω_tN, v_tN) through the chain. Its
// linearisation ∂β̇_i/∂β_i = v_{i−1}/b_i is stable forward in time when σ b_i < 0 (backward
// driving with joints behind the axles, the paper's Fig. 7) and backward in time when σ b_i > 0, so
// the chain is integrated in its stable direction. A gear change (σ switches at a cusp, where the
// reference comes to rest) flips it: each gear segment is integrated in its own stable direction
// from its own slow-manifold start (at a cusp or a path's end, where v_t → 0 and the flat map's rates
// lose their digits, the slow manifold is taken where |v_tN| first reaches 0.1 V inside the segment,
// V = Reference::path_speed), so β_t may jump between the segments at the cusp, by the flat map's
// own jump (the curvature of the path changes there) plus O(b) (the slow manifold's correction flips
// sign with σ); the jumps are kept (jumps()). Every solution of this ODE with the reflection's u_t
// is a trajectory of the off-axle model; the stable direction picks the bounded one, and the start
// decides the transient: it is the slow manifold to first order in b (slow_start: β_i solving the
// reflection with the flat map's β̇⁰), off the bounded solution by O(b²). A start error decays like
// e^{−|v_{i−1}| t/b_i} at joint i but is amplified by about L/b per joint down the chain (ω_{i−1} is
// divided by b_i), so long chains with small offsets have a large transient near the start
// (docs/baselines.md).
// Stored per segment on a grid of 1 ms (classic RK4, substeps so that |v_{i−1}/b_i| h ≤ 0.1) with
// β and β̇ at the nodes; between nodes β is the cubic Hermite interpolant (error O(Δ⁴ β⁗)) and u_t
// follows from the reflection at the interpolated β and the exact reference motion.
#pragma once

#include <vector>

#include "ntrailer/baselines/full_model.hpp"
#include "ntrailer/reference.hpp"

namespace ntrailer::baselines {

class OffAxleChainReference {
 public:
  /// β_t over [0, span] (span capped at the reference's duration). Every b_i ≠ 0, all of one sign;
  /// else std::invalid_argument. The reference must outlive this.
  OffAxleChainReference(const Reference& reference, std::vector<double> lengths, std::vector<double> offsets,
                        double span);

  /// β_t(t) into beta (N entries) and the tractor's (ω_t0, v_t0); t clamped into the grid for β.
  Input at(double t, double* beta) const;
  double span() const;
  /// +1: the first gear segment integrated forward in time (σ b_i < 0), −1: backward.
  int direction() const { return segments_.front().direction; }

  /// β_t on both sides of a cusp (each segment's value there).
  struct Jump {
    double t;
    std::vector<double> before, after;
    double size() const;  // max_i |after_i − before_i|
  };
  const std::vector<Jump>& jumps() const { return jumps_; }

 private:
  /// One gear segment [t0, t1): nodes g0 + k dt, k = 0 … nodes − 1, integrated in `direction`.
  struct Segment {
    double t0, t1, g0;
    long nodes;
    int direction;
    std::vector<double> beta, dbeta;  // node k: entries [N k, N k + N)
  };
  /// β̇ of the chain at β driven by the reference motion at t_motion; returns (ω_0, v_0);
  /// `stiffness`: raised to max |∂β̇_i/∂β_i| = |v_{i−1}/b_i|.
  Input chain(double t_motion, const double* beta, double* dbeta, double* stiffness = nullptr) const;
  /// One grid interval from t (length h, signed) in substeps_for(t) RK4 steps.
  void advance(double t, double h, std::vector<double>& beta) const;
  int substeps_for(double t, const std::vector<double>& beta) const;
  std::vector<double> slow_start(double t) const;
  /// Where the slow start of a segment integrated from ts in `direction` is evaluated: ts, or near
  /// rest the first grid time towards the segment's inside with |v_tN| ≥ 0.1 V.
  double start_point(double ts, int direction, double t0, double t1) const;
  /// The gear segments' bounds over [0, span]: 0, the cusps (σ switches, to 1e-12 s), span.
  std::vector<double> gear_bounds(double span) const;
  Segment integrate(double t0, double t1, bool last) const;
  /// β of segment g at t (clamped into its grid): the cubic Hermite interpolant.
  void interpolate(const Segment& g, double t, double* beta) const;
  const Segment& segment_at(double t) const;

  const Reference* ref_;
  std::vector<double> L_, b_;
  double dt_ = 1e-3;
  std::vector<Segment> segments_;
  std::vector<Jump> jumps_;
};

}  // namespace ntrailer::baselines
