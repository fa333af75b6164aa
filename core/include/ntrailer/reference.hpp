// The last-trailer posture reference q̄_t(τ) = [θ_tN, x_tN, y_tN], generated as in Section 4 by the
// unicycle (1) driven by ω_t(τ), v_t(τ). θ_t has a closed form; x_t, y_t are integrated by
// Gauss–Legendre quadrature from precomputed checkpoints (to round-off); their Taylor series of
// any order follow exactly from ẋ = v cos θ, ẏ = v sin θ.
// Immutable after construction, so one reference can be shared by threads.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ntrailer/jet.hpp"
#include "ntrailer/posture.hpp"
#include "ntrailer/profile.hpp"

namespace ntrailer {

/// The reference and its first two time derivatives: what a tracker reads (on T = double or Jet).
template <class T>
struct ReferenceSample {
  Posture<T> q;    // θ_t, x_t, y_t
  Posture<T> dq;   // θ̇_t = ω_t, ẋ_t, ẏ_t
  Posture<T> ddq;  // second derivatives
  T v{};           // v_t (signed longitudinal velocity)
  T omega{};       // ω_t
};

/// Taylor series of the reference posture at τ0 in s = τ − τ0.
struct ReferenceJets {
  Jet theta, x, y, v, omega;
};

/// Where a sequence of samples left the reference: the next sample integrates from here instead
/// of from the checkpoint (a short interval, two nodes). Kept by the caller — one per simulation —
/// so the reference itself stays immutable.
struct ReferenceCursor {
  double t = -1.0;          // time of the last sample (< 0: none)
  double x = 0.0, y = 0.0;  // its position
  std::size_t k = 0;        // its checkpoint interval
};

class UnicycleReference {
 public:
  /// Quadrature pieces the construction may integrate (about a second of work) and checkpoints it
  /// keeps (16 MB): beyond kMaxCheckpoints, checkpoints are spaced several pieces apart, so the
  /// memory does not grow with the horizon.
  static constexpr double kMaxPieces = 2e7;
  static constexpr std::size_t kMaxCheckpoints = std::size_t{1} << 20;
  /// Empty if the profiles can be integrated over [0, horizon] within kMaxPieces, else the reason.
  static std::string infeasible(const Profile& omega, const Profile& v, double horizon);

  /// Throws std::invalid_argument if v_t changes sign or the reference is infeasible().
  UnicycleReference(Profile omega, Profile v, Posture<double> start, double horizon);

  Posture<double> posture(double t) const;
  ReferenceJets jets(double t, int order) const;
  ReferenceSample<double> sample(double t) const;
  /// The same for a caller sampling forward in time (the simulator): the position integrated from
  /// the cursor when t lies after it in the same checkpoint interval (agrees with sample(t) to
  /// round-off); updates the cursor.
  ReferenceSample<double> sample(double t, ReferenceCursor& cursor) const;
  /// A sample whose entries are Taylor series (order ≥ 0) in s = τ − t.
  ReferenceSample<Jet> sample_jet(double t, int order) const;

  /// σ = sgn(v_t) (Section 3.2): −1 for backward motion.
  double sigma() const { return v_.c < 0.0 ? -1.0 : 1.0; }
  const Profile& omega_profile() const { return omega_; }
  const Profile& v_profile() const { return v_; }

 private:
  double theta(double t) const { return start_.theta + omega_.integral(t); }
  std::size_t interval(double t) const;                         // checkpoint interval of t
  void advance(double t, ReferenceCursor& cursor) const;          // the cursor to the position at t
  ReferenceSample<double> sample_at(double t, double x, double y) const;  // the sample, given the position
  /// ∫_{t0}^{t1} (v cos θ, v sin θ) dτ by composite 8-point Gauss–Legendre.
  void integrate(double t0, double t1, double& dx, double& dy) const;

  Profile omega_, v_;
  Posture<double> start_;
  double piece_;                                 // quadrature piece: small against the fastest oscillation
  double step_;                                  // checkpoint spacing: a whole number of pieces
  std::vector<double> cx_, cy_;                  // positions at k·step_
};

}  // namespace ntrailer
